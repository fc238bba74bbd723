# A separate project using cxform_bake() the way users do: through find_package(cxform) (the
# installed package), or add_subdirectory() of cxform's source (-DCXFORM_SOURCE_DIR=...).
cmake_minimum_required(VERSION 3.23)
project(cxform_bake_consumer LANGUAGES C CXX ASM)

if(CXFORM_SOURCE_DIR)
    set(CXFORM_BUILD_TOOLS ON CACHE BOOL "" FORCE)
    set(CXFORM_BUILD_TESTS OFF CACHE BOOL "" FORCE)
    set(CXFORM_BUILD_EXAMPLES OFF CACHE BOOL "" FORCE)
    add_subdirectory("${CXFORM_SOURCE_DIR}" cxform)
else()
    find_package(cxform 0.1 REQUIRED CONFIG)
endif()

set(BAKE_INPUT "${CMAKE_CURRENT_SOURCE_DIR}/mesh.obj" CACHE FILEPATH "the mesh to bake")
set(BAKE_EXPRESSION "rotation_z(90deg) * translation(0, 0, 1)" CACHE STRING "the transform")

add_executable(app main.cpp)
target_link_libraries(app PRIVATE cxform::cxform)
cxform_bake(TARGET app INPUT "${BAKE_INPUT}" EXPRESSION "${BAKE_EXPRESSION}" OUTPUT baked/mesh_c.h)
cxform_bake(TARGET app INPUT "${BAKE_INPUT}" EXPRESSION "${BAKE_EXPRESSION}" OUTPUT baked/mesh_cpp.hpp FORMAT cpp)
cxform_bake(TARGET app INPUT "${BAKE_INPUT}" EXPRESSION "${BAKE_EXPRESSION}" OUTPUT baked/mesh_bin.h FORMAT bin
            LAYOUT separate)

enable_testing()
add_test(NAME app COMMAND app)
