# Every static_tests/*.cpp is a suite of static_asserts: compiling it is the test.
file(GLOB static_suites CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(suite IN LISTS static_suites)
    cxform_add_static_test("${suite}")
endforeach()

# Every static_tests/fail/*.cpp must be rejected with the diagnostic its first line names.
file(GLOB fail_cases CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fail/*.cpp")
foreach(case IN LISTS fail_cases)
    cxform_add_compile_fail_test("${case}")
endforeach()

# Every public header compiles on its own.
foreach(header IN LISTS CXFORM_HEADERS)
    if(header MATCHES "/detail/")
        continue()
    endif()
    string(REGEX REPLACE "^include/" "" rel "${header}")
    string(MAKE_C_IDENTIFIER "${rel}" id)
    set(tu "${CMAKE_CURRENT_BINARY_DIR}/self_contained/${id}.cpp")
    file(CONFIGURE OUTPUT "${tu}" CONTENT "#include <${rel}>\n#include <${rel}>\nint main() {}\n")
    cxform_add_static_test("${tu}" NAME "header.${rel}")
endforeach()

# Header hygiene cases (min/max macros, strict warnings, using namespace cxform with <cmath>).
add_subdirectory(hygiene)
