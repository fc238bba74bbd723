# Benchmarks of the constexpr math (only with -DCXFORM_BUILD_BENCHMARKS=ON):
#   math_accuracy      max/mean ulp vs MPFR per function, type and range (+ --exhaustive-float)
#   math_speed         ns/call vs glibc, Google Benchmark
#   math_speed_pairs   cxform/glibc ratios, paired and alternating: every function, float and
#                      double, throughput and latency (speed_pairs.sh: GCC and Clang)
#   math_compile_cost  (target) Clang steps per call and table compile times, std::sin baseline
# Commands and recorded figures: docs/math.md.
find_library(CXFORM_MPFR_LIB mpfr)
find_library(CXFORM_GMP_LIB gmp)
if(CXFORM_MPFR_LIB AND CXFORM_GMP_LIB)
    add_executable(math_accuracy accuracy.cpp)
    target_link_libraries(math_accuracy PRIVATE cxform::cxform "${CXFORM_MPFR_LIB}" "${CXFORM_GMP_LIB}")
else()
    message(STATUS "cxform: MPFR not found, bench/math accuracy skipped")
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
    add_executable(math_speed speed.cpp)
    target_link_libraries(math_speed PRIVATE cxform::cxform benchmark::benchmark)
else()
    message(STATUS "cxform: Google Benchmark not found, bench/math speed skipped")
endif()

add_executable(math_speed_pairs speed_pairs.cpp)
target_link_libraries(math_speed_pairs PRIVATE cxform::cxform)

add_custom_target(math_compile_cost
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/compile_cost.sh" "${PROJECT_SOURCE_DIR}/include"
    USES_TERMINAL
    COMMENT "Clang constexpr steps per call and sine-table compile times (GCC std::sin baseline)")
