# Firmware-style translation units: constant tables baked by cxform (firmware_tables.cpp),
# run-time code using them (firmware_runtime.cpp) and run-time trigonometry (firmware_trig.cpp).
#
# Two ways in:
#  - as part of cxform's build (host): both units are compiled with the project's warnings, to
#    prove they are portable C++; tests/firmware cross-builds this folder for Cortex-M.
#  - on its own, for a Cortex-M core (what tests/firmware does, and what a firmware project does):
#      cmake -S examples/firmware -B build-m4 -G Ninja \
#            --toolchain cmake/toolchains/arm-none-eabi.cmake -DCXFORM_ARM_CPU=cortex-m4
#      cmake --build build-m4
#    It builds the object library cxform_firmware (the three objects, listed in objects.txt) and
#    cxform_firmware.elf (linked without any C library: proof that nothing else is needed but
#    libgcc and, on the Cortex-M0, the memcpy and memset of firmware_support.cpp).
if(NOT PROJECT_NAME)
    cmake_minimum_required(VERSION 3.23)
    project(cxform_firmware LANGUAGES CXX)
    set(CXFORM_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../include" CACHE PATH
        "cxform's include folder")
    add_library(cxform INTERFACE)
    # -I, not -isystem: only cxform's own folder, never a system include folder (PITFALLS).
    target_include_directories(cxform INTERFACE "${CXFORM_INCLUDE_DIR}")
    target_compile_features(cxform INTERFACE cxx_std_20)
    add_library(cxform::cxform ALIAS cxform)
    # Warnings as errors only when asked (cxform's own check, tests/firmware, asks).
    option(CXFORM_WERROR "Treat warnings as errors" OFF)
    add_library(cxform_warnings INTERFACE)
    target_compile_options(cxform_warnings INTERFACE
        -Wall -Wextra -Wpedantic -Wconversion -Wshadow $<$<BOOL:${CXFORM_WERROR}>:-Werror>)
endif()

add_library(cxform_firmware OBJECT firmware_tables.cpp firmware_runtime.cpp firmware_trig.cpp)
target_link_libraries(cxform_firmware PRIVATE cxform::cxform cxform_warnings)
set_target_properties(cxform_firmware PROPERTIES CXX_EXTENSIONS OFF)

if(CMAKE_SYSTEM_NAME STREQUAL "Generic" AND CMAKE_SYSTEM_PROCESSOR STREQUAL "arm")
    # Bare-metal Arm only (arm-none-eabi.cmake), not any cross build. The embedded recipe: size-optimised, one section per function and table (so the objects can
    # be inspected per symbol and the linker can drop what is unused).
    target_compile_options(cxform_firmware PRIVATE -Os -fdata-sections -ffunction-sections)
    file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/objects.txt"
        CONTENT "$<JOIN:$<TARGET_OBJECTS:cxform_firmware>,\n>\n")
    # An image with no start-up files and no C library (-nostdlib from the toolchain file); libgcc
    # and firmware_support.cpp (memcpy, memset) only for what the compiler itself may call. The
    # entry point is the run-time function.
    add_executable(cxform_firmware.elf $<TARGET_OBJECTS:cxform_firmware> firmware_support.cpp)
    target_compile_options(cxform_firmware.elf PRIVATE -Os -ffunction-sections)
    # Keep every table and function (the entry alone would let --gc-sections drop the rest).
    set(keep "")
    foreach(sym fw_sine_f32 fw_sine_q15 fw_imu_mount_f32 fw_imu_mount_q15 fw_imu_mount_q31
                fw_calibration_f32 fw_calibration_q16_16 fw_sine_lookup fw_rotate_runtime fw_heading_runtime)
        list(APPEND keep "-Wl,--undefined=${sym}")
    endforeach()
    target_link_options(cxform_firmware.elf PRIVATE -Wl,-e,fw_imu_to_body_q15 -Wl,--gc-sections
        ${keep} "-Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/cxform_firmware.map")
    target_link_libraries(cxform_firmware.elf PRIVATE gcc)
endif()
