# Determinism of the core products (vec.hpp, mat.hpp): dense v * M, M * v, M * M, cross,
# determinant and inverse give the constant evaluator's bits at run time, at -O2 and at
# -O3 -march=haswell (FMA, SLP vectorization), with the flags the cxform target gives its users.
set(cxform_core_variants "O2|-O2")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
    list(APPEND cxform_core_variants "haswell|-O3 -march=haswell")
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
    list(APPEND cxform_core_variants "O3|-O3")  # FMA is in AArch64's base instruction set
endif()
foreach(variant IN LISTS cxform_core_variants)
    string(REPLACE "|" ";" parts "${variant}")
    list(GET parts 0 name)
    list(GET parts 1 flags_text)
    set(target cxform_determinism_core_${name})
    add_executable(${target} determinism_core.cpp)
    target_link_libraries(${target} PRIVATE cxform::cxform cxform_warnings)
    target_compile_options(${target} PRIVATE "SHELL:${flags_text}")
    target_compile_definitions(${target} PRIVATE "CXFORM_FLAGS=\"${flags_text}\"")
    add_test(NAME determinism.core_${name} COMMAND ${target})
    set_tests_properties(determinism.core_${name} PROPERTIES LABELS "runtime;determinism")
endforeach()
