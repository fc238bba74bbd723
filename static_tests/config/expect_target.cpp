// The CI leg is what it says it is: compiled with the leg's flags, this fails unless the C++
// library and the target are the ones the preset names (CXFORM_EXPECT_* come from CMake).
#include <version>

#if defined(CXFORM_EXPECT_LIBCXX) && !defined(_LIBCPP_VERSION)
#  error "the libc++ leg is not compiling against libc++"
#endif
#if defined(CXFORM_EXPECT_LIBSTDCXX) && !defined(__GLIBCXX__)
#  error "this leg is not compiling against libstdc++"
#endif
#if defined(CXFORM_EXPECT_AARCH64) && !defined(__aarch64__)
#  error "the AArch64 leg is not compiling for AArch64"
#endif
#if defined(CXFORM_EXPECT_RISCV64) && !(defined(__riscv) && __riscv_xlen == 64)
#  error "the RISC-V leg is not compiling for RISC-V 64"
#endif
#if (defined(CXFORM_EXPECT_AARCH64) || defined(CXFORM_EXPECT_RISCV64)) && __LDBL_MANT_DIG__ != 113
#  error "this leg's long double is not IEEE binary128, the format it is there to test"
#endif
#if defined(CXFORM_EXPECT_X86_64) && !defined(__x86_64__)
#  error "this leg is not compiling for x86-64"
#endif

int main() {}
