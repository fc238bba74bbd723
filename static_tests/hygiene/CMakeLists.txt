# Header hygiene: what careful users' builds do to a header (issue 16). One TU per case; each is a
# static test (a compilation with the project's warning flags, like every static test).

# min/max function-like macros (windows.h without NOMINMAX), before and after the standard headers.
cxform_add_static_test("${CMAKE_CURRENT_SOURCE_DIR}/macros_before.cpp" NAME hygiene.macros_before)
cxform_add_static_test("${CMAKE_CURRENT_SOURCE_DIR}/macros_after.cpp" NAME hygiene.macros_after)

# The strict warning set a careful user's -Werror build turns on. Each named warning is an error
# here whatever CXFORM_WERROR says (these tests exist to prove exactly that), and nothing else is.
set(CXFORM_STRICT_WARNINGS float-equal old-style-cast double-promotion sign-conversion undef)
set(strict_flags "")
foreach(w IN LISTS CXFORM_STRICT_WARNINGS)
    list(APPEND strict_flags "-W${w}" "-Werror=${w}")
endforeach()
# The umbrella, io and the Hana headers, with the whole API instantiated (use_everything.hpp) ...
cxform_add_static_test("${CMAKE_CURRENT_SOURCE_DIR}/strict_warnings.cpp" NAME hygiene.strict_warnings
    FLAGS ${strict_flags})
# ... and every public header on its own.
cxform_add_header_tests(hygiene.strict FLAGS ${strict_flags})

# `using namespace cxform;` with and without <cmath>: an unqualified sin(0.5) reaches cxform or is
# ambiguous, never the C library (-fno-builtin: GCC then does not fold the C library's functions
# in constant expressions either, so a constexpr evaluation proves the call is cxform's).
# static_tests/fail/using_namespace_cmath.cpp checks the ambiguity's diagnostic.
cxform_add_static_test("${CMAKE_CURRENT_SOURCE_DIR}/using_namespace.cpp" NAME hygiene.using_namespace
    FLAGS -fno-builtin)
cxform_add_static_test("${CMAKE_CURRENT_SOURCE_DIR}/using_namespace_cmath.cpp"
    NAME hygiene.using_namespace_cmath FLAGS -fno-builtin)

# Short diagnostics for the common mistakes (issue 16): the first error of each case says what is
# wrong in the user's terms (its EXPECT line) and the whole diagnostic fits in 40 lines on the
# project's compiler. The cases are compile-fail tests too (static_tests/fail).
foreach(case vec_times_wrong_size_matrix vec_times_other_scalar_matrix matrix_times_wrong_size_vector
             rotation_float_axis_double_angle rotation_bare_number)
    add_test(NAME "diagnostics.short.${case}"
        COMMAND "${CMAKE_COMMAND}" "-DSOURCE=${PROJECT_SOURCE_DIR}/static_tests/fail/${case}.cpp"
                "-DCOMMAND=${CXFORM_STATIC_COMPILE}" -DMAX_LINES=40
                -P "${PROJECT_SOURCE_DIR}/cmake/check_diagnostic_length.cmake")
    set_tests_properties("diagnostics.short.${case}" PROPERTIES LABELS "compile-fail")
endforeach()
