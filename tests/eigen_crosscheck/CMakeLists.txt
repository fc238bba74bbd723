# Test-only cross-checks of cxform's transforms (tests/eigen_crosscheck):
# 1. cxform_transforms_determinism: compile-time vs run-time bits with FMA contraction forced.
# 2. cxform_eigen_crosscheck: against Eigen 3.4 (Debian: libeigen3-dev) and GLM.
# Bit-identical compile-time and run-time transforms with FMA contraction forced (x86-64:
# -march=haswell has FMA). Not dependent on Eigen, but kept here with the other transform
# cross-checks.
include(../determinism/variants.cmake)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    cxform_add_determinism_program(cxform_transforms_determinism runtime.transforms_determinism
        transforms_determinism.cpp CXFORM_DETERMINISM_FLAGS "-O2 -march=haswell ${cxform_fast_contract}")
endif()

# Test-only cross-check of cxform's transforms against Eigen 3.4 (Debian: libeigen3-dev).
# Eigen's matrices act on column vectors (v' = M v); cxform's on row vectors (v' = v M), so the
# comparison transposes Eigen's. Skipped, with a message, when Eigen is not installed.
find_package(Eigen3 3.4 CONFIG QUIET)
if(NOT TARGET Eigen3::Eigen)
    message(STATUS "cxform: Eigen 3.4 not found; the Eigen cross-check is not built "
        "(Debian/Ubuntu: apt-get install libeigen3-dev)")
    return()
endif()
cxform_find_catch2()
add_executable(cxform_eigen_crosscheck eigen_crosscheck.cpp)
target_link_libraries(cxform_eigen_crosscheck
    PRIVATE cxform::cxform Eigen3::Eigen Catch2::Catch2WithMain cxform_warnings)
target_include_directories(cxform_eigen_crosscheck PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
if(CXFORM_SANITIZE)
    target_compile_options(cxform_eigen_crosscheck PRIVATE ${CXFORM_SANITIZER_FLAGS})
    target_link_options(cxform_eigen_crosscheck PRIVATE ${CXFORM_SANITIZER_FLAGS})
endif()
add_test(NAME runtime.eigen_crosscheck COMMAND cxform_eigen_crosscheck --warn NoAssertions)
set_tests_properties(runtime.eigen_crosscheck PROPERTIES LABELS "runtime")
