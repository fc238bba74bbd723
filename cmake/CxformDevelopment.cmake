# Helpers for cxform's own tests, examples, tools and benchmarks (never applied to users).

# The project's own targets are warning-free on GCC 12, Clang 14 and Clang 19 with these flags.
# Warnings become errors only where the project's developers are the audience: the development
# presets and CI turn CXFORM_WERROR on; a user's build (the demo, Release, add_subdirectory) never
# fails on a new compiler's new warning.
option(CXFORM_WERROR "Treat warnings as errors in cxform's own targets (development presets, CI)" OFF)
set(CXFORM_WARNING_FLAGS -Wall -Wextra -Wpedantic -Wconversion -Wshadow)
if(CXFORM_WERROR)
    list(APPEND CXFORM_WARNING_FLAGS -Werror)
endif()
add_library(cxform_warnings INTERFACE)
target_compile_options(cxform_warnings INTERFACE ${CXFORM_WARNING_FLAGS})

if(NOT Boost_FOUND)
    message(FATAL_ERROR "cxform's tests need Boost.Hana (Boost >= 1.74, header-only). "
        "On Debian/Ubuntu: sudo apt-get install libboost-dev (or libboost1.81-dev).")
endif()
get_target_property(CXFORM_BOOST_INCLUDE Boost::headers INTERFACE_INCLUDE_DIRECTORIES)

# The compile line of a static test: the compiler the project was configured with, C++20, the
# warning flags, cxform's headers and Boost's. A static test is a compilation (-fsyntax-only:
# every static_assert and template instantiation is checked, nothing is generated), run by CTest.
set(CXFORM_STATIC_COMPILE
    "${CMAKE_CXX_COMPILER}" -std=c++20 ${CXFORM_WARNING_FLAGS} -fsyntax-only
    "-I${PROJECT_SOURCE_DIR}/include" "-I${PROJECT_SOURCE_DIR}/static_tests"
    "-I${PROJECT_SOURCE_DIR}/tests/support")
foreach(dir IN LISTS CXFORM_BOOST_INCLUDE)
    # A system folder (Debian's /usr/include) must not be re-added with -isystem: it would change
    # the order in which the C++ library finds the C headers.
    if(dir IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
        continue()
    endif()
    list(APPEND CXFORM_STATIC_COMPILE -isystem "${dir}")
endforeach()

# cxform_add_static_test(<file> [NAME <name>] [FLAGS <flag>...])
# Registers a CTest test `static.<name>` that compiles <file>; it passes when the file compiles.
function(cxform_add_static_test file)
    cmake_parse_arguments(arg "" "NAME" "FLAGS" ${ARGN})
    get_filename_component(stem "${file}" NAME_WE)
    if(NOT arg_NAME)
        set(arg_NAME "${stem}")
    endif()
    add_test(NAME "static.${arg_NAME}" COMMAND ${CXFORM_STATIC_COMPILE} ${arg_FLAGS} "${file}")
    set_tests_properties("static.${arg_NAME}" PROPERTIES LABELS "static")
endfunction()

# cxform_add_compile_fail_test(<file>)
# <file>'s first line is `// EXPECT: <regex>`. The test `fail.<name>` passes only when compiling
# <file> fails AND the compiler's diagnostics match <regex>, so a case that fails for another
# reason (a typo, a missing include) fails the test.
function(cxform_add_compile_fail_test file)
    get_filename_component(stem "${file}" NAME_WE)
    file(STRINGS "${file}" first_line LIMIT_COUNT 1)
    if(NOT first_line MATCHES "^// EXPECT: (.+)$")
        message(FATAL_ERROR "${file}: the first line must be `// EXPECT: <regex>`")
    endif()
    set(expect "${CMAKE_MATCH_1}")
    add_test(NAME "fail.${stem}"
        COMMAND "${CMAKE_COMMAND}" "-DSOURCE=${file}" "-DEXPECT=${expect}"
                "-DCOMMAND=${CXFORM_STATIC_COMPILE}"
                -P "${PROJECT_SOURCE_DIR}/cmake/check_compile_fail.cmake")
    set_tests_properties("fail.${stem}" PROPERTIES LABELS "compile-fail")
endfunction()

# Catch2, v3 preferred, v2 (Debian 12's 2.13) accepted.
macro(cxform_find_catch2)
    if(NOT TARGET Catch2::Catch2WithMain)
        find_package(Catch2 3 CONFIG QUIET)
        if(NOT Catch2_FOUND)
            find_package(Catch2 2.13 CONFIG QUIET)
        endif()
        if(NOT Catch2_FOUND)
            message(FATAL_ERROR "cxform's runtime tests need Catch2 (v2.13 or v3). "
                "On Debian/Ubuntu: sudo apt-get install catch2.")
        endif()
    endif()
endmacro()

# Sanitizer flags for runtime test executables.
set(CXFORM_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
