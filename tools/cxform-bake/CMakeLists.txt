# cxform-bake: bakes a cxform transform expression (and an OBJ or glTF mesh) into C / C++ / JSON
# source or binary data.

# Header-only libraries from the host's packages (Debian: libcli11-dev). A cross build reaches
# them through a folder holding only links to them, so the host's /usr/include never joins its
# compile line (host C headers would leak in); a native build uses them where they are.
function(cxform_bake_host_headers out)
    set(dirs)
    set(farm "${CMAKE_CURRENT_BINARY_DIR}/host-headers")
    foreach(spec IN LISTS ARGN)  # spec: <entry in the include folder>=<file it must contain>=<package>
        string(REPLACE "=" ";" spec "${spec}")
        list(GET spec 0 entry)
        list(GET spec 1 probe)
        list(GET spec 2 package)
        string(MAKE_C_IDENTIFIER "${entry}" id)
        find_path(CXFORM_BAKE_${id}_DIR "${probe}" PATHS /usr/include /usr/local/include NO_CMAKE_FIND_ROOT_PATH)
        if(NOT CXFORM_BAKE_${id}_DIR)
            message(FATAL_ERROR "cxform-bake needs ${probe} (Debian/Ubuntu: sudo apt-get install ${package}; "
                "or configure with -DCXFORM_BUILD_TOOLS=OFF)")
        endif()
        if(CMAKE_CROSSCOMPILING)
            file(MAKE_DIRECTORY "${farm}")
            file(CREATE_LINK "${CXFORM_BAKE_${id}_DIR}/${entry}" "${farm}/${entry}" SYMBOLIC)
            list(APPEND dirs "${farm}")
        elseif(NOT CXFORM_BAKE_${id}_DIR IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
            list(APPEND dirs "${CXFORM_BAKE_${id}_DIR}")
        endif()
    endforeach()
    list(REMOVE_DUPLICATES dirs)
    set(${out} "${dirs}" PARENT_SCOPE)
endfunction()
cxform_bake_host_headers(cxform_bake_cli11 "CLI=CLI/CLI.hpp=libcli11-dev")
# glTF: Debian's tinygltf used header-only (its implementation compiled here, for this C++
# library and target), with nlohmann/json.
cxform_bake_host_headers(cxform_bake_gltf "tiny_gltf.h=tiny_gltf.h=libtinygltf-dev"
    "nlohmann=nlohmann/json.hpp=nlohmann-json3-dev")
add_library(cxform_bake_tinygltf STATIC src/tinygltf.cpp)
target_include_directories(cxform_bake_tinygltf SYSTEM PUBLIC ${cxform_bake_gltf})
target_compile_features(cxform_bake_tinygltf PUBLIC cxx_std_20)
set(cxform_bake_gltf_defs TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE TINYGLTF_NO_EXTERNAL_IMAGE)
target_compile_definitions(cxform_bake_tinygltf PUBLIC ${cxform_bake_gltf_defs})

add_library(cxform_bake_core STATIC src/expression.cpp src/obj.cpp src/gltf.cpp src/core.cpp)
target_include_directories(cxform_bake_core PUBLIC src)
target_link_libraries(cxform_bake_core PUBLIC cxform::cxform cxform_bake_tinygltf PRIVATE cxform_warnings)
add_executable(cxform-bake src/main.cpp)
target_include_directories(cxform-bake SYSTEM PRIVATE ${cxform_bake_cli11})
target_link_libraries(cxform-bake PRIVATE cxform_bake_core cxform_warnings)
if(CXFORM_SANITIZE)
    foreach(t cxform_bake_core cxform_bake_tinygltf cxform-bake)
        target_compile_options(${t} PRIVATE ${CXFORM_SANITIZER_FLAGS})
        target_link_options(${t} PRIVATE ${CXFORM_SANITIZER_FLAGS})
    endforeach()
endif()
add_executable(cxform::cxform-bake ALIAS cxform-bake)
# Installed with the package: find_package(cxform) gives the imported executable
# cxform::cxform-bake and the function cxform_bake() (cmake/CxformBake.cmake), which an
# add_subdirectory(cxform) build gets from here.
install(TARGETS cxform-bake EXPORT cxformBakeTargets RUNTIME COMPONENT tools)
install(EXPORT cxformBakeTargets NAMESPACE cxform:: DESTINATION "${CXFORM_CMAKE_DIR}" COMPONENT tools)
install(FILES cmake/CxformBake.cmake DESTINATION "${CXFORM_CMAKE_DIR}")
include(cmake/CxformBake.cmake)

# The README's main job: `cmake --workflow --preset demo` builds this target, which prints a
# baked header.
add_custom_target(run_demo
    COMMAND cxform-bake --name demo_transform
            "rotation(axis(0.6, 0.8, 0), 30deg) * scale(2, 2, 1) * translation(1, 0, 0)"
    USES_TERMINAL VERBATIM
    COMMENT "cxform-bake: a rotation, a scale and a translation baked into a C header")

# --- libFuzzer target (Clang sanitizer builds): the parser, the evaluator, the OBJ and glTF readers
# Debian's libFuzzer runtime is built for libstdc++: with -stdlib=libc++ it does not link. The
# fuzzer links the ASan+UBSan-built core, which also gets libFuzzer's coverage instrumentation
# (-fsanitize=fuzzer-no-link), so each source is compiled once per build (compiling it a second
# time for the fuzzer cost the Clang leg about 75 CPU-seconds).
include(CheckCXXSourceCompiles)
check_cxx_source_compiles("#include <version>\n#ifndef _LIBCPP_VERSION\n#error\n#endif\nint main() {}"
    CXFORM_BAKE_LIBCXX)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND CXFORM_SANITIZE AND NOT CXFORM_BAKE_LIBCXX
   AND NOT CMAKE_CROSSCOMPILING)
    foreach(t cxform_bake_core cxform_bake_tinygltf)
        target_compile_options(${t} PRIVATE -fsanitize=fuzzer-no-link)
    endforeach()
    set(CXFORM_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
    add_executable(cxform_bake_fuzz fuzz/fuzz_bake.cpp)
    target_link_libraries(cxform_bake_fuzz PRIVATE cxform_bake_core cxform_warnings)
    target_compile_options(cxform_bake_fuzz PRIVATE ${CXFORM_FUZZ_FLAGS} -g)
    target_link_options(cxform_bake_fuzz PRIVATE ${CXFORM_FUZZ_FLAGS})
    # A bounded fuzzing session (not part of `ctest`): `cmake --build B --target fuzz_bake`.
    add_custom_target(fuzz_bake
        COMMAND "${CMAKE_COMMAND}" -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus"
        COMMAND cxform_bake_fuzz -max_total_time=60 -max_len=512 -print_final_stats=1
                "-artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/"
                "${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus" "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus"
        USES_TERMINAL VERBATIM
        COMMENT "libFuzzer: 60 s on cxform-bake's parser and OBJ reader")
endif()

if(NOT CXFORM_BUILD_TESTS)
    return()
endif()

# --- CLI tests ---------------------------------------------------------------------------------
set(run_cli "${CMAKE_CURRENT_SOURCE_DIR}/tests/run_cli.cmake")
set(inputs "${CMAKE_CURRENT_SOURCE_DIR}/tests/inputs")
set(golden "${CMAKE_CURRENT_SOURCE_DIR}/tests/golden")
set(example "rotation(axis(0.6, 0.8, 0), 30deg) * scale(2, 2, 1) * translation(1, 0, 0)")
# A cross build runs the tool (and the test programs) through the emulator (qemu-user): a ;-list
# passed whole in one quoted -D argument (escaped once more where it goes through a list).
string(REPLACE ";" "\\;" emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
separate_arguments(cxx_flags UNIX_COMMAND "${CMAKE_CXX_FLAGS}")

# cxform_bake_test(<name> [RC n] [OUT regex] [ERR regex] [GOLDEN file] [STDIN file] [JSON] ARGS ...)
function(cxform_bake_test name)
    cmake_parse_arguments(arg "JSON" "RC;OUT;ERR;GOLDEN;STDIN;OUTPUT" "ARGS" ${ARGN})
    set(defs "-DTOOL=$<TARGET_FILE:cxform-bake>" "-DEMULATOR=${emulator}")
    string(REPLACE ";" "\\;" args "${arg_ARGS}")
    list(APPEND defs "-DARGS=${args}")
    foreach(k RC OUT ERR GOLDEN STDIN OUTPUT)
        if(DEFINED arg_${k})
            set(var "${k}")
            if(k MATCHES "^(RC|OUT|ERR)$")
                set(var "EXPECT_${k}")
            endif()
            list(APPEND defs "-D${var}=${arg_${k}}")
        endif()
    endforeach()
    if(arg_JSON)
        list(APPEND defs "-DJSON=ON")
    endif()
    add_test(NAME "bake.cli.${name}" COMMAND "${CMAKE_COMMAND}" ${defs} -P "${run_cli}")
    set_tests_properties("bake.cli.${name}" PROPERTIES LABELS "cli")
endfunction()

# Conventions.
cxform_bake_test(help ARGS --help OUT "Usage: cxform-bake .*Exit status: 0 success, 1 bad input")
cxform_bake_test(version ARGS --version OUT "^cxform-bake [0-9]+\\.[0-9]+\\.[0-9]+\n$")
cxform_bake_test(no_arguments RC 2 ERR "no expression given")
cxform_bake_test(unknown_option RC 2 ERR "unknown option '--frobnicate'" ARGS --frobnicate "identity()")
cxform_bake_test(bad_type RC 2 ERR "unknown type 'half'" ARGS --type half "identity()")
cxform_bake_test(bad_format RC 2 ERR "unknown format 'xml'" ARGS -f xml "identity()")
cxform_bake_test(bad_name RC 2 ERR "'1abc' is not a C identifier" ARGS --name 1abc "identity()")
cxform_bake_test(keyword_name RC 2 ERR "--name 'float' is a C or C\\+\\+ keyword" ARGS --name float "identity()")
cxform_bake_test(keyword_name_int RC 2 ERR "--name 'int' is a C or C\\+\\+ keyword" ARGS --name int "identity()")
# Names that would break the generated headers: more keywords, the library's namespaces, the
# names <stdint.h> defines.
foreach(n static_assert wchar_t co_await xor_eq)
    cxform_bake_test(keyword_name_${n} RC 2 ERR "--name '${n}' is (a C or C\\+\\+ keyword|reserved)" ARGS --name ${n} "identity()")
endforeach()
foreach(n std cxform NULL EOF int16_t int32_t INT16_MAX a__b)
    cxform_bake_test(reserved_name_${n} RC 2 ERR "--name '${n}' is reserved" ARGS --name ${n} "identity()")
endforeach()
# The include guard keeps the name's case: -n demo and -n DEMO differ.
cxform_bake_test(guard_keeps_case OUT "#ifndef CXFORM_BAKE_DEMO_H\n#define CXFORM_BAKE_DEMO_H\n" ARGS -n DEMO "identity()")
cxform_bake_test(missing_value RC 2 ERR "needs a value" ARGS --type)
# An empty file name is a usage error, not "option not given".
foreach(o mesh output expression-file)
    cxform_bake_test(empty_${o} RC 2 ERR "option --${o} needs a file, not an empty name" ARGS --${o}= "identity()")
endforeach()
cxform_bake_test(two_expressions RC 2 ERR "more than one expression" ARGS "identity()" "identity()")
cxform_bake_test(missing_mesh RC 1 ERR "no_such\\.obj: error: cannot open" ARGS --mesh no_such.obj "identity()")
cxform_bake_test(missing_expression_file RC 1 ERR "nope\\.txt: error: cannot open" ARGS -e nope.txt)
if(EXISTS /dev/full)
    # A write error (full disk) is reported, naming the file, not a silent success.
    cxform_bake_test(output_write_error RC 1 ERR "/dev/full: error: write failed" ARGS -o /dev/full "identity()")
endif()
cxform_bake_test(expression_from_stdin STDIN "${inputs}/expression.txt" ARGS -e - -t double
    OUT "\\{-0x1p\\+0 /\\* -1 \\*/, 0x0p\\+0 /\\* 0 \\*/, 0x0p\\+0 /\\* 0 \\*/, 0x0p\\+0 /\\* 0 \\*/\\}")
cxform_bake_test(mesh_from_stdin STDIN "${inputs}/truncated.obj" RC 1
    ERR "<stdin>:2: error: 'v' needs 3 coordinates, found 2" ARGS --mesh - "identity()")

# Golden outputs (exact text). The 90° cases are exact and checked by hand in the goldens; the
# others are pinned regressions, proven right by the bake.verify tests below.
cxform_bake_test(golden_c_float GOLDEN "${golden}/example_float.h" ARGS --name demo_transform "${example}")
cxform_bake_test(golden_c_double_quarter_turn GOLDEN "${golden}/quarter_turn_double.h"
    ARGS -t double -n quarter "rotation_z(90deg) * translation(1, 2, 3)")
cxform_bake_test(golden_cpp_float GOLDEN "${golden}/example_float.hpp" ARGS -f cpp -n demo_transform "${example}")
cxform_bake_test(golden_json_double JSON GOLDEN "${golden}/example_double.json"
    ARGS -f json -t double -n demo_transform "${example}")
cxform_bake_test(golden_c_q15 GOLDEN "${golden}/rotation_q15.h" ARGS -t q15 -n rz30 "rotation_z(30deg)")
cxform_bake_test(golden_c_q31 GOLDEN "${golden}/rotation_q31.h" ARGS -t q31 -n rz30 "rotation_z(30deg)")
cxform_bake_test(golden_mesh_c GOLDEN "${golden}/cube_float.h"
    ARGS -n cube --mesh "${inputs}/cube.obj" "scale(2, 1, 0.5) * rotation_y(90deg) * translation(0, 1, 0)")
cxform_bake_test(golden_mesh_json JSON GOLDEN "${golden}/cube_double.json"
    ARGS -f json -t double -n cube --mesh "${inputs}/cube.obj" "scale(2, 1, 0.5) * rotation_y(90deg)")

# Indexed meshes (OBJ faces: triangles, a quad split along its shorter diagonal, a pentagon as a
# fan; v/vt/vn corners with negative indices; groups), both layouts. Checked by hand: R_z(90°)
# maps (1, 0, 0) to (0, 1, 0), then z + 1; the tip's normal (0, 0.6, 0.8) becomes (-0.6, 0, 0.8).
cxform_bake_test(golden_indexed_c GOLDEN "${golden}/indexed_float.h" ERR "cxform-bake: warning: .*1 face with more than 4 corners"
    ARGS -n indexed --mesh "${inputs}/indexed.obj" "rotation_z(90deg) * translation(0, 0, 1)")
cxform_bake_test(golden_indexed_interleaved_c GOLDEN "${golden}/indexed_interleaved_float.h"
    ARGS -n indexed --layout interleaved --mesh "${inputs}/indexed.obj" "rotation_z(90deg) * translation(0, 0, 1)")
cxform_bake_test(bad_layout RC 2 ERR "unknown layout 'aos'" ARGS --layout aos "identity()")
cxform_bake_test(points_without_mesh RC 2 ERR "--points needs a --mesh" ARGS --points "identity()")
cxform_bake_test(bin_without_output RC 2 ERR "give the header's path with -o" ARGS -f bin "identity()")
cxform_bake_test(obj_empty RC 1 ERR "^cxform-bake: [^\n]*empty\\.obj: error: the mesh is empty" ARGS --mesh "${inputs}/empty.obj" "identity()")
cxform_bake_test(obj_empty_points RC 1 ERR "empty\\.obj: error: the mesh is empty" ARGS --points --mesh "${inputs}/empty.obj" "identity()")
cxform_bake_test(obj_no_faces RC 1 ERR "no_faces\\.obj: error: the mesh has no faces .*--points"
    ARGS --mesh "${inputs}/no_faces.obj" "identity()")
cxform_bake_test(obj_mixed_attributes RC 1
    ERR "mixed_attributes\\.obj:6: error: face corner '1' has no uv, unlike the first face \\(line 5\\)"
    ARGS --mesh "${inputs}/mixed_attributes.obj" "identity()")
cxform_bake_test(obj_bad_index RC 1 ERR "bad_index\\.obj:4: error: face refers to position 4, but 3 are defined before this line"
    ARGS --mesh "${inputs}/bad_index.obj" "identity()")
cxform_bake_test(obj_zero_index RC 1 ERR "zero_index\\.obj:4: error: face index 0: OBJ indices start at 1"
    ARGS --mesh "${inputs}/zero_index.obj" "identity()")
cxform_bake_test(obj_short_face RC 1 ERR "short_face\\.obj:3: error: 'f' needs at least 3 corners, found 2"
    ARGS --mesh "${inputs}/short_face.obj" "identity()")

# glTF 2.0 scenes (tests/inputs/gltf/, made by make_scene.py): the node hierarchy composed (TRS with
# a quaternion, a column-major matrix), float and normalized-integer accessors, .gltf + .bin and
# .glb. Checked by hand: node "base" (scale 2, a quarter turn about y, translation (1, 2, 3)) maps
# the quad's (-1, -1, 0) to (1, 0, 5) and its normal (0, 0, 1) to (1, 0, 0); "arm" (scale z by 0.5,
# then y + 4, then base's) maps (0, 0.25, 0.1) to (1.1, 10.5, 3).
set(gltf "${inputs}/gltf")
cxform_bake_test(golden_gltf_c GOLDEN "${golden}/scene_float.h" ERR "primitive 1: points or lines \\(mode 1\\) skipped"
    ARGS -n scene --mesh "${gltf}/scene.gltf" "identity()")
cxform_bake_test(golden_glb_c GOLDEN "${golden}/scene_float.h" ARGS -n scene --mesh "${gltf}/scene.glb" "identity()")
cxform_bake_test(golden_gltf_per_node_json JSON GOLDEN "${golden}/scene_per_node_double.json"
    ARGS -f json -t double -n scene --per-node --mesh "${gltf}/scene.gltf" "identity()")
cxform_bake_test(golden_gltf_quantized_json JSON GOLDEN "${golden}/quantized_float.json"
    ARGS -f json -n q --mesh "${gltf}/quantized.gltf" "identity()")
cxform_bake_test(gltf_points RC 2 ERR "--points applies to OBJ" ARGS --points --mesh "${gltf}/scene.gltf" "identity()")
cxform_bake_test(per_node_obj RC 2 ERR "--per-node applies to glTF" ARGS --per-node --mesh "${inputs}/cube.obj" "identity()")
cxform_bake_test(gltf_bad_bounds RC 1 ERR "bad_bounds\\.gltf: error: node 'q', mesh 0, primitive 0's POSITION: the accessor's data lie outside its buffer"
    ARGS --mesh "${gltf}/bad_bounds.gltf" "identity()")
cxform_bake_test(gltf_cycle RC 1 ERR "cycle\\.gltf: error: node 'a' is its own ancestor" ARGS --mesh "${gltf}/cycle.gltf" "identity()")
cxform_bake_test(gltf_not_affine RC 1 ERR "perspective\\.gltf: error: node 'q': the matrix is not affine"
    ARGS --mesh "${gltf}/perspective.gltf" "identity()")
cxform_bake_test(gltf_bad_rotation RC 1 ERR "bad_rotation\\.gltf: error: node 'q': the rotation is not a unit quaternion"
    ARGS --mesh "${gltf}/bad_rotation.gltf" "identity()")
cxform_bake_test(gltf_bad_index RC 1 ERR "bad_index\\.gltf: error: node 'q', mesh 0, primitive 0: index 7 is out of range \\(3 vertices\\)"
    ARGS --mesh "${gltf}/bad_index.gltf" "identity()")
cxform_bake_test(gltf_truncated RC 1 ERR "truncated\\.gltf: error: not a valid glTF 2\\.0 file"
    ARGS --mesh "${gltf}/truncated.gltf" "identity()")
cxform_bake_test(gltf_empty RC 1 ERR "empty\\.obj\\.glb: error: the file is empty" ARGS --mesh "${inputs}/empty.obj.glb" "identity()")

# Bad expressions: exit 1, a message, the expression and a caret under the offending column.
cxform_bake_test(non_unit_axis RC 1
    ERR "1:10: error: rotation: the axis \\(1, 1, 0\\) is not unit length.*write normalize\\(axis\\(1, 1, 0\\)\\)\n  rotation\\(axis\\(1, 1, 0\\), 30deg\\)\n           \\^"
    ARGS "rotation(axis(1, 1, 0), 30deg)")
cxform_bake_test(non_unit_normal RC 1 ERR "reflection: the normal .* not unit length.*normalize" ARGS "reflection(axis(0, 2, 0))")
cxform_bake_test(angle_without_unit RC 1 ERR "give a unit: 30deg" ARGS "rotation_z(30)")
cxform_bake_test(unbalanced RC 1 ERR "missing '\\)' for the '\\(' at column 6\n  scale\\(2, 2, 1\n               \\^" ARGS "scale(2, 2, 1")
cxform_bake_test(missing_star RC 1 ERR "expected '\\*' between transforms" ARGS "scale(2, 2, 1) rotation_z(1rad)")
cxform_bake_test(unknown_function RC 1 ERR "unknown function 'rotate_z'; did you mean rotation_z\\?" ARGS "rotate_z(30deg)")
cxform_bake_test(wrong_arity RC 1 ERR "shear_xy takes 2 arguments" ARGS "shear_xy(1)")
cxform_bake_test(nan RC 1 ERR "'nan' is not allowed: every value must be a finite number" ARGS "scale(nan, 1, 1)")
cxform_bake_test(inf RC 1 ERR "'inf' is not allowed" ARGS "translation(inf, 0, 0)")
cxform_bake_test(huge_literal RC 1 ERR "number 1e39 is out of range for float" ARGS "scale(1e39, 1, 1)")
cxform_bake_test(huge_literal_double RC 1 ERR "number 1e309 is out of range for double" ARGS -t double "scale(1e309, 1, 1)")
cxform_bake_test(overflow RC 1 ERR "overflow: the result is not finite" ARGS "scale(1e38, 1, 1) * scale(10, 1, 1)")
cxform_bake_test(singular_inverse RC 1 ERR "singular" ARGS "inverse(projection_xy())")
cxform_bake_test(not_rigid RC 1 ERR "not rigid.*use inverse" ARGS "rigid_inverse(scale(2, 1, 1))")
cxform_bake_test(not_a_transform RC 1 ERR "the expression is a vector, not a transform" ARGS "axis(1, 0, 0)")
# Orientation and camera functions (quat, Euler, look-at, perspective): the library's named
# preconditions as messages with a caret.
cxform_bake_test(quat_not_unit RC 1
    ERR "1:1: error: quat: the quaternion \\(1, 1, 0, 0\\) is not unit .*write normalize\\(quat\\(1, 1, 0, 0\\)\\)\n  quat\\(1, 1, 0, 0\\)\n  \\^"
    ARGS "quat(1, 1, 0, 0)")
cxform_bake_test(quat_zero RC 1 ERR "normalize: the quaternion \\(0, 0, 0, 0\\) is zero" ARGS "normalize(quat(0, 0, 0, 0))")
cxform_bake_test(slerp_not_unit RC 1 ERR "1:25: error: slerp: the quaternion \\(2, 0, 0, 0\\) is not unit"
    ARGS "slerp(quat(1, 0, 0, 0), quat(2, 0, 0, 0), 0.5)")
cxform_bake_test(euler_unknown_order RC 1 ERR "unknown function 'euler_intrinsic_zzy'; did you mean euler_intrinsic_zxy\\?"
    ARGS "euler_intrinsic_zzy(1deg, 2deg, 3deg)")
cxform_bake_test(euler_angle_without_unit RC 1 ERR "euler_extrinsic_xyz: the second angle must be an angle, not a number"
    ARGS "euler_extrinsic_xyz(1deg, 2, 3deg)")
cxform_bake_test(look_at_eye_equals_target RC 1
    ERR "1:12: error: look_at_rh: the eye \\(1, 2, 3\\) and the target \\(1, 2, 3\\) are the same point.*\\(look_at_eye_equals_target\\)"
    ARGS "look_at_rh(axis(1, 2, 3), axis(1, 2, 3), axis(0, 1, 0))")
cxform_bake_test(look_at_up_parallel RC 1
    ERR "1:42: error: look_at_lh: the up vector \\(0, 2, 0\\) is zero or parallel to the forward direction.*\\(look_at_up_parallel_to_forward\\)"
    ARGS "look_at_lh(axis(0, 0, 0), axis(0, 5, 0), axis(0, 2, 0))")
cxform_bake_test(perspective_near_zero RC 1 ERR "1:25: error: perspective: the near distance must be > 0 \\(near_must_be_positive\\)"
    ARGS "perspective(60deg, 1.5, 0, 100)")
cxform_bake_test(perspective_near_negative RC 1 ERR "\\(near_must_be_positive\\)" ARGS "perspective_infinite(60deg, 1.5, -1)")
cxform_bake_test(perspective_near_equals_far RC 1 ERR "1:28: error: perspective: the far distance must be greater than the near distance 1 \\(far_must_exceed_near\\)"
    ARGS "perspective(60deg, 1.5, 1, 1)")
cxform_bake_test(perspective_zero_aspect RC 1 ERR "1:20: error: perspective: the aspect ratio .* \\(aspect_must_be_positive\\)"
    ARGS "perspective(60deg, 0, 1, 2, direct3d)")
cxform_bake_test(perspective_bad_fov RC 1 ERR "1:13: error: perspective: the field of view must be in \\(0deg, 180deg\\) \\(field_of_view_must_be_in_0_180\\)"
    ARGS "perspective(180deg, 1.5, 1, 2)")
cxform_bake_test(perspective_convention_call RC 1 ERR "'vulkan' is a clip convention, written without parentheses"
    ARGS "perspective(60deg, 1.5, 1, 2, vulkan())")
cxform_bake_test(perspective_unknown_constant RC 1 ERR "1:33: error: expected '\\(' after 'gl'" ARGS "perspective(60deg, 1.5, 1, 2, gl)")
cxform_bake_test(perspective_mesh RC 1 ERR "1:59: error: a perspective transform cannot bake a mesh"
    ARGS --mesh "${inputs}/cube.obj" "look_at_rh(axis(1, 2, 3), axis(0, 0, 0), axis(0, 1, 0)) * perspective(60deg, 1.5, 0.1, 100)")
cxform_bake_test(perspective_rigid_inverse RC 1 ERR "rigid_inverse: a perspective transform is not rigid; use inverse"
    ARGS "rigid_inverse(perspective(60deg, 1.5, 1, 2))")
cxform_bake_test(perspective_singular_inverse RC 1 ERR "inverse: the 4x4 matrix is singular \\(matrix_is_singular\\)"
    ARGS "inverse(projection_xy() * perspective(60deg, 1.5, 1, 2))")
# A perspective's last column is data, written like the rest (C format: the whole 4x4).
cxform_bake_test(perspective_c OUT "\\{-0x0p\\+0f /\\* -0 \\*/, -0x0p\\+0f /\\* -0 \\*/, -0x1\\.0cccccp\\+0f /\\* -1\\.05 \\*/, -0x1p\\+0f /\\* -1 \\*/\\},\n    \\{0x0p\\+0f /\\* 0 \\*/, 0x0p\\+0f /\\* 0 \\*/, -0x1\\.066666p\\+1f /\\* -2\\.05 \\*/, 0x0p\\+0f /\\* 0 \\*/\\}"
    ARGS "perspective(90deg, 1, 1, 41)")
cxform_bake_test(empty_expression RC 1 ERR "<stdin>:1:1: error: empty expression" STDIN "${inputs}/empty.txt" ARGS -e -)
# A multi-line expression file: line:column of the error, the caret under that line only.
cxform_bake_test(multi_line_expression_file RC 1
    ERR "multi_line\\.txt:2:16: error: rotation_z: the angle must be an angle.*\n    \\* rotation_z\\(30\\)\n                 \\^\n$"
    ARGS -e "${inputs}/multi_line.txt")
cxform_bake_test(bad_character RC 1 ERR "unexpected '#'" ARGS "scale(2, 2, 2) # comment")
# Hints for the usual slips.
cxform_bake_test(hint_unit_after_space RC 1 ERR "1:15: error: no space between a number and its unit: write 90deg \\(or 90_deg\\)"
    ARGS "rotation_y(90 deg)")
cxform_bake_test(hint_degree_sign RC 1 ERR "1:14: error: '°' is not part of the syntax: write 90deg \\(or 90_deg\\)"
    ARGS "rotation_y(90°)")
cxform_bake_test(hint_times_sign RC 1 ERR "'×' is not part of the syntax: write '\\*'" ARGS "rotation_y(90deg) × scale(2)")
cxform_bake_test(hint_translate RC 1 ERR "unknown function 'translate'; did you mean translation\\?" ARGS "translate(1, 2, 3)")
cxform_bake_test(hint_misspelt RC 1 ERR "unknown function 'scael'; did you mean scale\\?" ARGS "scael(2)")
# Every message has the tool's prefix, warnings too.
cxform_bake_test(warning_prefix ERR "^cxform-bake: warning: matrix entry \\[0\\]\\[0\\] is 1\\.0, saturated" ARGS -t q15 "identity()")
cxform_bake_test(deep_nesting RC 1 ERR "nested too deeply"
    ARGS "inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(inverse(identity()")
cxform_bake_test(q15_out_of_range RC 1 ERR "matrix entry \\[0\\]\\[0\\] is 2, outside the fixed-point range" ARGS -t q15 "scale(2, 1, 1)")

# Bad OBJ files: exit 1, file and line named, never a crash.
cxform_bake_test(obj_truncated RC 1 ERR "truncated\\.obj:2: error: 'v' needs 3 coordinates, found 2 \\(truncated file\\?\\)"
    ARGS --mesh "${inputs}/truncated.obj" "identity()")
cxform_bake_test(obj_nan RC 1 ERR "nan\\.obj:2: error: 'nan' is not a finite decimal number" ARGS --mesh "${inputs}/nan.obj" "identity()")
cxform_bake_test(obj_huge RC 1 ERR "huge\\.obj:1: error: number 1e999 is out of range for float" ARGS --mesh "${inputs}/huge.obj" "identity()")
cxform_bake_test(obj_overflow RC 1 ERR "overflow\\.obj:1: error: the transformed position is not finite"
    ARGS --points --mesh "${inputs}/overflow.obj" "scale(10, 1, 1)")
cxform_bake_test(obj_binary RC 1 ERR "binary\\.obj:2: error: control byte 0" ARGS --mesh "${inputs}/binary.obj" "identity()")
cxform_bake_test(obj_long_line RC 1 ERR "long_line\\.obj:1: error: line longer than 4096 bytes" ARGS --mesh "${inputs}/long_line.obj" "identity()")
cxform_bake_test(obj_zero_normal RC 1 ERR "zero_normal\\.obj:4: error: the normal is zero" ARGS --mesh "${inputs}/zero_normal.obj" "identity()")
cxform_bake_test(obj_homogeneous RC 1 ERR "homogeneous position with w = 0\\.5" ARGS --mesh "${inputs}/homogeneous_w.obj" "identity()")
cxform_bake_test(obj_w_one OUT "\\{0x1p\\+0f /\\* 1 \\*/, 0x1p\\+1f /\\* 2 \\*/, 0x1\\.8p\\+1f /\\* 3 \\*/\\},\n    \\{0x1p\\+2f /\\* 4 \\*/"
    ARGS --points --mesh "${inputs}/w_one.obj" "identity()")
# The whole field must be the number (strtod would stop early), and one leading '+' is valid OBJ.
cxform_bake_test(obj_plus_sign OUT "\\{0x1p\\+0f /\\* 1 \\*/, 0x1p\\+1f /\\* 2 \\*/, 0x1\\.8p\\+1f /\\* 3 \\*/\\}"
    ARGS --points --mesh "${inputs}/plus_sign.obj" "identity()")
cxform_bake_test(obj_two_signs RC 1 ERR "two_signs\\.obj:1: error: malformed number '\\+-1'"
    ARGS --mesh "${inputs}/two_signs.obj" "identity()")
cxform_bake_test(obj_malformed_tiny RC 1 ERR "malformed_tiny\\.obj:1: error: malformed number '1e-999-5'"
    ARGS --mesh "${inputs}/malformed_tiny.obj" "identity()")
cxform_bake_test(obj_malformed_w RC 1 ERR "malformed_w\\.obj:1: error: malformed number '1-5'"
    ARGS --mesh "${inputs}/malformed_w.obj" "identity()")
cxform_bake_test(obj_q15_out_of_range RC 1
    ERR "/q15_out_of_range\\.obj:2: error: the transformed position's y is 1\\.5, outside the fixed-point range"
    ARGS -t q15 --points --mesh "${inputs}/q15_out_of_range.obj" "scale(0.5, 0.5, 0.5)")
cxform_bake_test(obj_singular_with_normals RC 1 ERR "cube\\.obj:11: error: the transform is singular"
    ARGS --mesh "${inputs}/cube.obj" "projection_xy()")

# --- bit-for-bit: the tool's output against the compiler's own constexpr evaluation -----------
# The C++ header carries, under CXFORM_BAKE_VERIFY, static_asserts comparing every baked value
# with the same expression evaluated by the compiler (std::bit_cast, so -0.0 ≠ +0.0 and every
# bit counts). Compiling it with the project's compiler is the test.
set(verify_dir "${CMAKE_CURRENT_BINARY_DIR}/verify")
function(cxform_bake_verify name)
    set(hdr "${verify_dir}/${name}.hpp")
    cxform_bake_test("verify_${name}_generate" OUTPUT "${hdr}" ARGS -f cpp -n "${name}" ${ARGN})
    file(MAKE_DIRECTORY "${verify_dir}")
    file(WRITE "${verify_dir}/${name}.cpp" "#include \"${name}.hpp\"\nint main() {}\n")
    add_test(NAME "bake.verify.${name}"
        COMMAND ${CXFORM_STATIC_COMPILE} -DCXFORM_BAKE_VERIFY "${verify_dir}/${name}.cpp")
    set_tests_properties("bake.cli.verify_${name}_generate" PROPERTIES FIXTURES_SETUP "verify_${name}")
    set_tests_properties("bake.verify.${name}" PROPERTIES FIXTURES_REQUIRED "verify_${name}" LABELS "cli")
endfunction()
cxform_bake_verify(example_float "${example}")
cxform_bake_verify(example_double -t double "${example}")
cxform_bake_verify(example_q15 -t q15 "rotation(axis(0.6, 0.8, 0), 30deg) * scale(0.5, 0.5, 1)")
cxform_bake_verify(example_q31 -t q31 "rotation_x(-0.125turn) * shear_xy(0.25, -0.5) * scale(0.5, 0.5, 0.5)")
cxform_bake_verify(everything_float
    "inverse(shear_xz(0.5, 0.25) * reflection(normalize(axis(1, 2, 3)))) * scale(normalize(axis(1, 1, 0)), 3) * rigid_inverse(rotation_y(1.25rad) * translation(axis(1, 2, 3))) * projection(axis(0, 0, 1)) * rotation_z(-0.3turn)")
# Orientation and camera: quaternions (with normalize and slerp) composed with affine transforms,
# every Euler order family, heading-pitch-bank, look-at, each clip convention, and the
# view-projection composite look_at * perspective (a general 4x4).
cxform_bake_verify(quat_float "rotation_z(30deg) * normalize(quat(0.9, 0.1, -0.3, 0.2)) * translation(1, 2, 3)")
cxform_bake_verify(quat_double -t double "quat(0.5, 0.5, 0.5, 0.5) * scale(2, 1, 1) * slerp(quat(1, 0, 0, 0), normalize(quat(1, 2, 3, 4)), 0.3)")
cxform_bake_verify(quat_q15 -t q15 "normalize(quat(1, 1, 1, 1)) * scale(0.5, 0.5, 0.5)")
cxform_bake_verify(euler_float
    "euler_intrinsic_zyx(30deg, 20deg, 10deg) * euler_extrinsic_xyz(0.1rad, -0.2rad, 0.3rad) * euler_intrinsic_zxz(0.125turn, 40deg, -70deg) * translation(1, 0, 0)")
cxform_bake_verify(euler_double -t double
    "heading_pitch_bank(30deg, -20deg, 170deg) * upright_to_object(10deg, 20deg, 30deg) * euler_extrinsic_yzy(1rad, 2rad, 3rad) * euler_intrinsic_yxz(90deg, 90deg, 0deg)")
cxform_bake_verify(look_at_float "look_at_rh(axis(1, 2, 3), axis(0, 0, 0), axis(0, 1, 0)) * look_at_lh(axis(-1, 0.5, 4), axis(0, 1, 0), axis(0.1, 1, 0))")
cxform_bake_verify(perspective_float "perspective(60deg, 1.5, 0.1, 100)")
cxform_bake_verify(perspective_double_conventions -t double
    "perspective(50deg, 1.7777778, 0.25, 500, direct3d) * perspective(1rad, 2, 1, 10, reversed(vulkan)) * perspective_infinite(0.2turn, 1.25, 0.5, reversed(metal))")
cxform_bake_verify(view_projection_float
    "rotation_y(15deg) * translation(0, -1, 0) * look_at_rh(axis(4, 3, 5), axis(0, 0.5, 0), axis(0, 1, 0)) * perspective(60deg, 1.5, 0.1, 100, vulkan) * scale(1, -1, 1)")
cxform_bake_verify(view_projection_double -t double
    "inverse(look_at_lh(axis(0, 0, -5), axis(0, 0, 0), axis(0, 1, 0)) * perspective(75deg, 1.25, 0.5, 50, direct3d)) * quat(0.5, 0.5, 0.5, 0.5)")
cxform_bake_verify(perspective_q31 -t q31 "perspective(120deg, 2, 0.5, 2, reversed(direct3d)) * scale(0.25, 0.25, 0.25)")
cxform_bake_verify(tiny_and_decimal_literals
    "scale(1e-40, 1.4e-45, 7) * translation(0.1, 3.4028234e38, -2.5e-39) * scale(0.3, 0.7, 1e-38)")
cxform_bake_verify(tiny_literals_double -t double
    "scale(4.9e-324, 2.2250738585072011e-308, 0.1) * translation(1e-310, 1.7976931348623157e308, 0.3)")
cxform_bake_verify(cube_float --mesh "${inputs}/cube.obj"
    "rotation(normalize(axis(1, 1, 1)), 30deg) * scale(2, 1, 0.5) * translation(0, 1, 0)")
cxform_bake_verify(cube_q15 -t q15 --mesh "${inputs}/cube.obj" "scale(0.5, 0.5, 0.5) * rotation_z(30deg)")
cxform_bake_verify(cube_double -t double --mesh "${inputs}/cube.obj" "shear_yz(0.5, 0.25) * rotation_x(10deg)")
cxform_bake_verify(indexed_float --mesh "${inputs}/indexed.obj"
    "rotation(normalize(axis(1, 2, 2)), 40deg) * scale(2, 1, 0.5) * shear_xy(0.25, 0.5) * translation(1, 2, 3)")
cxform_bake_verify(indexed_interleaved_double -t double --layout interleaved --mesh "${inputs}/indexed.obj"
    "reflection(normalize(axis(1, 1, 0))) * scale(0.5, 3, 1.5)")
cxform_bake_verify(indexed_q15 -t q15 --mesh "${inputs}/indexed.obj" "scale(0.25, 0.25, 0.25) * rotation_y(30deg)")
# glTF: every vertex checked against the compiler's composition of the node hierarchy (the nodes'
# TRS with cxform::quat / matrix, parents', times the expression).
cxform_bake_verify(gltf_float --mesh "${gltf}/scene.gltf" "rotation(normalize(axis(1, 2, 2)), 40deg) * scale(2, 1, 0.5)")
cxform_bake_verify(gltf_double_interleaved -t double --layout interleaved --mesh "${gltf}/scene.glb"
    "rotation(normalize(axis(1, 2, 2)), 40deg) * scale(2, 1, 0.5)")
cxform_bake_verify(gltf_per_node --per-node --mesh "${gltf}/scene.gltf" "shear_xy(0.25, 0.5) * translation(1, 2, 3)")
cxform_bake_verify(gltf_q15 -t q15 --mesh "${gltf}/scene.gltf" "scale(0.05, 0.05, 0.05)")
cxform_bake_verify(gltf_quantized --mesh "${gltf}/quantized.gltf" "scale(2, 1, 1)")
# A symbol named like the check's own locals (-n transform, -n normal_matrix): the check must
# still compare the baked data (named `::transform`), so a tampered header fails to compile.
cxform_bake_verify(transform --mesh "${inputs}/cube.obj" "scale(2, 2, 1)")
cxform_bake_verify(normal_matrix --mesh "${inputs}/cube.obj" "scale(2, 2, 1)")
foreach(name transform normal_matrix)
    add_test(NAME "bake.verify.${name}_tampered_setup"
        COMMAND "${CMAKE_COMMAND}" "-DIN=${verify_dir}/${name}.hpp" "-DOUT=${verify_dir}/${name}_tampered.hpp"
                "-DOUT_CPP=${verify_dir}/${name}_tampered.cpp" "-DFROM=0x1p+1f" "-DTO=0x1.8p+1f"
                -P "${CMAKE_CURRENT_SOURCE_DIR}/tests/tamper.cmake")
    add_test(NAME "bake.verify.${name}_tampered"
        COMMAND "${CMAKE_COMMAND}" "-DSOURCE=${verify_dir}/${name}_tampered.cpp" "-DEXPECT=static.assert"
                "-DCOMMAND=${CXFORM_STATIC_COMPILE};-DCXFORM_BAKE_VERIFY"
                -P "${PROJECT_SOURCE_DIR}/cmake/check_compile_fail.cmake")
    set_tests_properties("bake.verify.${name}_tampered_setup" PROPERTIES
        FIXTURES_REQUIRED "verify_${name}" FIXTURES_SETUP "tampered_${name}" LABELS "cli")
    set_tests_properties("bake.verify.${name}_tampered" PROPERTIES FIXTURES_REQUIRED "tampered_${name}" LABELS "cli")
endforeach()

# The C header holds the same bits as the C++ one (checked at run time) and compiles as C.
set(c_hdr "${verify_dir}/example_c.h")
cxform_bake_test(c_header_generate OUTPUT "${c_hdr}"
    ARGS -n example_c --mesh "${inputs}/cube.obj" "${example}")
cxform_bake_test(c_header_generate_cpp OUTPUT "${verify_dir}/example_cpp.hpp"
    ARGS -f cpp -n example_cpp --mesh "${inputs}/cube.obj" "${example}")
set_tests_properties(bake.cli.c_header_generate bake.cli.c_header_generate_cpp PROPERTIES
    FIXTURES_SETUP bake_c_header)
file(WRITE "${verify_dir}/c_vs_cpp.cpp" [=[
// The C header's arrays hold exactly the bits of the C++ header's constexpr values.
#include <cstring>
#include "example_c.h"
#include "example_cpp.hpp"
static_assert(sizeof(example_c) == sizeof(float) * 16);
int main() {
    const auto h = example_cpp.dense();
    int bad = std::memcmp(example_c, &h, sizeof example_c) != 0;
    bad |= std::memcmp(example_c_positions, example_cpp_positions.data(), sizeof example_c_positions) != 0;
    bad |= std::memcmp(example_c_normals, example_cpp_normals.data(), sizeof example_c_normals) != 0;
    bad |= std::memcmp(example_c_uvs, example_cpp_uvs.data(), sizeof example_c_uvs) != 0;
    bad |= std::memcmp(example_c_indices, example_cpp_indices.data(), sizeof example_c_indices) != 0;
    return bad;
}
]=])
add_test(NAME bake.c_header.same_bits_as_cpp
    COMMAND "${CMAKE_COMMAND}" -DCXX=${CMAKE_CXX_COMPILER} "-DCXX_FLAGS=${cxx_flags}" "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}"
            "-DDIR=${verify_dir}"
            "-DINCLUDE=${PROJECT_SOURCE_DIR}/include" -P "${CMAKE_CURRENT_SOURCE_DIR}/tests/compile_and_run.cmake")
set_tests_properties(bake.c_header.same_bits_as_cpp PROPERTIES FIXTURES_REQUIRED bake_c_header LABELS "cli")
# The binary output: the .S assembles with the project's compiler, and the data equal the C++
# header's bit for bit (separate and interleaved layouts, float and q15).
foreach(case separate_float interleaved_float separate_q15 interleaved_double)
    string(REPLACE "_" ";" parts "${case}")
    list(GET parts 0 layout)
    list(GET parts 1 type)
    set(expr "rotation(normalize(axis(1, 2, 2)), 40deg) * scale(2, 1, 0.5) * translation(1, 2, 3)")
    if(type STREQUAL "q15")
        set(expr "scale(0.25, 0.25, 0.25) * rotation_y(30deg)")
    endif()
    add_test(NAME bake.bin.${case}
        COMMAND "${CMAKE_COMMAND}" "-DTOOL=$<TARGET_FILE:cxform-bake>" "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}"
                "-DCXX=${CMAKE_CXX_COMPILER}" "-DCXX_FLAGS=${cxx_flags}" "-DINCLUDE=${PROJECT_SOURCE_DIR}/include"
                "-DDIR=${CMAKE_CURRENT_BINARY_DIR}/bin_check/${case}" "-DMESH=${inputs}/indexed.obj"
                "-DEXPRESSION=${expr}" "-DLAYOUT=${layout}" "-DTYPE=${type}"
                -P "${CMAKE_CURRENT_SOURCE_DIR}/tests/bin_check.cmake")
    set_tests_properties(bake.bin.${case} PROPERTIES LABELS "cli")
endforeach()

find_program(CXFORM_C_COMPILER NAMES cc gcc clang)
if(CXFORM_C_COMPILER)
    add_test(NAME bake.c_header.compiles_as_c99
        COMMAND "${CXFORM_C_COMPILER}" -std=c99 -Wall -Wextra -pedantic -Werror -fsyntax-only -x c "${c_hdr}")
    set_tests_properties(bake.c_header.compiles_as_c99 PROPERTIES FIXTURES_REQUIRED bake_c_header LABELS "cli")
endif()

# --- fuzz regressions: every kept crasher and the seed corpus, run once (no fuzzing) ----------
if(TARGET cxform_bake_fuzz)
    add_test(NAME bake.fuzz.regressions
        COMMAND cxform_bake_fuzz -runs=0 "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions"
                "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus")
    # A short bounded session, so CI fuzzes a little on every run (fixed seed: reproducible).
    add_test(NAME bake.fuzz.bounded
        COMMAND "${CMAKE_COMMAND}" "-DFUZZER=$<TARGET_FILE:cxform_bake_fuzz>"
                "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/fuzz_bounded_corpus"
                "-DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus"
                -P "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_bounded.cmake"
        WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    set_tests_properties(bake.fuzz.regressions bake.fuzz.bounded PROPERTIES LABELS "fuzz")
endif()

# --- unit tests of the tool's pieces -------------------------------------------------------------
# The number reader, both ways: std::from_chars (where the library has it) and the strtof/strtod
# path that libc++ 14 takes (CXFORM_BAKE_NO_FROM_CHARS).
foreach(variant from_chars strtod)
    add_executable(cxform_bake_parse_${variant} tests/unit/parse_number.cpp)
    target_include_directories(cxform_bake_parse_${variant} PRIVATE src)
    target_link_libraries(cxform_bake_parse_${variant} PRIVATE cxform::cxform cxform_warnings)
    if(variant STREQUAL "strtod")
        target_compile_definitions(cxform_bake_parse_${variant} PRIVATE CXFORM_BAKE_NO_FROM_CHARS)
    endif()
    add_test(NAME bake.unit.parse_number_${variant} COMMAND cxform_bake_parse_${variant})
    set_tests_properties(bake.unit.parse_number_${variant} PROPERTIES LABELS "cli")
endforeach()

# The OBJ reader triangulates like tinyobjloader (when its header is installed; host builds).
find_path(CXFORM_BAKE_TINYOBJ_DIR tiny_obj_loader.h)
if(CXFORM_BAKE_TINYOBJ_DIR AND NOT CMAKE_CROSSCOMPILING)
    add_executable(cxform_bake_tinyobj_diff tests/unit/tinyobj_diff.cpp)
    target_include_directories(cxform_bake_tinyobj_diff SYSTEM PRIVATE "${CXFORM_BAKE_TINYOBJ_DIR}")
    target_link_libraries(cxform_bake_tinyobj_diff PRIVATE cxform_bake_core)
    if(CXFORM_SANITIZE)  # cxform_bake_core is instrumented: link the sanitizer runtimes too
        target_compile_options(cxform_bake_tinyobj_diff PRIVATE ${CXFORM_SANITIZER_FLAGS})
        target_link_options(cxform_bake_tinyobj_diff PRIVATE ${CXFORM_SANITIZER_FLAGS})
    endif()
    add_test(NAME bake.unit.same_triangles_as_tinyobjloader
        COMMAND cxform_bake_tinyobj_diff "${inputs}/indexed.obj" "${inputs}/cube.obj"
                "${CMAKE_CURRENT_SOURCE_DIR}/tests/consumer/project/mesh.obj")
    set_tests_properties(bake.unit.same_triangles_as_tinyobjloader PROPERTIES LABELS "cli")
endif()

# --- build integration: cxform_bake() from a separate project ----------------------------------
# Through the installed package (find_package) and through add_subdirectory, with the build step's
# dependencies checked (tests/consumer/rebake.cmake). Host builds only: the step runs the tool.
if(NOT CMAKE_CROSSCOMPILING)
    set(bake_prefix "${CMAKE_CURRENT_BINARY_DIR}/consumer/prefix")
    add_test(NAME bake.consumer.install
        COMMAND "${CMAKE_COMMAND}" --install "${PROJECT_BINARY_DIR}" --prefix "${bake_prefix}")
    find_program(CXFORM_BAKE_CC NAMES cc gcc clang)
    foreach(way find_package add_subdirectory)
        if(way STREQUAL "find_package")
            set(how "-DCMAKE_PREFIX_PATH=${bake_prefix}")
        else()
            set(how "-DCXFORM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
        endif()
        add_test(NAME bake.consumer.${way}
            COMMAND "${CMAKE_COMMAND}" "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/tests/consumer/project"
                    "-DBUILD=${CMAKE_CURRENT_BINARY_DIR}/consumer/${way}" "-DGENERATOR=${CMAKE_GENERATOR}"
                    "-DCXX=${CMAKE_CXX_COMPILER}" "-DCC=${CXFORM_BAKE_CC}" "-DARGS=${how}"
                    -P "${CMAKE_CURRENT_SOURCE_DIR}/tests/consumer/rebake.cmake")
        set_tests_properties(bake.consumer.${way} PROPERTIES LABELS "consumer")
    endforeach()
    set_tests_properties(bake.consumer.install PROPERTIES FIXTURES_SETUP bake_installed LABELS "consumer")
    set_tests_properties(bake.consumer.find_package PROPERTIES FIXTURES_REQUIRED bake_installed)
endif()
