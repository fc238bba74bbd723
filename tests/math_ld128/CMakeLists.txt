# IEEE binary128 long double (AArch64, RISC-V Linux) against MPFR, at run time on the target
# (qemu in CI): sweep.txt holds correctly rounded results computed on the host with MPFR at 113
# bits (tools/mpfr_reference/gen_ld128.cpp); the test reports the max error per function in
# ulps and fails above 1 ulp (sqrt: above 0.5). Skipped (exit 77) where long double is another
# format.
add_executable(cxform_math_ld128 math_ld128.cpp)
target_link_libraries(cxform_math_ld128 PRIVATE cxform::cxform cxform_warnings)
add_test(NAME runtime.math_ld128 COMMAND cxform_math_ld128 "${CMAKE_CURRENT_SOURCE_DIR}/sweep.txt")
set_tests_properties(runtime.math_ld128 PROPERTIES LABELS "runtime" SKIP_RETURN_CODE 77)
