# sqrt(long double) through the two-limb midpoint test (detail::u128) that targets without
# __int128 use (x87 on 32-bit x86; binary128 always): forced on with CXFORM_DETAIL_SQRT_LIMBS in
# its own program, checked against the C library's correctly rounded sqrtl and at compile time.
add_executable(cxform_math_sqrt_limbs math_sqrt_limbs.cpp)
target_link_libraries(cxform_math_sqrt_limbs PRIVATE cxform::cxform cxform_warnings)
add_test(NAME runtime.math_sqrt_limbs COMMAND cxform_math_sqrt_limbs)
set_tests_properties(runtime.math_sqrt_limbs PROPERTIES LABELS "runtime")
