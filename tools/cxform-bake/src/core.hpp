// cxform-bake — the tool without its command line: expression (and mesh) in, generated source out.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace cxform_bake {

class byte_source;

enum class element_type { f32, f64, q15, q31 };
enum class output_format { c, cpp, json, bin };
/// How a mesh's vertices are laid out: one array per attribute, or one array of structs.
enum class mesh_layout { separate, interleaved };
enum class mesh_kind { obj, gltf };

struct options {
    element_type type = element_type::f32;
    output_format format = output_format::c;
    mesh_layout layout = mesh_layout::separate;
    std::string name = "cxform_baked";
    /// OBJ without faces: the positions and normals in file order (no index buffer).
    bool points = false;
    /// glTF: bake each node's meshes in its own space (true) or in the scene's world space.
    bool per_node = false;
};

/// An optional mesh: where its bytes come from and the name to report in errors. A glTF file's
/// buffers are resolved relative to `file` (its folder).
struct mesh_input {
    byte_source* source = nullptr;
    std::string file;
    mesh_kind kind = mesh_kind::obj;
};

/// What a bake produces. Text formats (c, cpp, json) fill `text`; `bin` fills `header` (a C
/// header declaring the symbols), `assembly` (a .S file that .incbin's the data) and `data`
/// (the little-endian bytes, written to the .bin file named by `data_path` in the assembly: the
/// concatenation of the pieces, which point into `data_owner`, so the big arrays are written
/// where they were computed instead of being copied into one buffer first).
struct bake_output {
    std::string text;
    std::string header, assembly;
    std::vector<std::string_view> data;
    std::shared_ptr<const void> data_owner;
};

/// Evaluates `expression`, transforms the mesh if any, and renders the output. Throws
/// input_error on bad input. Warnings (each line prefixed "cxform-bake: warning: ") go to
/// `warnings`. `data_path`: for the bin format, the path the .S file names in .incbin.
[[nodiscard]] bake_output bake(const options& opt, std::string_view expression, const mesh_input* mesh,
                               std::string& warnings, const std::string& data_path = "cxform_baked.bin");

/// True when s is a name the generated headers include or rely on (std, cxform, NULL, EOF,
/// int16_t and every other *_t, <stdint.h>'s macros, CXFORM_*, cxform_bake_*, any "__").
[[nodiscard]] bool is_reserved_name(std::string_view s);

/// True when s is a keyword or alternative token of C or C++ (int, float, and_eq, ...).
[[nodiscard]] bool is_keyword(std::string_view s);

/// True when s can name the baked symbol: a C identifier not starting with an underscore, not a
/// C or C++ keyword or alternative token, and not a reserved name (is_reserved_name).
[[nodiscard]] bool is_c_identifier(std::string_view s);

}  // namespace cxform_bake
