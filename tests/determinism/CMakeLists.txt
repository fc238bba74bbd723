# Determinism: the same math gives the same bits at compile time and at run time, whatever the
# optimisation level and even with FMA contraction forced on. One executable per flag set, each
# compares its constant-evaluated tables with run-time recomputation (exit 0 = all bits equal).
# Clang's plain -ffp-contract=fast "fuses across statements disregarding pragmas" (its manual;
# measured: 7 of 18432 values differ), so no source-level guard can hold there; its
# pragma-respecting spelling (a cc1 option in Clang 14) is tested instead, and docs/math.md tells
# Clang users not to force plain `fast` (Clang's default, `on`, is fine).
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(cxform_fast_contract "-Xclang -ffp-contract=fast-honor-pragmas")
else()
    set(cxform_fast_contract "-ffp-contract=fast")
endif()
# The FMA variant needs a target with FMA: -march=haswell on x86-64; AArch64 has it in the base
# instruction set.
set(cxform_determinism_variants "O0|-O0" "O2|-O2")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
    list(APPEND cxform_determinism_variants "haswell_fast|-O2 -march=haswell ${cxform_fast_contract}")
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
    list(APPEND cxform_determinism_variants "fma_fast|-O2 ${cxform_fast_contract}")
else()
    message(STATUS "cxform: determinism FMA variant skipped: no FMA flag known for ${CMAKE_SYSTEM_PROCESSOR}")
endif()
foreach(variant IN LISTS cxform_determinism_variants)
    string(REPLACE "|" ";" parts "${variant}")
    list(GET parts 0 name)
    list(GET parts 1 flags_text)
    set(target cxform_determinism_${name})
    add_executable(${target} determinism.cpp)
    target_link_libraries(${target} PRIVATE cxform::cxform cxform_warnings)
    # The variant's flags come after the build type's (CMAKE_CXX_FLAGS_<CONFIG>), so they win.
    target_compile_options(${target} PRIVATE "SHELL:${flags_text}")
    if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        # 3 x 512 x 12 values in three constant expressions: long double (no bit_cast of x87
        # values in Clang's evaluator) costs more than the default 1,048,576 steps.
        target_compile_options(${target} PRIVATE -fconstexpr-steps=16777216)
    endif()
    target_compile_definitions(${target} PRIVATE "CXFORM_DETERMINISM_FLAGS=\"${flags_text}\"")
    add_test(NAME determinism.${name} COMMAND ${target})
    set_tests_properties(determinism.${name} PROPERTIES LABELS "runtime;determinism")
endforeach()
