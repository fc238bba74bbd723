cmake_minimum_required(VERSION 3.23)  # FILE_SET HEADERS

project(cxform
    VERSION 0.1.0
    DESCRIPTION "Header-only C++20 linear transforms evaluated at compile time (3D Math Primer, ch. 5)"
    HOMEPAGE_URL "https://example.invalid/cxform"
    LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(CXFORM_BUILD_TESTS "Build cxform's static and runtime tests" ${PROJECT_IS_TOP_LEVEL})
option(CXFORM_BUILD_EXAMPLES "Build cxform's examples" ${PROJECT_IS_TOP_LEVEL})
option(CXFORM_BUILD_BENCHMARKS "Build cxform's benchmarks (Google Benchmark, MPFR)" OFF)
option(CXFORM_BUILD_TOOLS "Build cxform-bake and the other tools" ${PROJECT_IS_TOP_LEVEL})
option(CXFORM_SANITIZE "Build the runtime tests with -fsanitize=address,undefined" OFF)

# --- the library -----------------------------------------------------------------------------
file(GLOB_RECURSE CXFORM_HEADERS CONFIGURE_DEPENDS
    RELATIVE "${PROJECT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/include/*.hpp")

add_library(cxform INTERFACE)
add_library(cxform::cxform ALIAS cxform)
target_compile_features(cxform INTERFACE cxx_std_20)
# The target carries include paths and the C++20 requirement only: nothing lands on a consumer's
# compile line. The same-bits guarantee is kept by the headers themselves (docs/determinism.md).
target_sources(cxform INTERFACE
    FILE_SET HEADERS BASE_DIRS "${PROJECT_SOURCE_DIR}/include" FILES ${CXFORM_HEADERS})

# Boost.Hana is needed only by the Hana-based headers (pipeline.hpp, bake.hpp): cxform::hana adds
# it, cxform::cxform does not.
find_package(Boost 1.74 CONFIG QUIET)
if(NOT Boost_FOUND)
    find_package(Boost 1.74 QUIET)
endif()
add_library(cxform_hana INTERFACE)
add_library(cxform::hana ALIAS cxform_hana)
set_target_properties(cxform_hana PROPERTIES EXPORT_NAME hana)
target_link_libraries(cxform_hana INTERFACE cxform)
if(Boost_FOUND)
    target_link_libraries(cxform_hana INTERFACE Boost::headers)
endif()

# --- install: headers, CMake package (config + version), pkg-config -----------------------
install(TARGETS cxform cxform_hana EXPORT cxformTargets FILE_SET HEADERS)
set(CXFORM_CMAKE_DIR "${CMAKE_INSTALL_DATAROOTDIR}/cmake/cxform")
install(EXPORT cxformTargets NAMESPACE cxform:: DESTINATION "${CXFORM_CMAKE_DIR}")
configure_package_config_file(cmake/cxformConfig.cmake.in
    "${PROJECT_BINARY_DIR}/cxformConfig.cmake" INSTALL_DESTINATION "${CXFORM_CMAKE_DIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/cxformConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES "${PROJECT_BINARY_DIR}/cxformConfig.cmake"
              "${PROJECT_BINARY_DIR}/cxformConfigVersion.cmake"
        DESTINATION "${CXFORM_CMAKE_DIR}")
configure_file(cmake/cxform.pc.in "${PROJECT_BINARY_DIR}/cxform.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/cxform.pc" DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/pkgconfig")
install(FILES LICENSE DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/doc/cxform")

# --- the project's own targets ----------------------------------------------------------------
if(CXFORM_BUILD_TESTS OR CXFORM_BUILD_EXAMPLES OR CXFORM_BUILD_BENCHMARKS OR CXFORM_BUILD_TOOLS)
    include(cmake/CxformDevelopment.cmake)
endif()
if(CXFORM_BUILD_TESTS)
    enable_testing()
    add_subdirectory(static_tests)
    add_subdirectory(tests)
endif()
if(CXFORM_BUILD_EXAMPLES)
    add_subdirectory(examples)
endif()
if(CXFORM_BUILD_TOOLS)
    add_subdirectory(tools)
endif()
# The README's main job (`cmake --workflow --preset demo`) builds the target run_demo. The tools
# define it (cxform-bake on an example); without them, the example demo stands in.
if(NOT TARGET run_demo AND TARGET cxform_demo)
    add_custom_target(run_demo COMMAND cxform_demo USES_TERMINAL
        COMMENT "cxform demo: transforms baked at compile time")
endif()
if(CXFORM_BUILD_BENCHMARKS)
    add_subdirectory(bench)
endif()
