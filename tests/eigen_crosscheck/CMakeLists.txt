# Test-only cross-checks of cxform's transforms (tests/eigen_crosscheck):
# 1. cxform_transforms_determinism: compile-time vs run-time bits with FMA contraction forced.
# 2. cxform_eigen_crosscheck: against Eigen 3.4 (Debian: libeigen3-dev) and GLM.
# Bit-identical compile-time and run-time transforms with FMA contraction forced. Not dependent
# on Eigen, but kept here with the other transform cross-checks (move it to tests/determinism
# if that suite grows a place for it).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # Plain -ffp-contract=fast makes Clang ignore the contract(off) pragma; the pragma-honouring
    # spelling is the strongest mode a source-level guard can hold against.
    set(cxform_transforms_contract "-Xclang -ffp-contract=fast-honor-pragmas")
else()
    set(cxform_transforms_contract "-ffp-contract=fast")
endif()
add_executable(cxform_transforms_determinism transforms_determinism.cpp)
target_link_libraries(cxform_transforms_determinism PRIVATE cxform::cxform cxform_warnings)
target_compile_options(cxform_transforms_determinism PRIVATE
    "SHELL:-O2 -march=haswell ${cxform_transforms_contract}")
target_compile_definitions(cxform_transforms_determinism PRIVATE
    "CXFORM_DETERMINISM_FLAGS=\"-O2 -march=haswell ${cxform_transforms_contract}\"")
add_test(NAME runtime.transforms_determinism COMMAND cxform_transforms_determinism)
separate_arguments(cxform_transforms_flags UNIX_COMMAND "-O2 -march=haswell ${cxform_transforms_contract}")
list(FILTER cxform_transforms_flags EXCLUDE REGEX "^-Xclang$")
add_test(NAME runtime.transforms_determinism.flags_in_force
    COMMAND "${CMAKE_COMMAND}" "-DDB=${PROJECT_BINARY_DIR}/compile_commands.json"
            "-DOUTPUT=CMakeFiles/cxform_transforms_determinism\\.dir/" "-DFLAGS=${cxform_transforms_flags}"
            -P "${PROJECT_SOURCE_DIR}/cmake/check_compile_commands.cmake")
set_tests_properties(runtime.transforms_determinism.flags_in_force PROPERTIES LABELS "determinism")
set_tests_properties(runtime.transforms_determinism PROPERTIES LABELS "runtime;determinism")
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
