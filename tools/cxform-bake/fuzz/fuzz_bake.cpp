// libFuzzer target for cxform-bake's input handling: the expression parser and evaluator (in
// every element type and output format), the OBJ reader (faces, uvs, groups; both layouts, with
// and without faces required) and the glTF reader (JSON with data URIs, or .glb bytes). The first input byte chooses what is fuzzed; the rest is the input. Bad input must end in input_error; anything else (a crash, a
// sanitizer report, an abort from a violated cxform precondition, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core.hpp"
#include "expression.hpp"
#include "obj.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace cxform_bake;
    if (size == 0) return 0;
    const std::uint8_t mode = data[0];
    const std::string_view input(reinterpret_cast<const char*>(data + 1), size - 1);
    options opt;
    opt.type = static_cast<element_type>(mode & 3);
    opt.format = static_cast<output_format>((mode >> 2) % 4);
    opt.layout = (mode & 0x10) ? mesh_layout::interleaved : mesh_layout::separate;
    opt.points = (mode & 0x20) != 0;
    std::string warnings;
    try {
        if (mode & 0x80) {
            // OBJ mode: a fixed, invertible non-uniform transform over the fuzzed mesh.
            memory_source source(input);
            const mesh_input mesh{&source, "fuzz.obj", mesh_kind::obj};
            (void)bake(opt, "rotation(axis(0.6, 0.8, 0), 30deg) * scale(0.5, 0.25, 0.125)", &mesh, warnings);
        } else if (mode & 0x40) {
            // glTF mode: the scene's node transforms composed with a fixed transform.
            opt.points = false;
            memory_source source(input);
            const mesh_input mesh{&source, "fuzz.gltf", mesh_kind::gltf};
            (void)bake(opt, "rotation_y(30deg) * scale(0.5, 0.25, 0.125)", &mesh, warnings);
        } else {
            (void)bake(opt, input, nullptr, warnings);
        }
    } catch (const input_error&) {
        // rejected with a message: the expected outcome for bad input
    }
    return 0;
}
