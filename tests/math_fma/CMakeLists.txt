# The run-time exact products by fused multiply-add (CXFORM_DETAIL_FAST_FMA, math/detail/fp.hpp)
# against the constant evaluator's Dekker splits, value for value. x86-64: built with -mfma (the
# flag checked in compile_commands.json) and skipped (exit 77) on a CPU without FMA; AArch64 and
# RISC-V: as they are (FMA is in their base instruction set, GCC turns the macro on by itself).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
    set(cxform_fma_flags "-mfma")
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64|riscv64)$")
    set(cxform_fma_flags "")
else()
    message(STATUS "cxform: math_fma skipped: no FMA flag known for ${CMAKE_SYSTEM_PROCESSOR}")
    return()
endif()
add_executable(cxform_math_fma math_fma.cpp)
target_link_libraries(cxform_math_fma PRIVATE cxform::cxform cxform_warnings)
target_include_directories(cxform_math_fma PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # A few thousand kernel evaluations in constant expressions.
    target_compile_options(cxform_math_fma PRIVATE -fconstexpr-steps=16777216)
endif()
add_test(NAME runtime.math_fma COMMAND cxform_math_fma)
set_tests_properties(runtime.math_fma PROPERTIES LABELS "runtime" SKIP_RETURN_CODE 77)
if(cxform_fma_flags)
    # After the build type's flags, so it is in force (checked below).
    target_compile_options(cxform_math_fma PRIVATE ${cxform_fma_flags})
    cxform_add_flags_in_force_test(runtime.math_fma.flags_in_force cxform_math_fma runtime
                                   ${cxform_fma_flags})
endif()
