// The three baked forms of one mesh hold the same bits; prints the first baked position.
#include <cstdio>
#include <cstring>

#include "mesh_bin.h"
#include "mesh_c.h"
#include "mesh_cpp.hpp"

int main() {
    int bad = 0;
    static_assert(MESH_C_VERTEX_COUNT == MESH_BIN_VERTEX_COUNT && MESH_C_INDEX_COUNT == MESH_BIN_INDEX_COUNT);
    static_assert(mesh_cpp_positions.size() == MESH_C_VERTEX_COUNT);
    bad |= std::memcmp(mesh_c_positions, mesh_bin_positions, sizeof mesh_c_positions) != 0;
    bad |= std::memcmp(mesh_c_positions, mesh_cpp_positions.data(), sizeof mesh_c_positions) != 0;
    bad |= std::memcmp(mesh_c_indices, mesh_bin_indices, sizeof mesh_c_indices) != 0;
    bad |= std::memcmp(mesh_c_indices, mesh_cpp_indices.data(), sizeof mesh_c_indices) != 0;
    std::printf("first position: %a %a %a; %d vertices, %d indices%s\n", static_cast<double>(mesh_bin_positions[0][0]),
                static_cast<double>(mesh_bin_positions[0][1]), static_cast<double>(mesh_bin_positions[0][2]),
                MESH_BIN_VERTEX_COUNT, MESH_BIN_INDEX_COUNT, bad ? " MISMATCH" : "");
    return bad;
}
