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

# A folder that holds only links to the named host header folders: a cross build reaches the
# header-only Boost and Catch2 through it without the host's /usr/include joining its compile
# line (host C headers would leak into the target's; PITFALLS).
function(cxform_header_farm out)
    set(farm "${PROJECT_BINARY_DIR}/host-headers")
    foreach(name IN LISTS ARGN)
        find_path(CXFORM_HOST_${name}_DIR "${name}" PATHS /usr/include /usr/local/include
                  NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
        if(NOT CXFORM_HOST_${name}_DIR)
            message(FATAL_ERROR "cxform: the host headers '${name}/' were not found")
        endif()
        file(MAKE_DIRECTORY "${farm}")
        file(CREATE_LINK "${CXFORM_HOST_${name}_DIR}/${name}" "${farm}/${name}" SYMBOLIC)
    endforeach()
    set(${out} "${farm}" PARENT_SCOPE)
endfunction()

if(NOT Boost_FOUND AND CMAKE_CROSSCOMPILING)
    # Boost.Hana is header-only: the host's copy serves any target.
    cxform_header_farm(farm boost)
    add_library(Boost::headers INTERFACE IMPORTED)
    set_target_properties(Boost::headers PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${farm}")
    target_link_libraries(cxform_hana INTERFACE Boost::headers)
    set(Boost_FOUND TRUE)
endif()
# The tools need no Boost (the README's main job installs none); the tests, examples and
# benchmarks use Hana.
set(CXFORM_BOOST_INCLUDE "")
if(Boost_FOUND)
    get_target_property(CXFORM_BOOST_INCLUDE Boost::headers INTERFACE_INCLUDE_DIRECTORIES)
elseif(CXFORM_BUILD_TESTS OR CXFORM_BUILD_EXAMPLES OR CXFORM_BUILD_BENCHMARKS)
    message(FATAL_ERROR "cxform's tests, examples and benchmarks need Boost.Hana (Boost >= 1.74, "
        "header-only). On Debian/Ubuntu: sudo apt-get install libboost-dev (or libboost1.81-dev); "
        "or configure with -DCXFORM_BUILD_TESTS=OFF -DCXFORM_BUILD_EXAMPLES=OFF.")
endif()

# The compile line of a static test: the compiler the project was configured with, C++20, the
# warning flags, cxform's headers and Boost's. A static test is a compilation (-fsyntax-only:
# every static_assert and template instantiation is checked, nothing is generated), run by CTest.
# CMAKE_CXX_FLAGS joins it, so a preset's -stdlib=libc++ (or a target flag) is in force here too.
separate_arguments(cxform_cxx_flags UNIX_COMMAND "${CMAKE_CXX_FLAGS}")
set(CXFORM_STATIC_COMPILE
    "${CMAKE_CXX_COMPILER}" ${cxform_cxx_flags} -std=c++20 ${CXFORM_WARNING_FLAGS} -fsyntax-only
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

# cxform_add_header_tests(<name prefix> [FLAGS <flag>...])
# One static test `static.<prefix>.<header>` per public header (detail/ excluded): a translation
# unit that includes the header twice (its guard holds) and nothing else, so every header compiles
# on its own, with FLAGS.
function(cxform_add_header_tests prefix)
    cmake_parse_arguments(arg "" "" "FLAGS" ${ARGN})
    foreach(header IN LISTS CXFORM_HEADERS)
        if(header MATCHES "/detail/")
            continue()
        endif()
        string(REGEX REPLACE "^include/" "" rel "${header}")
        string(MAKE_C_IDENTIFIER "${rel}" id)
        set(tu "${CMAKE_CURRENT_BINARY_DIR}/${prefix}/${id}.cpp")
        file(CONFIGURE OUTPUT "${tu}" CONTENT "#include <${rel}>\n#include <${rel}>\nint main() {}\n")
        cxform_add_static_test("${tu}" NAME "${prefix}.${rel}" FLAGS ${arg_FLAGS})
    endforeach()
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

# cxform_add_flags_in_force_test(<test> <target> <label> <flag>...)
# The CTest test <test> (label <label>) proving from compile_commands.json that every <flag> is on
# the compile lines of <target>'s objects, unoverridden (cmake/check_compile_commands.cmake): a
# test that names a flag must be built with it.
function(cxform_add_flags_in_force_test test target label)
    set(flags ${ARGN})
    add_test(NAME ${test}
        COMMAND "${CMAKE_COMMAND}" "-DDB=${PROJECT_BINARY_DIR}/compile_commands.json"
                "-DOUTPUT=CMakeFiles/${target}\\.dir/" "-DFLAGS=${flags}"
                -P "${PROJECT_SOURCE_DIR}/cmake/check_compile_commands.cmake")
    set_tests_properties(${test} PROPERTIES LABELS "${label}")
endfunction()

# Is the C++ library libc++? (Debian's Catch2 library is built for libstdc++ and does not link
# with it; nor does the host's with a cross compiler.)
include(CheckCXXSourceCompiles)
check_cxx_source_compiles("#include <version>\n#ifndef _LIBCPP_VERSION\n#error\n#endif\nint main() {}"
    CXFORM_STDLIB_IS_LIBCXX)

# Catch2, v3 preferred, v2 (Debian 12's 2.13) accepted. With libc++ or a cross compiler, Catch2
# v2's single header is used and its main compiled here, for the same C++ library and target.
macro(cxform_find_catch2)
    if(NOT TARGET Catch2::Catch2WithMain AND (CMAKE_CROSSCOMPILING OR CXFORM_STDLIB_IS_LIBCXX))
        cxform_header_farm(cxform_catch2_farm catch2)
        add_library(cxform_catch2_main STATIC "${PROJECT_SOURCE_DIR}/tests/support/catch_main.cpp")
        target_include_directories(cxform_catch2_main SYSTEM PUBLIC "${cxform_catch2_farm}")
        target_compile_features(cxform_catch2_main PUBLIC cxx_std_20)
        add_library(Catch2::Catch2WithMain ALIAS cxform_catch2_main)
    endif()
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

# Tests that run a built program from a `cmake -P` script pass it "${CXFORM_EMULATOR_ARG}"
# (-DEMULATOR=<command line, space-separated>) and run it as
#   separate_arguments(emulator UNIX_COMMAND "${EMULATOR}")
#   execute_process(COMMAND ${emulator} <program> ...)
# On a cross build that is CMAKE_CROSSCOMPILING_EMULATOR (qemu-user), else empty. (add_test with
# a target as COMMAND gets the emulator from CMake itself.)
list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " cxform_emulator_line)
set(CXFORM_EMULATOR_ARG "-DEMULATOR=${cxform_emulator_line}")
if(CMAKE_CROSSCOMPILING AND NOT CMAKE_CROSSCOMPILING_EMULATOR AND NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
    message(WARNING "cxform: cross build without CMAKE_CROSSCOMPILING_EMULATOR: the tests that "
        "run target programs will fail (Debian: apt-get install qemu-user)")
endif()
