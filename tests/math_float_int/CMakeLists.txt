# float sin, cos, tan, sincos, atan, asin, acos and atan2 through the integer path of targets without a double FPU
# (math/detail/float_trig_int.hpp), forced on with CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS in its own
# program: run-time results (integer path) against compile-time ones (double path) and against
# the double path at run time. Every input is checked by bench/math (docs/math.md).
add_executable(cxform_math_float_int math_float_int.cpp)
target_link_libraries(cxform_math_float_int PRIVATE cxform::cxform cxform_warnings)
target_include_directories(cxform_math_float_int PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
add_test(NAME runtime.math_float_int COMMAND cxform_math_float_int
         "${PROJECT_SOURCE_DIR}/tests/math_mpfr/hard_cases/atan2f.txt")
set_tests_properties(runtime.math_float_int PROPERTIES LABELS "runtime")
