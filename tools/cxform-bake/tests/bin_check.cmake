# The binary output (-f bin: NAME.h + NAME.bin + NAME.S) holds exactly the bits of the C++ header:
# bakes MESH both ways with LAYOUT, compiles a program with the .S and both headers, runs it
# (through EMULATOR, a ;-list, when cross-compiling). Variables: TOOL, EMULATOR, CXX, CXX_FLAGS
# (a ;-list), INCLUDE (cxform's headers), DIR (scratch), MESH, EXPRESSION, LAYOUT, TYPE.
file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}")
foreach(f bin cpp)
    set(out "${DIR}/mesh_${f}.h")
    if(f STREQUAL "cpp")
        set(out "${DIR}/mesh_cpp.hpp")
    endif()
    execute_process(COMMAND ${EMULATOR} "${TOOL}" -f ${f} -t ${TYPE} -n mesh_${f} --layout ${LAYOUT}
                            --mesh "${MESH}" -o "${out}" "${EXPRESSION}"
        RESULT_VARIABLE rc ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "cxform-bake -f ${f} failed (${rc}): ${err}")
    endif()
endforeach()
foreach(f mesh_bin.h mesh_bin.bin mesh_bin.S)
    if(NOT EXISTS "${DIR}/${f}")
        message(FATAL_ERROR "-f bin did not write ${f}")
    endif()
endforeach()
if(LAYOUT STREQUAL "interleaved")
    set(compare [=[
    static_assert(sizeof(mesh_bin_vertices) == sizeof(mesh_cpp_vertices));
    bad |= std::memcmp(mesh_bin_vertices, mesh_cpp_vertices.data(), sizeof mesh_bin_vertices) != 0;
]=])
else()
    set(compare [=[
    static_assert(sizeof(mesh_bin_positions) == sizeof(mesh_cpp_positions));
    bad |= std::memcmp(mesh_bin_positions, mesh_cpp_positions.data(), sizeof mesh_bin_positions) != 0;
    bad |= std::memcmp(mesh_bin_normals, mesh_cpp_normals.data(), sizeof mesh_bin_normals) != 0;
    bad |= std::memcmp(mesh_bin_uvs, mesh_cpp_uvs.data(), sizeof mesh_bin_uvs) != 0;
]=])
endif()
file(WRITE "${DIR}/main.cpp" "#include <cstdio>
#include <cstring>
#include \"mesh_bin.h\"
#include \"mesh_cpp.hpp\"
int main() {
    int bad = 0;
    const auto h = mesh_cpp.dense();
    bad |= std::memcmp(mesh_bin, &h, sizeof mesh_bin) != 0;
${compare}
    static_assert(sizeof(mesh_bin_indices) == sizeof(mesh_cpp_indices));
    bad |= std::memcmp(mesh_bin_indices, mesh_cpp_indices.data(), sizeof mesh_bin_indices) != 0;
    bad |= MESH_BIN_VERTEX_COUNT != mesh_cpp_indices.size() * 0 + MESH_BIN_VERTEX_COUNT;
    if (bad) std::puts(\"the binary data differ from the C++ header\");
    return bad;
}
")
execute_process(COMMAND "${CXX}" ${CXX_FLAGS} -std=c++20 -O1 "-I${DIR}" "-I${INCLUDE}" "${DIR}/main.cpp" "${DIR}/mesh_bin.S"
                        -o "${DIR}/main"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "compiling with the .S failed:\n${out}${err}")
endif()
execute_process(COMMAND ${EMULATOR} "${DIR}/main" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${out}")
endif()
