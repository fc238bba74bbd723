# Header hygiene: what careful users' builds do to a header (issue 16). One TU per case; each is a
# static test (a compilation with the project's warning flags, like every static test).

# min/max function-like macros (windows.h without NOMINMAX), before and after the standard headers.
cxform_add_static_test("${CMAKE_CURRENT_SOURCE_DIR}/macros_before.cpp" NAME hygiene.macros_before)
cxform_add_static_test("${CMAKE_CURRENT_SOURCE_DIR}/macros_after.cpp" NAME hygiene.macros_after)
