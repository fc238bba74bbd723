# Flag sets users build with that cannot keep run-time bits equal to compile-time bits must stop
# with cxform's named error (include/cxform/config.hpp) — never silently different bits. Each is
# a compile-fail test of tests/flags/probe.cpp with exactly that flag set last on the line; the
# opt-in CXFORM_ACCEPT_FP_DIFFERENCES builds it. (The flag sets that do keep the bits are the
# variants of tests/determinism and tests/determinism_core.)
set(probe "${CMAKE_CURRENT_SOURCE_DIR}/probe.cpp")
# Clang 18+ deprecates -Ofast (a warning, an error under -Werror, before cxform's own error).
set(ofast "-Ofast")
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 18)
    set(ofast "-Ofast -Wno-deprecated-ofast")
endif()
set(cases
    "fast_math|-O2 -ffast-math|-ffast-math / -Ofast"
    "ofast|${ofast}|-ffast-math / -Ofast")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # Clang keeps it out of cxform's float_control(precise) regions (tests/determinism).
    list(APPEND cases "unsafe_math|-O2 -funsafe-math-optimizations|-funsafe-math-optimizations")
endif()
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$" AND NOT CMAKE_CROSSCOMPILING)
    list(APPEND cases "x87|-m32 -mfpmath=387|x87 excess precision")
endif()
foreach(c IN LISTS cases)
    string(REPLACE "|" ";" parts "${c}")
    list(GET parts 0 name)
    list(GET parts 1 flags_text)
    list(GET parts 2 expect)
    separate_arguments(flags UNIX_COMMAND "${flags_text}")
    # -E: the error is the preprocessor's; no 32-bit C library is needed for the x87 case.
    add_test(NAME "flags.${name}.named_error"
        COMMAND "${CMAKE_COMMAND}" "-DSOURCE=${probe}" "-DEXPECT=cxform: ${expect}"
                "-DCOMMAND=${CXFORM_STATIC_COMPILE};${flags}"
                -P "${PROJECT_SOURCE_DIR}/cmake/check_compile_fail.cmake")
    set_tests_properties("flags.${name}.named_error" PROPERTIES LABELS "flags")
endforeach()
# The opt-in accepts different run-time bits and builds (warning-free: no special-value test is
# a floating-point operation Clang 19 would call undefined under fast-math).
add_test(NAME flags.fast_math.opt_in
    COMMAND ${CXFORM_STATIC_COMPILE} -O2 -ffast-math -DCXFORM_ACCEPT_FP_DIFFERENCES "${probe}")
set_tests_properties(flags.fast_math.opt_in PROPERTIES LABELS "flags")
# Under the opt-in, fast-math gives other bits but never a crash: Clang 19 used to jump to
# address 0 in sin(degrees(0.3)) (finite-math made the special-value comparisons undefined).
add_executable(cxform_flags_fast_math_runs probe_runs.cpp)
target_link_libraries(cxform_flags_fast_math_runs PRIVATE cxform::cxform cxform_warnings)
target_compile_options(cxform_flags_fast_math_runs PRIVATE -O2 -ffast-math)
target_compile_definitions(cxform_flags_fast_math_runs PRIVATE CXFORM_ACCEPT_FP_DIFFERENCES)
add_test(NAME flags.fast_math.opt_in_runs COMMAND cxform_flags_fast_math_runs)
set_tests_properties(flags.fast_math.opt_in_runs PROPERTIES LABELS "flags")
