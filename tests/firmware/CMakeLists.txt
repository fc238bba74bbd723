# Cross-build checks (issue 6): the firmware example built for Cortex-M4 (hard float) and
# Cortex-M0 (soft float) with cmake/toolchains/arm-none-eabi.cmake, its objects inspected, and
# every core header compiled freestanding. Registered only when arm-none-eabi-g++ is found.
if(CMAKE_CROSSCOMPILING)
    # The checks are cross builds started from the host, and compare with a host program's values.
    message(STATUS "cxform: firmware cross-build checks run from host builds only (this one is a "
        "cross build for ${CMAKE_SYSTEM_NAME}/${CMAKE_SYSTEM_PROCESSOR})")
    return()
endif()
find_program(CXFORM_ARM_GXX arm-none-eabi-g++)
if(NOT CXFORM_ARM_GXX)
    message(STATUS "cxform: arm-none-eabi-g++ not found, firmware cross-build checks skipped "
        "(Debian: gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib binutils-arm-none-eabi)")
    return()
endif()
get_filename_component(arm_bin "${CXFORM_ARM_GXX}" DIRECTORY)

# The host program that prints the host's compile-time values of the same tables.
add_executable(cxform_firmware_dump dump_tables.cpp)
target_link_libraries(cxform_firmware_dump PRIVATE cxform::cxform cxform_warnings)
target_include_directories(cxform_firmware_dump PRIVATE "${PROJECT_SOURCE_DIR}/examples/firmware")

set(cpus cortex-m4 cortex-m0)
set(flags_cortex-m4 -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16)
set(flags_cortex-m0 -mcpu=cortex-m0 -mthumb -mfloat-abi=soft)
foreach(cpu IN LISTS cpus)
    add_test(NAME "firmware.objects.${cpu}"
        COMMAND "${CMAKE_COMMAND}"
            "-DCPU=${cpu}"
            "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
            "-DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/${cpu}"
            "-DARM_BIN=${arm_bin}"
            "-DDUMP=$<TARGET_FILE:cxform_firmware_dump>"
            "-DGENERATOR=${CMAKE_GENERATOR}"
            "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/check_firmware.cmake")
    set_tests_properties("firmware.objects.${cpu}" PROPERTIES LABELS "firmware" TIMEOUT 600
        RESOURCE_LOCK "firmware.${cpu}")
    string(REPLACE ";" " " flags "${flags_${cpu}}")
    add_test(NAME "firmware.headers.${cpu}"
        COMMAND "${CMAKE_COMMAND}"
            "-DCXX=${CXFORM_ARM_GXX}"
            "-DFLAGS=${flags}"
            "-DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include"
            "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/headers-${cpu}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/check_headers.cmake")
    # The freestanding header check depends on the headers and arm-none-eabi-g++ only, not on
    # the host build: the Clang, libc++ and Release test presets exclude its label, so CI runs
    # it once (in the GCC leg).
    set_tests_properties("firmware.headers.${cpu}" PROPERTIES LABELS "firmware;firmware-headers"
        TIMEOUT 600)
endforeach()
