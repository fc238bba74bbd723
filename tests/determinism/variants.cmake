# The flag sets the determinism suites run under (tests/determinism, tests/determinism_core):
# each "name|flags", built with exactly those flags last on the compile line (cxform's targets add
# no option; tests/determinism checks compile_commands.json). The flag sets that cannot keep the
# bits stop with a named error instead (tests/flags).
# CXFORM_FLAG_MATRIX OFF (the Release leg, which repeats the GCC leg's compiler) keeps -O0 and
# -O2 only.
# Contraction forced: -ffp-contract=fast, on Clang too (where it fuses across statements,
# disregarding pragmas: CXFORM_MUL pins the products). Also used by the transform and orientation
# determinism programs.
set(cxform_fast_contract "-ffp-contract=fast")
option(CXFORM_FLAG_MATRIX "Run the determinism suites under every flag set (else -O0 and -O2)" ON)
set(cxform_determinism_variants "O0|-O0" "O2|-O2")
if(CXFORM_FLAG_MATRIX)
    list(APPEND cxform_determinism_variants "finite_math_only|-O2 -ffinite-math-only"
        "rounding_math|-O2 -frounding-math")
    if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        # Clang keeps it out of cxform's float_control(precise) regions.
        list(APPEND cxform_determinism_variants "unsafe_math|-O2 -funsafe-math-optimizations")
    endif()
    if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
        list(APPEND cxform_determinism_variants
            "haswell_fast|-O2 -march=haswell ${cxform_fast_contract}" "O3_haswell|-O3 -march=haswell")
        if(NOT CMAKE_CROSSCOMPILING)
            list(APPEND cxform_determinism_variants "O3_native|-O3 -march=native")
        endif()
    elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64|riscv64)$")
        # FMA is in AArch64's base instruction set and in RISC-V's F/D extensions (Debian's
        # riscv64 is rv64gc); GCC contracts by default.
        list(APPEND cxform_determinism_variants "fma_fast|-O2 ${cxform_fast_contract}" "O3|-O3")
    else()
        message(STATUS "cxform: determinism FMA variants skipped: no FMA flag known for ${CMAKE_SYSTEM_PROCESSOR}")
    endif()
endif()

# cxform_add_determinism_program(<target> <test> <source> <define> <flags> [STEPS]): the
# executable <target> built from <source> with exactly <flags> last on its compile line (and
# <define> naming them), the CTest test <test> running it (exit 0 = all bits equal), and
# <test>.flags_in_force proving from compile_commands.json that every flag is on that line,
# unoverridden. STEPS raises Clang's constexpr step limit (thousands of values in a few constant
# expressions; long double costs the most).
function(cxform_add_determinism_program target test source define flags_text)
    cmake_parse_arguments(arg "STEPS" "" "" ${ARGN})
    add_executable(${target} "${source}")
    target_link_libraries(${target} PRIVATE cxform::cxform cxform_warnings)
    # After the build type's flags (CMAKE_CXX_FLAGS_<CONFIG>), so they win.
    target_compile_options(${target} PRIVATE "SHELL:${flags_text}")
    if(arg_STEPS AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        target_compile_options(${target} PRIVATE -fconstexpr-steps=16777216)
    endif()
    target_compile_definitions(${target} PRIVATE "${define}=\"${flags_text}\"")
    add_test(NAME ${test} COMMAND ${target})
    set_tests_properties(${test} PROPERTIES LABELS "runtime;determinism")
    separate_arguments(flags UNIX_COMMAND "${flags_text}")
    list(FILTER flags EXCLUDE REGEX "^-Xclang$")
    cxform_add_flags_in_force_test(${test}.flags_in_force ${target} determinism ${flags})
endfunction()

# cxform_add_determinism_variants(<prefix> <source> <define>): one program (above) per variant,
# tested as `determinism.<prefix><name>`.
function(cxform_add_determinism_variants prefix source define)
    foreach(variant IN LISTS cxform_determinism_variants)
        string(REPLACE "|" ";" parts "${variant}")
        list(GET parts 0 name)
        list(GET parts 1 flags_text)
        cxform_add_determinism_program(cxform_determinism_${prefix}${name}
            determinism.${prefix}${name} "${source}" ${define} "${flags_text}" STEPS)
    endforeach()
endfunction()
