// cxform-bake's OBJ reader against tinyobjloader (Debian libtinyobjloader-dev) on the same files:
// the same triangles, corner by corner (position, uv and normal indices, quads split along the
// same diagonal). Numbers are not compared: tinyobjloader's are not correctly rounded (printed
// below for one value), which is why the tool keeps its own reader.
//   cxform_bake_tinyobj_diff FILE.obj...
#include "evaluate.hpp"  // first: it sets CXFORM_ASSERT_HANDLER

#include <cstdio>
#include <cstring>
#include <string>

#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>

#include "obj.hpp"

int main(int argc, char** argv) {
    int failures = 0;
    for (int a = 1; a < argc; ++a) {
        const std::string file = argv[a];
        tinyobj::ObjReaderConfig config;
        config.triangulate = true;
        config.vertex_color = false;
        tinyobj::ObjReader ref;
        if (!ref.ParseFromFile(file, config)) {
            std::printf("FAIL %s: tinyobjloader: %s\n", file.c_str(), ref.Error().c_str());
            ++failures;
            continue;
        }
        std::FILE* f = std::fopen(file.c_str(), "rb");
        if (!f) return 2;
        cxform_bake::file_source src(f, file);
        const auto m = cxform_bake::read_obj<double>(src, file);
        std::fclose(f);
        std::vector<tinyobj::index_t> corners;
        for (const auto& s : ref.GetShapes()) corners.insert(corners.end(), s.mesh.indices.begin(), s.mesh.indices.end());
        if (corners.size() != m.indices.size()) {
            std::printf("FAIL %s: %zu corners, tinyobjloader %zu\n", file.c_str(), m.indices.size(), corners.size());
            ++failures;
            continue;
        }
        std::size_t bad = 0;
        for (std::size_t i = 0; i < corners.size(); ++i) {
            const auto& c = m.corners[m.indices[i]];
            const auto want = [](int x) { return x < 0 ? cxform_bake::obj_mesh<double>::npos : static_cast<std::uint32_t>(x); };
            if (c.v != want(corners[i].vertex_index) || c.vt != want(corners[i].texcoord_index) ||
                c.vn != want(corners[i].normal_index))
                ++bad;
        }
        std::printf("%s: %zu triangles, %zu vertices after deduplication, %zu corners differ from tinyobjloader\n",
                    file.c_str(), m.indices.size() / 3, m.corners.size(), bad);
        failures += bad != 0;
    }
    // Why not its reader: a decimal just above a float rounding tie, and a malformed field.
    tinyobj::ObjReader r;
    tinyobj::ObjReaderConfig c;
    if (r.ParseFromString("v 1.00000005960464477539062501 1-5 0\n", "", c) && r.GetAttrib().vertices.size() >= 2)
        std::printf("note: tinyobjloader reads 1.00000005960464477539062501 as %a (correctly rounded: %a) and "
                    "accepts '1-5' as %a; cxform-bake: %a and an error\n",
                    static_cast<double>(r.GetAttrib().vertices[0]), static_cast<double>(1.00000005960464477539062501f),
                    static_cast<double>(r.GetAttrib().vertices[1]),
                    static_cast<double>(cxform_bake::parse_number<float>("1.00000005960464477539062501", 0)));
    std::printf("%d failures\n", failures);
    return failures != 0;
}
