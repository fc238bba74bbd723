# cxform_bake(): bake a transform (and a mesh) into generated sources as a build step.
#
#   cxform_bake(TARGET app
#               [INPUT mesh.obj|scene.gltf|scene.glb]      # optional: no mesh = the matrix only
#               EXPRESSION "rotation_y(30deg) * scale(2)"  # or EXPRESSION_FILE file
#               OUTPUT baked/mesh.h                        # relative: to the current binary dir
#               [FORMAT c|cpp|json|bin] [TYPE float|double|q15|q31] [NAME symbol]
#               [LAYOUT separate|interleaved] [POINTS] [PER_NODE])
#
# Adds a custom command running cxform::cxform-bake, re-run when the input, the expression, an
# option or the tool changes (the expression and options live in a stamp file rewritten only
# when they change, so every generator sees the change), adds the outputs to TARGET's sources and
# OUTPUT's folder to its include path. FORMAT bin also writes <stem>.bin and <stem>.S (added to
# TARGET): the project must enable the ASM language (project(... ASM) or enable_language(ASM)).
# NAME defaults to the output file's stem. Distributed under the Boost Software License, Version 1.0.
function(cxform_bake)
    cmake_parse_arguments(arg "POINTS;PER_NODE" "TARGET;INPUT;EXPRESSION;EXPRESSION_FILE;OUTPUT;FORMAT;TYPE;NAME;LAYOUT" ""
                          ${ARGN})
    if(arg_UNPARSED_ARGUMENTS)
        message(FATAL_ERROR "cxform_bake: unknown arguments: ${arg_UNPARSED_ARGUMENTS}")
    endif()
    foreach(required TARGET OUTPUT)
        if(NOT arg_${required})
            message(FATAL_ERROR "cxform_bake: ${required} is required")
        endif()
    endforeach()
    if(NOT TARGET "${arg_TARGET}")
        message(FATAL_ERROR "cxform_bake: '${arg_TARGET}' is not a target")
    endif()
    if(NOT TARGET cxform::cxform-bake)
        message(FATAL_ERROR "cxform_bake: the target cxform::cxform-bake does not exist (find_package(cxform) with "
            "the tool installed, or add_subdirectory(cxform) with CXFORM_BUILD_TOOLS ON)")
    endif()
    if((DEFINED arg_EXPRESSION) EQUAL (DEFINED arg_EXPRESSION_FILE))
        message(FATAL_ERROR "cxform_bake: give EXPRESSION or EXPRESSION_FILE (one of them)")
    endif()
    if(NOT arg_FORMAT)
        set(arg_FORMAT c)
    endif()
    cmake_path(ABSOLUTE_PATH arg_OUTPUT BASE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" NORMALIZE OUTPUT_VARIABLE output)
    cmake_path(GET output PARENT_PATH out_dir)
    cmake_path(GET output STEM stem)
    if(NOT arg_NAME)
        string(MAKE_C_IDENTIFIER "${stem}" arg_NAME)
    endif()

    set(args -f "${arg_FORMAT}" -n "${arg_NAME}")
    foreach(k TYPE LAYOUT)
        if(arg_${k})
            string(TOLOWER "${k}" opt)
            list(APPEND args "--${opt}" "${arg_${k}}")
        endif()
    endforeach()
    if(arg_POINTS)
        list(APPEND args --points)
    endif()
    if(arg_PER_NODE)
        list(APPEND args --per-node)
    endif()
    set(depends cxform::cxform-bake "$<TARGET_FILE:cxform::cxform-bake>")
    if(arg_INPUT)
        cmake_path(ABSOLUTE_PATH arg_INPUT BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" NORMALIZE OUTPUT_VARIABLE input)
        list(APPEND args --mesh "${input}")
        list(APPEND depends "${input}")
        if(input MATCHES "\\.gltf$")
            # A .gltf names its .bin (and maybe more) inside: depend on the buffers beside it too.
            cmake_path(GET input PARENT_PATH in_dir)
            file(GLOB buffers "${in_dir}/*.bin")
            list(APPEND depends ${buffers})
        endif()
    endif()
    # The expression and the options in stamp files rewritten only when their text changes: a
    # changed expression re-bakes with every generator (Makefiles do not track command lines).
    set(stamp_dir "${CMAKE_CURRENT_BINARY_DIR}/cxform_bake/${arg_TARGET}")
    string(MAKE_C_IDENTIFIER "${arg_OUTPUT}" id)
    set(options_stamp "${stamp_dir}/${id}.options")
    file(CONFIGURE OUTPUT "${options_stamp}" CONTENT "${args}\n" @ONLY)
    list(APPEND depends "${options_stamp}")
    if(DEFINED arg_EXPRESSION)
        set(expression_file "${stamp_dir}/${id}.expression")
        file(CONFIGURE OUTPUT "${expression_file}" CONTENT "${arg_EXPRESSION}\n" @ONLY)
    else()
        cmake_path(ABSOLUTE_PATH arg_EXPRESSION_FILE BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" NORMALIZE
                   OUTPUT_VARIABLE expression_file)
    endif()
    list(APPEND depends "${expression_file}")

    set(outputs "${output}")
    if(arg_FORMAT STREQUAL "bin")
        get_property(languages GLOBAL PROPERTY ENABLED_LANGUAGES)
        if(NOT "ASM" IN_LIST languages)
            message(FATAL_ERROR "cxform_bake: FORMAT bin writes an assembler file: enable the ASM language "
                "(project(... LANGUAGES C CXX ASM) or enable_language(ASM))")
        endif()
        string(REGEX REPLACE "\\.(h|hpp|hh|hxx)$" "" base "${output}")
        list(APPEND outputs "${base}.bin" "${base}.S")
    endif()
    file(MAKE_DIRECTORY "${out_dir}")
    add_custom_command(OUTPUT ${outputs}
        COMMAND cxform::cxform-bake ${args} -e "${expression_file}" -o "${output}"
        DEPENDS ${depends}
        COMMENT "cxform-bake: ${arg_OUTPUT}"
        VERBATIM)
    target_sources("${arg_TARGET}" PRIVATE ${outputs})
    if(arg_FORMAT STREQUAL "bin")
        # The .S includes the .bin by path: re-assemble when the data change.
        set_source_files_properties("${base}.S" PROPERTIES OBJECT_DEPENDS "${base}.bin")
    endif()
    target_include_directories("${arg_TARGET}" PRIVATE "${out_dir}")
endfunction()
