# CMake toolchain file: RISC-V 64 Linux with Debian's g++-riscv64-linux-gnu, programs run under
# qemu-riscv64 (Debian: qemu-user). See linux-gnu-cross.cmake.
set(CXFORM_CROSS_TRIPLE riscv64-linux-gnu)
set(CXFORM_CROSS_PROCESSOR riscv64)
set(CXFORM_CROSS_QEMU riscv64)
include("${CMAKE_CURRENT_LIST_DIR}/linux-gnu-cross.cmake")
