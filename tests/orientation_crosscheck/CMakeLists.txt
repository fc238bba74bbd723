# Cross-check of cxform's orientation and homogeneous transforms (quat, euler, perspective,
# view) against Eigen 3.4 and GLM 0.9.9 (Debian: libeigen3-dev, libglm-dev). Both are
# column-vector libraries: cxform's row-vector matrix M is their transpose, which in memory means
# cxform's row-major bytes ARE their column-major matrix (glm::make_mat4(&m[0][0])). Next to
# tests/eigen_crosscheck (chapter 5), in its own folder so each can change on its own.
# Compile-time vs run-time bits of the orientation kernels with FMA contraction forced (x86-64:
# -march=haswell has FMA). Needs neither Eigen nor GLM.
include(../determinism/variants.cmake)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    cxform_add_determinism_program(cxform_orientation_determinism runtime.orientation_determinism
        orientation_determinism.cpp CXFORM_DETERMINISM_FLAGS "-O2 -march=haswell ${cxform_fast_contract}")
endif()

find_package(Eigen3 3.4 CONFIG QUIET)
if(NOT TARGET Eigen3::Eigen)
    message(STATUS "cxform: Eigen 3.4 not found; the orientation cross-check is not built")
    return()
endif()
if(NOT EXISTS "/usr/include/glm/glm.hpp" AND NOT EXISTS "/usr/local/include/glm/glm.hpp")
    message(STATUS "cxform: GLM not found; the orientation cross-check is not built")
    return()
endif()
cxform_find_catch2()
add_executable(cxform_orientation_crosscheck orientation_crosscheck.cpp)
target_link_libraries(cxform_orientation_crosscheck
    PRIVATE cxform::cxform Eigen3::Eigen Catch2::Catch2WithMain cxform_warnings)
target_include_directories(cxform_orientation_crosscheck PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
if(CXFORM_SANITIZE)
    target_compile_options(cxform_orientation_crosscheck PRIVATE ${CXFORM_SANITIZER_FLAGS})
    target_link_options(cxform_orientation_crosscheck PRIVATE ${CXFORM_SANITIZER_FLAGS})
endif()
add_test(NAME runtime.orientation_crosscheck COMMAND cxform_orientation_crosscheck --warn NoAssertions)
set_tests_properties(runtime.orientation_crosscheck PROPERTIES LABELS "runtime")
