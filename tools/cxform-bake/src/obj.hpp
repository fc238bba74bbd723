// cxform-bake — a strict, streaming reader of Wavefront OBJ meshes: positions, normals, uvs,
// faces (triangulated), groups; vertices deduplicated into an index buffer.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace cxform_bake {

/// A source of bytes read in chunks, so a mesh of any size streams through a fixed buffer.
class byte_source {
public:
    virtual ~byte_source() = default;
    /// Reads up to n bytes into buf; 0 at the end. Throws input_error on a read error.
    virtual std::size_t read(char* buf, std::size_t n) = 0;
    /// The bytes left to read if known (a regular file, memory), else 0: only a hint, for
    /// sizing the mesh's lists ahead.
    [[nodiscard]] virtual std::size_t size_hint() const { return 0; }
};

/// Bytes from memory (the fuzzer, tests).
class memory_source final : public byte_source {
public:
    explicit memory_source(std::string_view s) : s_(s) {}
    std::size_t read(char* buf, std::size_t n) override;
    [[nodiscard]] std::size_t size_hint() const override { return s_.size(); }

private:
    std::string_view s_;
};

/// Bytes from an open C stream (a file or standard input); `file` names it in errors.
class file_source final : public byte_source {
public:
    file_source(std::FILE* f, std::string file) : f_(f), file_(std::move(file)) {}
    std::size_t read(char* buf, std::size_t n) override;
    [[nodiscard]] std::size_t size_hint() const override;

private:
    std::FILE* f_;
    std::string file_;
};

/// A named range of the index buffer: the faces after an OBJ `g` or `o` statement.
struct mesh_group {
    std::string name;
    std::size_t first_index = 0;  ///< into indices
    std::size_t index_count = 0;  ///< a multiple of 3
};

/// An OBJ mesh as read, in element type T (numbers correctly rounded to T, like the compiler reads
/// a literal). `v`, `vn`, `vt` are the file's lists (3, 3 and 2 values each); `corners` the
/// deduplicated vertices, each a distinct (v, vt, vn) triple of the faces (npos where the faces
/// have no uv or no normal); `indices` 3 per triangle into `corners`.
template <class T>
struct obj_mesh {
    static constexpr std::uint32_t npos = 0xffffffffu;
    struct corner {
        std::uint32_t v, vt, vn;
    };
    std::vector<T> v, vn, vt;
    std::vector<std::uint32_t> v_line, vn_line;  ///< the source line of each, for errors
    std::vector<corner> corners;
    std::vector<std::uint32_t> indices;
    std::vector<mesh_group> groups;  ///< empty unless the file has `g` / `o` statements
    bool has_uvs = false, has_normals = false;  ///< the faces' corners carry vt / vn indices
    std::size_t faces = 0;                      ///< f statements (before triangulation)
    std::size_t polygons_over_4 = 0;            ///< faces with 5+ corners, fan-triangulated
    std::size_t ignored_colours = 0;            ///< v lines with vertex colours (ignored)
};

/// Limits against hostile files.
inline constexpr std::size_t obj_max_line = 4096;

/// Reads OBJ text. Throws input_error (with file and line) on a malformed or truncated statement,
/// a NaN / infinite / out-of-range number, a NUL or other control byte, an over-long line, a face
/// index that is 0, out of range or refers to a vertex not yet defined, or faces that mix
/// corners with and without uvs / normals. Statements other than v, vn, vt, f, g, o are ignored
/// (s, usemtl, mtllib, l, p, comments).
template <class T>
[[nodiscard]] obj_mesh<T> read_obj(byte_source& in, const std::string& file);

extern template obj_mesh<float> read_obj<float>(byte_source&, const std::string&);
extern template obj_mesh<double> read_obj<double>(byte_source&, const std::string&);

}  // namespace cxform_bake
