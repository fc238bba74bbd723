# Accuracy against MPFR at run time (the oracle; glibc is not one). Needs libmpfr-dev/libgmp-dev;
# skipped with a message when they are missing.
find_library(CXFORM_MPFR_LIB mpfr)
find_library(CXFORM_GMP_LIB gmp)
find_path(CXFORM_MPFR_INCLUDE mpfr.h)
if(NOT CXFORM_MPFR_LIB OR NOT CXFORM_GMP_LIB OR NOT CXFORM_MPFR_INCLUDE)
    message(STATUS "cxform: MPFR not found, tests/math_mpfr skipped (apt-get install libmpfr-dev)")
    return()
endif()
# The binary32 atan2 hard cases as a C++ initializer list (finite hex-float points only), for the
# test's compile-time table.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/hard_cases/atan2f.txt" atan2f_lines REGEX "^[^#]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/hard_cases/atan2f.txt")
set(atan2f_inc "")
set(hexf "[+-]?0x[0-9a-fA-F.]+p[+-]?[0-9]+")
foreach(line IN LISTS atan2f_lines)
    if(line MATCHES "^(${hexf}),(${hexf})$")
        string(APPEND atan2f_inc "{float(${CMAKE_MATCH_1}), float(${CMAKE_MATCH_2})},\n")
    endif()
endforeach()
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/atan2f_hard.inc" CONTENT "${atan2f_inc}")
# The first 64 binary64 sin, cos and tan hard cases, for the compile-time table (about half of
# them take the accurate path, ~10,000 Clang steps and ~10 ms of GCC each).
foreach(f sin cos tan)
    file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/hard_cases/${f}.txt" lines REGEX "^[^#]")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/hard_cases/${f}.txt")
    list(SUBLIST lines 0 64 lines)
    list(JOIN lines ",\n" inc)
    file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/${f}_hard.inc" CONTENT "${inc}\n")
endforeach()
add_executable(cxform_math_mpfr math_mpfr.cpp)
target_include_directories(cxform_math_mpfr PRIVATE "${CXFORM_MPFR_INCLUDE}" "${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(cxform_math_mpfr PRIVATE cxform::cxform cxform_warnings
                      "${CXFORM_MPFR_LIB}" "${CXFORM_GMP_LIB}")
add_test(NAME runtime.math_mpfr COMMAND cxform_math_mpfr 2000 "${CMAKE_CURRENT_SOURCE_DIR}/hard_cases")
set_tests_properties(runtime.math_mpfr PROPERTIES LABELS "runtime")
