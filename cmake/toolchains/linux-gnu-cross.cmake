# Shared part of the Linux cross toolchain files (aarch64-linux-gnu.cmake, riscv64-linux-gnu.cmake):
# Debian's cross compiler for CXFORM_CROSS_TRIPLE, its sysroot, and qemu-user as the emulator, so
# CTest runs every built test program on the target through CMAKE_CROSSCOMPILING_EMULATOR.
#
#   cmake -S . -B build/aarch64 --toolchain cmake/toolchains/aarch64-linux-gnu.cmake
#
# Debian: g++-<triple> and qemu-user. Only the cross sysroot is searched for headers, libraries
# and packages; the host's /usr/include never joins the compile line (cxform's own development
# build reaches the header-only Boost and Catch2 through folders holding only those).

set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR "${CXFORM_CROSS_PROCESSOR}")
set(CMAKE_C_COMPILER "${CXFORM_CROSS_TRIPLE}-gcc")
set(CMAKE_CXX_COMPILER "${CXFORM_CROSS_TRIPLE}-g++")
set(CXFORM_CROSS_SYSROOT "/usr/${CXFORM_CROSS_TRIPLE}")
find_program(CXFORM_QEMU "qemu-${CXFORM_CROSS_QEMU}")
if(CXFORM_QEMU)
    set(CMAKE_CROSSCOMPILING_EMULATOR "${CXFORM_QEMU};-L;${CXFORM_CROSS_SYSROOT}")
endif()
list(APPEND CMAKE_FIND_ROOT_PATH "${CXFORM_CROSS_SYSROOT}")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
