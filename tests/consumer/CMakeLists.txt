# Install cxform into a scratch prefix, then configure, build and run a separate project that
# finds it with find_package(cxform 0.1 REQUIRED CONFIG) — the way users consume the library.
set(prefix "${CMAKE_CURRENT_BINARY_DIR}/prefix")
# A cross build configures the consumer with the same toolchain (its test runs under the emulator).
set(cxform_consumer_toolchain "")
if(CMAKE_TOOLCHAIN_FILE)
    set(cxform_consumer_toolchain "-DCMAKE_TOOLCHAIN_FILE=${CMAKE_TOOLCHAIN_FILE}"
        "-DCMAKE_FIND_ROOT_PATH=${prefix}")
endif()
add_test(NAME consumer.install
    COMMAND "${CMAKE_COMMAND}" --install "${PROJECT_BINARY_DIR}" --prefix "${prefix}")
add_test(NAME consumer.find_package
    COMMAND "${CMAKE_CTEST_COMMAND}"
        --build-and-test "${CMAKE_CURRENT_SOURCE_DIR}/project" "${CMAKE_CURRENT_BINARY_DIR}/project"
        --build-generator "${CMAKE_GENERATOR}"
        --build-options "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
                        "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}" ${cxform_consumer_toolchain}
        --test-command "${CMAKE_CTEST_COMMAND}" --output-on-failure)
add_test(NAME consumer.pkg_config
    COMMAND "${CMAKE_COMMAND}" "-DPREFIX=${prefix}" "-DCXX=${CMAKE_CXX_COMPILER}"
            "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/project/main.cpp"
            "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/pkgconfig_main" "${CXFORM_EMULATOR_ARG}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/pkg_config_check.cmake")
set_tests_properties(consumer.install PROPERTIES FIXTURES_SETUP cxform_installed LABELS consumer)
set_tests_properties(consumer.find_package consumer.pkg_config PROPERTIES
    FIXTURES_REQUIRED cxform_installed LABELS consumer)
