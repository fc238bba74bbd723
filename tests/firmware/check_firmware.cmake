# Cross-builds examples/firmware for CPU with cmake/toolchains/arm-none-eabi.cmake and inspects
# the objects with binutils:
#  1. every table is a defined read-only object: nm type R, in a .rodata.<name> section;
#  2. the tables object has no undefined symbol at all (no sinf/cosf/sqrtf, no __aeabi_* helpers,
#     no memcpy): the constants are baked, nothing runs; the run-time object references only
#     the tables (no libm, no libc, no soft-float helpers; the linked image needs no C library);
#     the run-time trigonometry object (float sincos) needs no soft-double helper;
#  3. no .data, .bss, .init_array/.ctors/.preinit_array content (no RAM copy, no static
#     initialiser);
#  4. the baked bytes equal the host's compile-time values (DUMP prints them);
#  5. reports arm-none-eabi-size of both objects and of the linked image (sizes-<cpu>.txt).
foreach(v CPU SOURCE_DIR BINARY_DIR ARM_BIN DUMP GENERATOR)
    if(NOT DEFINED ${v})
        message(FATAL_ERROR "check_firmware.cmake: ${v} not set")
    endif()
endforeach()
set(nm "${ARM_BIN}/arm-none-eabi-nm")
set(objdump "${ARM_BIN}/arm-none-eabi-objdump")
set(objcopy "${ARM_BIN}/arm-none-eabi-objcopy")
set(size "${ARM_BIN}/arm-none-eabi-size")
set(tables fw_sine_f32 fw_sine_q15 fw_imu_mount_f32 fw_imu_mount_q15 fw_imu_mount_q31
           fw_calibration_f32 fw_calibration_q16_16)

function(run)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        list(JOIN ARGN " " cmd)
        message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}\n${err}")
    endif()
    set(out "${out}" PARENT_SCOPE)
endfunction()

# --- build ------------------------------------------------------------------------------------
set(configure "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/examples/firmware" -B "${BINARY_DIR}"
    -G "${GENERATOR}" "--toolchain" "${SOURCE_DIR}/cmake/toolchains/arm-none-eabi.cmake"
    "-DCXFORM_ARM_CPU=${CPU}" -DCXFORM_WERROR=ON)
