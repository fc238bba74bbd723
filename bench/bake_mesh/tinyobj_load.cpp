// The baseline: tinyobjloader (Debian's libtinyobjloader-dev) loading the same OBJ, triangulated,
// as an application would. Prints what it read so the work is not optimised away.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>

#include <cstdio>

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(argv[1], config)) {
        std::fprintf(stderr, "%s\n", reader.Error().c_str());
        return 1;
    }
    std::size_t indices = 0;
    for (const auto& s : reader.GetShapes()) indices += s.mesh.indices.size();
    std::printf("tinyobjloader: %zu positions, %zu normals, %zu uvs, %zu indices\n",
                reader.GetAttrib().vertices.size() / 3, reader.GetAttrib().normals.size() / 3,
                reader.GetAttrib().texcoords.size() / 2, indices);
    return 0;
}
