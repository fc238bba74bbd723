# Determinism: the same math gives the same bits at compile time and at run time under every flag
# set of variants.cmake. One executable per flag set compares its constant-evaluated tables with
# run-time recomputation (exit 0 = all bits equal).
include(variants.cmake)
cxform_add_determinism_variants("" determinism.cpp CXFORM_DETERMINISM_FLAGS)

# Clang for AArch64 (the GCC AArch64 leg is a cross build of its own): from a host Clang build
# with libstdc++, every flag set of tools/flag-matrix.sh for --target=aarch64-linux-gnu against
# the g++-aarch64-linux-gnu sysroot, run under qemu-aarch64 (about 30 s).
find_program(CXFORM_QEMU_AARCH64 qemu-aarch64)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND NOT CMAKE_CROSSCOMPILING AND NOT CXFORM_STDLIB_IS_LIBCXX
   AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$" AND CXFORM_QEMU_AARCH64
   AND EXISTS /usr/aarch64-linux-gnu/include/stdio.h)
    add_test(NAME determinism.matrix.aarch64_clang
        COMMAND "${CMAKE_COMMAND}" -E env FLAG_MATRIX_TARGETS=aarch64
                bash "${PROJECT_SOURCE_DIR}/tools/flag-matrix.sh" "${CMAKE_CXX_COMPILER}")
    set_tests_properties(determinism.matrix.aarch64_clang PROPERTIES LABELS "determinism"
        TIMEOUT 600)
else()
    message(STATUS "cxform: determinism.matrix.aarch64_clang skipped (needs a host Clang with "
        "libstdc++, qemu-user and g++-aarch64-linux-gnu)")
endif()
