# CMake toolchain file: AArch64 Linux with Debian's g++-aarch64-linux-gnu, programs run under
# qemu-aarch64 (Debian: qemu-user). See linux-gnu-cross.cmake.
set(CXFORM_CROSS_TRIPLE aarch64-linux-gnu)
set(CXFORM_CROSS_PROCESSOR aarch64)
set(CXFORM_CROSS_QEMU aarch64)
include("${CMAKE_CURRENT_LIST_DIR}/linux-gnu-cross.cmake")
