// cxform-bake — glTF 2.0 input (.gltf with its buffers, .glb) through tinygltf: the scene's node
// hierarchy and its meshes' triangle primitives.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

// evaluate.hpp comes first (it sets CXFORM_ASSERT_HANDLER before any cxform header).
#include "evaluate.hpp"

#include <string>
#include <vector>

#include <cxform/affine.hpp>

#include "obj.hpp"

namespace cxform_bake {

/// One triangle primitive of a mesh instanced by a node: its vertices (in `mesh`: one corner per
/// vertex, has_normals / has_uvs as the primitive has them) and its node's transform in the scene
/// (`node`, every parent's composed: v * local * parent * ... for row vectors) with the C++
/// expression that computes the same bits (for CXFORM_BAKE_VERIFY).
template <class T>
struct gltf_part {
    std::string name;  ///< "node NAME, mesh NAME, primitive K"
    cxform::affine<T, 3> node;
    std::string node_cpp;
    obj_mesh<T> mesh;
};

/// Reads a glTF 2.0 file (JSON .gltf, its buffers resolved beside `file`; or binary .glb, told
/// apart by the magic bytes) and returns the triangle primitives of the default scene (or of
/// every root node when there is no scene), in node order. Accessors: float, or normalized
/// (unsigned) byte / short as the glTF spec decodes them; indices unsigned byte / short / int, or
/// none (0, 1, 2, ...). A node's local transform is its matrix (column-major in the file, so its
/// 16 numbers read row by row are the row-vector matrix; it must be affine) or its TRS:
/// scale * to_matrix(rotation) * translation, the glTF quaternion [x, y, z, w] read as
/// cxform::quat{w, x, y, z}. Throws input_error naming the file on anything malformed: bounds,
/// types, cycles, sparse accessors. Triangle strips and fans become triangles; points and lines
/// are skipped, with a line in `notes`.
template <class T>
[[nodiscard]] std::vector<gltf_part<T>> read_gltf(byte_source& in, const std::string& file, std::string& notes);

extern template std::vector<gltf_part<float>> read_gltf<float>(byte_source&, const std::string&, std::string&);
extern template std::vector<gltf_part<double>> read_gltf<double>(byte_source&, const std::string&, std::string&);

}  // namespace cxform_bake
