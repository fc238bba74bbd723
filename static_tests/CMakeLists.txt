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
cxform_add_header_tests(header)

# Header hygiene cases (min/max macros, strict warnings, using namespace cxform with <cmath>).
add_subdirectory(hygiene)

# A CI leg proves it builds what it names: the target and C++ library (static_tests/config),
# and, from compile_commands.json, the flags of the runtime tests' compile lines.
set(expect "")
if(CXFORM_EXPECT_LIBCXX)
    list(APPEND expect -DCXFORM_EXPECT_LIBCXX)
endif()
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
    list(APPEND expect -DCXFORM_EXPECT_AARCH64)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^riscv64$")
    list(APPEND expect -DCXFORM_EXPECT_RISCV64)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
    list(APPEND expect -DCXFORM_EXPECT_X86_64)
endif()
cxform_add_static_test("${CMAKE_CURRENT_SOURCE_DIR}/config/expect_target.cpp" NAME config.target FLAGS ${expect})
if(CXFORM_EXPECT_LIBCXX)
    add_test(NAME config.flags.libcxx
        COMMAND "${CMAKE_COMMAND}" "-DDB=${PROJECT_BINARY_DIR}/compile_commands.json"
                "-DFILE=/tests/[a-z_]+\\.cpp$" "-DFLAGS=-stdlib=libc++"
                -P "${PROJECT_SOURCE_DIR}/cmake/check_compile_commands.cmake")
    set_tests_properties(config.flags.libcxx PROPERTIES LABELS "static")
endif()
