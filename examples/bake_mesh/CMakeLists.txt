# bake_mesh: a cube baked at compile time with cxform::bake, and a check of its object file.
add_executable(cxform_bake_mesh bake_mesh.cpp)
target_link_libraries(cxform_bake_mesh PRIVATE cxform::hana cxform_warnings)
add_executable(cxform_bake_mesh_runtime bake_mesh_runtime.cpp)
target_link_libraries(cxform_bake_mesh_runtime PRIVATE cxform::hana cxform_warnings)
# The object file under test (the same source, compiled on its own so its path is known).
add_library(cxform_bake_mesh_object OBJECT bake_mesh.cpp)
target_link_libraries(cxform_bake_mesh_object PRIVATE cxform::hana cxform_warnings)

if(CXFORM_BUILD_TESTS)
    add_test(NAME example.bake_mesh.runs COMMAND cxform_bake_mesh)
    add_test(NAME example.bake_mesh.object_check
        COMMAND "${CMAKE_COMMAND}" "-DOBJECT=$<TARGET_OBJECTS:cxform_bake_mesh_object>"
                "-DRUNTIME=$<TARGET_FILE:cxform_bake_mesh_runtime>" "-DNM=${CMAKE_NM}"
                "-DOBJDUMP=${CMAKE_OBJDUMP}" "-DOBJCOPY=${CMAKE_OBJCOPY}" "${CXFORM_EMULATOR_ARG}"
                -P "${CMAKE_CURRENT_SOURCE_DIR}/object_check.cmake")
    set_tests_properties(example.bake_mesh.runs example.bake_mesh.object_check PROPERTIES LABELS "example")
endif()