if(MAKE_PROGRAM)
    list(APPEND configure "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()
run(${configure})
run("${CMAKE_COMMAND}" --build "${BINARY_DIR}")
file(STRINGS "${BINARY_DIR}/objects.txt" objects)
set(tables_obj "")
set(runtime_obj "")
set(trig_obj "")
foreach(o IN LISTS objects)
    if(o MATCHES "firmware_tables")
        set(tables_obj "${o}")
    elseif(o MATCHES "firmware_runtime")
        set(runtime_obj "${o}")
    elseif(o MATCHES "firmware_trig")
        set(trig_obj "${o}")
    endif()
endforeach()
if(NOT tables_obj OR NOT runtime_obj OR NOT trig_obj)
    message(FATAL_ERROR "objects not found in ${BINARY_DIR}/objects.txt: ${objects}")
endif()
set(elf "${BINARY_DIR}/cxform_firmware.elf")

set(errors "")
macro(fail msg)
    list(APPEND errors "${msg}")
endmacro()

# --- 1. symbols: tables are R in .rodata.<name>; 2. nothing undefined --------------------------
run("${nm}" -S "${tables_obj}")
string(REPLACE "\n" ";" nm_lines "${out}")
set(undefined "")
foreach(line IN LISTS nm_lines)
    if(line MATCHES "^ +U +(.+)$")
        list(APPEND undefined "${CMAKE_MATCH_1}")
    elseif(line MATCHES "^[0-9a-f]+ +[0-9a-f]* *([A-Za-z]) +(.+)$")
        set(type "${CMAKE_MATCH_1}")
        set(name "${CMAKE_MATCH_2}")
        if(type MATCHES "^[DdBbCGgSs]$")
            fail("${name}: nm type ${type} (writable data / bss) in the tables object")
        endif()
        set(type_of_${name} "${type}")
    endif()
endforeach()
if(undefined)
    fail("tables object has undefined symbols: ${undefined}")
endif()
run("${objdump}" -t "${tables_obj}")
set(symtab "${out}")
foreach(t IN LISTS tables)
    if(NOT type_of_${t} STREQUAL "R")
        fail("${t}: nm type '${type_of_${t}}', expected R (read-only data)")
    endif()
    if(NOT symtab MATCHES "[ \t](\\.rodata[^ \t]*)[ \t]+([0-9a-f]+)[ \t]+${t}\n")
        fail("${t}: not in a .rodata section")
    else()
        set(section_of_${t} "${CMAKE_MATCH_1}")
        math(EXPR size_of_${t} "0x${CMAKE_MATCH_2}")
    endif()
endforeach()

run("${nm}" -u "${runtime_obj}")
string(REPLACE "\n" ";" runtime_undefined "${out}")
foreach(line IN LISTS runtime_undefined)
    if(line MATCHES "U +(.+)$" AND NOT CMAKE_MATCH_1 MATCHES "^fw_")
        fail("run-time object references ${CMAKE_MATCH_1} (expected only the fw_ tables)")
    endif()
endforeach()
# Run-time float trigonometry (cxform::sincos(float), cxform::atan2(float, float)) uses no double
# arithmetic on either core: no __aeabi_d* soft-double helper and no C library function. On the
# Cortex-M4 (hard single-precision float) nothing at all is undefined; the Cortex-M0 (no FPU, no
# divide instruction, Thumb-1) may call libgcc's single-precision, 64-bit integer (multiply,
# shift, count leading zeros) and 32-bit division helpers, and the memcpy and memset GCC expects
# of any freestanding environment (block copies of atan2's 32-byte accurate-path values).
run("${nm}" -u "${trig_obj}")
string(REPLACE "\n" ";" trig_undefined "${out}")
foreach(line IN LISTS trig_undefined)
    if(line MATCHES "U +(.+)$")
        set(sym "${CMAKE_MATCH_1}")
        if(CPU STREQUAL "cortex-m4" OR NOT sym MATCHES "^(__aeabi_(f[a-z0-9]+|i2f|ui2f|l2f|ul2f|lmul|llsl|llsr|lasr|uidiv|uidivmod|idiv|idivmod)|__clzdi2|memcpy|memset)$")
            fail("run-time trigonometry object references ${sym} (float sincos and atan2 must need no double helper)")
        endif()
    endif()
endforeach()
run("${nm}" -u "${elf}")
if(NOT out STREQUAL "")
    fail("linked image has undefined symbols: ${out}")
endif()

# --- 3. no writable or start-up sections --------------------------------------------------------
foreach(o IN ITEMS "${tables_obj}" "${runtime_obj}" "${trig_obj}")
    run("${objdump}" -h "${o}")
    string(REPLACE "\n" ";" sections "${out}")
    foreach(line IN LISTS sections)
        if(line MATCHES "^ *[0-9]+ +([^ ]+) +([0-9a-f]+) ")
            set(sec "${CMAKE_MATCH_1}")
            math(EXPR bytes "0x${CMAKE_MATCH_2}")
            if(sec MATCHES "^\\.(data|bss|init_array|fini_array|preinit_array|ctors|dtors|tbss|tdata)"
               AND bytes GREATER 0)
                get_filename_component(oname "${o}" NAME)
                fail("${oname}: section ${sec} has ${bytes} bytes")
            endif()
        endif()
    endforeach()
endforeach()

# --- 4. baked bytes == host compile-time values -------------------------------------------------
run("${DUMP}")
string(REPLACE "\n" ";" dump_lines "${out}")
foreach(line IN LISTS dump_lines)
    if(line MATCHES "^([a-z0-9_]+) ([0-9a-f]+)$")
        set(host_${CMAKE_MATCH_1} "${CMAKE_MATCH_2}")
    endif()
endforeach()
foreach(t IN LISTS tables)
    if(NOT DEFINED host_${t})
        fail("${t}: missing from the host dump")
        continue()
    endif()
    if(NOT DEFINED section_of_${t})
        continue()
    endif()
    set(bin "${BINARY_DIR}/${t}.bin")
    run("${objcopy}" -O binary "--only-section=${section_of_${t}}" "${tables_obj}" "${bin}")
    file(READ "${bin}" target_hex HEX)
    string(LENGTH "${host_${t}}" host_len)
    math(EXPR host_bytes "${host_len} / 2")
    if(NOT host_bytes EQUAL size_of_${t})
        fail("${t}: ${size_of_${t}} bytes on the target, ${host_bytes} on the host")
    elseif(NOT target_hex STREQUAL host_${t})
        fail("${t}: baked bytes differ from the host's compile-time values\n"
             "  target ${target_hex}\n  host   ${host_${t}}")
    else()
        message(STATUS "${t}: ${size_of_${t}} bytes in ${section_of_${t}}, equal to the host's")
    endif()
endforeach()

# --- 5. sizes -------------------------------------------------------------------------------------
run("${size}" "${tables_obj}" "${runtime_obj}" "${trig_obj}" "${elf}")
get_filename_component(sizes_file "${BINARY_DIR}/../sizes-${CPU}.txt" ABSOLUTE)
file(WRITE "${sizes_file}" "${out}")
message(STATUS "arm-none-eabi-size (${CPU}):\n${out}")

if(errors)
    list(JOIN errors "\n  " text)
    message(FATAL_ERROR "firmware check failed for ${CPU}:\n  ${text}")
endif()
message(STATUS "firmware check passed for ${CPU}")
