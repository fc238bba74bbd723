// cxform-bake — glTF 2.0 reader on top of tinygltf: node hierarchy, triangle primitives,
// accessors decoded with bounds checks.
// Distributed under the Boost Software License, Version 1.0.
#include "gltf.hpp"  // first: evaluate.hpp sets CXFORM_ASSERT_HANDLER

#include <cstring>
#include <memory>

#include <cxform/quat.hpp>
#include <cxform/scale.hpp>

#include <tiny_gltf.h>

#include "expression.hpp"

namespace cxform_bake {
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& msg) {
    input_error e(msg);
    e.file = file;
    throw e;
}

bool no_images(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
    return true;  // geometry only: images are neither decoded nor needed
}

template <class T>
class scene_reader {
public:
    scene_reader(const tinygltf::Model& m, const std::string& file, std::string& notes)
        : m_(m), file_(file), notes_(notes) {}

    std::vector<gltf_part<T>> run() {
        std::vector<int> roots;
        if (!m_.scenes.empty()) {
            const int s = m_.defaultScene >= 0 ? m_.defaultScene : 0;
            if (static_cast<std::size_t>(s) >= m_.scenes.size()) fail(file_, "the default scene does not exist");
            roots = m_.scenes[static_cast<std::size_t>(s)].nodes;
        } else {
            // No scene: every node that is nobody's child.
            std::vector<bool> child(m_.nodes.size(), false);
            for (const auto& n : m_.nodes)
                for (int c : n.children)
                    if (c >= 0 && static_cast<std::size_t>(c) < child.size()) child[static_cast<std::size_t>(c)] = true;
            for (std::size_t i = 0; i < child.size(); ++i)
                if (!child[i]) roots.push_back(static_cast<int>(i));
        }
        on_path_.assign(m_.nodes.size(), false);
        for (int r : roots) visit(r, cxform::affine_identity<T, 3>(), "cxform::affine_identity<" + std::string(type_name<T>()) + ", 3>()", true, 0);
        return std::move(parts_);
    }

private:
    std::string node_name(std::size_t i) const {
        const auto& n = m_.nodes[i].name;
        return n.empty() ? "node " + std::to_string(i) : "node '" + n + "'";
    }

    T number(double x, const std::string& what) const {
        // JSON numbers are read as double (nlohmann), then rounded once to T.
        const T t = static_cast<T>(x);
        if (!std::isfinite(x) || !std::isfinite(t)) fail(file_, what + ": " + std::to_string(x) + " is not a finite " + type_name<T>());
        return t;
    }

    // The node's local transform and its C++ spelling.
    std::pair<cxform::affine<T, 3>, std::string> local(std::size_t i) const {
        const auto& n = m_.nodes[i];
        const std::string where = node_name(i);
        const std::string Tn = type_name<T>();
        if (!n.matrix.empty()) {
            if (n.matrix.size() != 16) fail(file_, where + ": a matrix has 16 numbers");
            // Column-major M for column vectors: read row by row, it is Mᵀ, the row-vector matrix.
            T a[16];
            for (std::size_t k = 0; k < 16; ++k) a[k] = number(n.matrix[k], where + "'s matrix");
            if (a[3] != 0 || a[7] != 0 || a[11] != 0 || a[15] != 1)
                fail(file_, where + ": the matrix is not affine (its bottom row, in glTF's column-vector terms, must be 0 0 0 1)");
            cxform::affine<T, 3> r{};
            std::string cpp = "cxform::affine<" + Tn + ", 3>{cxform::mat<" + Tn + ", 3, 3>{{";
            for (std::size_t row = 0; row < 3; ++row) {
                cpp += row ? ", {" : "{";
                for (std::size_t c = 0; c < 3; ++c) {
                    r.linear[row][c] = a[row * 4 + c];
                    cpp += (c ? ", " : "") + hex_literal(a[row * 4 + c]);
                }
                cpp += "}";
            }
            cpp += "}}, cxform::vec<" + Tn + ", 3>{";
            for (std::size_t c = 0; c < 3; ++c) {
                r.translation[c] = a[12 + c];
                cpp += (c ? ", " : "") + hex_literal(a[12 + c]);
            }
            return {r, cpp + "}}"};
        }
        T s[3] = {1, 1, 1}, q[4] = {0, 0, 0, 1}, t[3] = {0, 0, 0};
        if (!n.scale.empty()) {
            if (n.scale.size() != 3) fail(file_, where + ": a scale has 3 numbers");
            for (std::size_t k = 0; k < 3; ++k) s[k] = number(n.scale[k], where + "'s scale");
        }
        if (!n.rotation.empty()) {
            if (n.rotation.size() != 4) fail(file_, where + ": a rotation has 4 numbers (x, y, z, w)");
            for (std::size_t k = 0; k < 4; ++k) q[k] = number(n.rotation[k], where + "'s rotation");
        }
        if (!n.translation.empty()) {
            if (n.translation.size() != 3) fail(file_, where + ": a translation has 3 numbers");
            for (std::size_t k = 0; k < 3; ++k) t[k] = number(n.translation[k], where + "'s translation");
        }
        const cxform::quat<T> quat{q[3], q[0], q[1], q[2]};
        // glTF asks for a unit quaternion; files store it rounded (0.7071068): accept |q|² within
        // 1e-3 of 1 and use the matrix of normalize(q) (try_to_matrix), the same in C++ below.
        const T n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
        if (!(n2 > T(0.999) && n2 < T(1.001))) fail(file_, where + ": the rotation is not a unit quaternion");
        const auto rm = cxform::try_to_matrix(quat);
        if (!rm) fail(file_, where + ": the rotation is not a unit quaternion");
        const auto r = cxform::to_affine(cxform::scale(s[0], s[1], s[2])) * cxform::to_affine(*rm) *
                       cxform::translation(cxform::vec<T, 3>{t[0], t[1], t[2]});
        const std::string cpp = "(cxform::to_affine(cxform::scale(" + hex_literal(s[0]) + ", " + hex_literal(s[1]) + ", " +
                                hex_literal(s[2]) + ")) * cxform::to_affine(*cxform::try_to_matrix(cxform::quat<" + Tn +
                                ">{" + hex_literal(q[3]) + ", " + hex_literal(q[0]) + ", " + hex_literal(q[1]) + ", " +
                                hex_literal(q[2]) + "})) * cxform::translation(cxform::vec<" + Tn + ", 3>{" +
                                hex_literal(t[0]) + ", " + hex_literal(t[1]) + ", " + hex_literal(t[2]) + "}))";
        return {r, cpp};
    }

    void visit(int index, const cxform::affine<T, 3>& parent, const std::string& parent_cpp, bool root, std::size_t depth) {
        if (index < 0 || static_cast<std::size_t>(index) >= m_.nodes.size())
            fail(file_, "node " + std::to_string(index) + " does not exist");
        const auto i = static_cast<std::size_t>(index);
        if (on_path_[i] || depth > 1000) fail(file_, node_name(i) + " is its own ancestor (a cycle in the node hierarchy)");
        on_path_[i] = true;
        const auto [l, l_cpp] = local(i);
        // Row vectors: the node's own transform applies first, then its parent's.
        const auto world = root ? l : l * parent;
        const std::string world_cpp = root ? l_cpp : "(" + l_cpp + " * " + parent_cpp + ")";
        const auto& n = m_.nodes[i];
        if (n.mesh >= 0) {
            if (static_cast<std::size_t>(n.mesh) >= m_.meshes.size()) fail(file_, node_name(i) + ": mesh " + std::to_string(n.mesh) + " does not exist");
            const auto& mesh = m_.meshes[static_cast<std::size_t>(n.mesh)];
            for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
                std::string name = node_name(i) + ", mesh " + (mesh.name.empty() ? std::to_string(n.mesh) : "'" + mesh.name + "'") +
                                   ", primitive " + std::to_string(p);
                gltf_part<T> part{name, world, world_cpp, {}};
                if (primitive(mesh.primitives[p], name, part.mesh)) parts_.push_back(std::move(part));
            }
        }
        for (int c : n.children) visit(c, world, world_cpp, false, depth + 1);
        on_path_[i] = false;
    }

    // Reads `count` elements of `comps` components from accessor `a` as T (decoding normalized
    // integers); checks every byte range against its buffer.
    std::vector<T> floats(int a, std::size_t comps, int type, const std::string& what, std::size_t& count) const {
        const auto& acc = accessor(a, what);
        if (acc.type != type) fail(file_, what + ": the accessor's type is not " + (comps == 3 ? "VEC3" : "VEC2"));
        const int ct = acc.componentType;
        std::size_t size = 0;
        switch (ct) {
            case TINYGLTF_COMPONENT_TYPE_FLOAT: size = 4; break;
            case TINYGLTF_COMPONENT_TYPE_BYTE: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: size = 1; break;
            case TINYGLTF_COMPONENT_TYPE_SHORT: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: size = 2; break;
            default: fail(file_, what + ": component type " + std::to_string(ct) + " is not float or a normalized integer");
        }
        if (ct != TINYGLTF_COMPONENT_TYPE_FLOAT && !acc.normalized)
            fail(file_, what + ": integer components must be normalized (KHR_mesh_quantization's unnormalized forms are not supported)");
        count = acc.count;
        const unsigned char* base = bytes(acc, comps * size, what);
        const std::size_t stride = stride_of(acc, comps * size);
        std::vector<T> out(count * comps);
        for (std::size_t e = 0; e < count; ++e)
            for (std::size_t c = 0; c < comps; ++c) {
                const unsigned char* p = base + e * stride + c * size;
                T x{};
                switch (ct) {
                    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
                        float f;
                        std::memcpy(&f, p, 4);
                        if (!std::isfinite(f)) fail(file_, what + ": element " + std::to_string(e) + " is not finite");
                        x = static_cast<T>(f);
                        break;
                    }
                    // The glTF 2.0 spec's decoding of normalized integers.
                    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: x = static_cast<T>(p[0]) / T(255); break;
                    case TINYGLTF_COMPONENT_TYPE_BYTE: {
                        const auto v = static_cast<signed char>(p[0]);
                        x = std::max(static_cast<T>(v) / T(127), T(-1));
                        break;
                    }
                    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                        std::uint16_t v;
                        std::memcpy(&v, p, 2);
                        x = static_cast<T>(v) / T(65535);
                        break;
                    }
                    default: {
                        std::int16_t v;
                        std::memcpy(&v, p, 2);
                        x = std::max(static_cast<T>(v) / T(32767), T(-1));
                        break;
                    }
                }
                out[e * comps + c] = x;
            }
        return out;
    }

    const tinygltf::Accessor& accessor(int a, const std::string& what) const {
        if (a < 0 || static_cast<std::size_t>(a) >= m_.accessors.size()) fail(file_, what + ": accessor " + std::to_string(a) + " does not exist");
        const auto& acc = m_.accessors[static_cast<std::size_t>(a)];
        if (acc.sparse.isSparse) fail(file_, what + ": sparse accessors are not supported");
        if (acc.bufferView < 0) fail(file_, what + ": the accessor has no buffer view");
        return acc;
    }
    std::size_t stride_of(const tinygltf::Accessor& acc, std::size_t element) const {
        const auto& view = m_.bufferViews[static_cast<std::size_t>(acc.bufferView)];
        return view.byteStride ? view.byteStride : element;
    }
    // The accessor's first byte, after checking that all its elements lie inside its view and
    // the view inside its buffer.
    const unsigned char* bytes(const tinygltf::Accessor& acc, std::size_t element, const std::string& what) const {
        if (static_cast<std::size_t>(acc.bufferView) >= m_.bufferViews.size()) fail(file_, what + ": buffer view does not exist");
        const auto& view = m_.bufferViews[static_cast<std::size_t>(acc.bufferView)];
        if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= m_.buffers.size()) fail(file_, what + ": buffer does not exist");
        const auto& buf = m_.buffers[static_cast<std::size_t>(view.buffer)].data;
        const std::size_t stride = view.byteStride ? view.byteStride : element;
        if (view.byteStride && view.byteStride < element) fail(file_, what + ": the byte stride is smaller than an element");
        const std::size_t span = acc.count == 0 ? 0 : (acc.count - 1) * stride + element;
        if (acc.count > (std::size_t(1) << 32) || view.byteOffset > buf.size() || view.byteLength > buf.size() - view.byteOffset ||
            acc.byteOffset > view.byteLength || span > view.byteLength - acc.byteOffset)
            fail(file_, what + ": the accessor's data lie outside its buffer");
        return buf.data() + view.byteOffset + acc.byteOffset;
    }

    std::vector<std::uint32_t> indices(const tinygltf::Primitive& p, std::size_t vertices, const std::string& what) const {
        std::vector<std::uint32_t> idx;
        if (p.indices < 0) {
            idx.resize(vertices);
            for (std::size_t k = 0; k < vertices; ++k) idx[k] = static_cast<std::uint32_t>(k);
            return idx;
        }
        const auto& acc = accessor(p.indices, what + "'s indices");
        if (acc.type != TINYGLTF_TYPE_SCALAR) fail(file_, what + ": indices must be scalars");
        std::size_t size = 0;
        switch (acc.componentType) {
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: size = 1; break;
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: size = 2; break;
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: size = 4; break;
            default: fail(file_, what + ": indices must be unsigned byte, short or int");
        }
        const unsigned char* base = bytes(acc, size, what + "'s indices");
        const std::size_t stride = stride_of(acc, size);
        idx.resize(acc.count);
        for (std::size_t k = 0; k < acc.count; ++k) {
            std::uint32_t v = 0;
            if (size == 1) v = base[k * stride];
            if (size == 2) {
                std::uint16_t s;
                std::memcpy(&s, base + k * stride, 2);
                v = s;
            }
            if (size == 4) std::memcpy(&v, base + k * stride, 4);
            if (v >= vertices)
                fail(file_, what + ": index " + std::to_string(v) + " is out of range (" + std::to_string(vertices) + " vertices)");
            idx[k] = v;
        }
        return idx;
    }

    bool primitive(const tinygltf::Primitive& p, const std::string& what, obj_mesh<T>& out) {
        const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            notes_ += what + ": points or lines (mode " + std::to_string(mode) + ") skipped\n";
            return false;
        }
        const auto pos = p.attributes.find("POSITION");
        if (pos == p.attributes.end()) fail(file_, what + ": no POSITION attribute");
        std::size_t n = 0;
        out.v = floats(pos->second, 3, TINYGLTF_TYPE_VEC3, what + "'s POSITION", n);
        if (const auto it = p.attributes.find("NORMAL"); it != p.attributes.end()) {
            std::size_t k = 0;
            out.vn = floats(it->second, 3, TINYGLTF_TYPE_VEC3, what + "'s NORMAL", k);
            if (k != n) fail(file_, what + ": NORMAL and POSITION have different counts");
            out.has_normals = true;
        }
        if (const auto it = p.attributes.find("TEXCOORD_0"); it != p.attributes.end()) {
            std::size_t k = 0;
            out.vt = floats(it->second, 2, TINYGLTF_TYPE_VEC2, what + "'s TEXCOORD_0", k);
            if (k != n) fail(file_, what + ": TEXCOORD_0 and POSITION have different counts");
            out.has_uvs = true;
        }
        const auto idx = indices(p, n, what);
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            if (idx.size() % 3 != 0) fail(file_, what + ": " + std::to_string(idx.size()) + " indices are not whole triangles");
            out.indices = idx;
        } else {
            for (std::size_t k = 2; k < idx.size(); ++k) {
                // Strips alternate their winding; fans share the first vertex (glTF 2.0, 3.7.2.1).
                if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
                    out.indices.insert(out.indices.end(), {idx[0], idx[k - 1], idx[k]});
                } else if (k % 2 == 0) {
                    out.indices.insert(out.indices.end(), {idx[k - 2], idx[k - 1], idx[k]});
                } else {
                    out.indices.insert(out.indices.end(), {idx[k - 1], idx[k - 2], idx[k]});
                }
            }
        }
        if (out.indices.empty()) {
            notes_ += what + ": no triangles, skipped\n";
            return false;
        }
        const std::uint32_t none = obj_mesh<T>::npos;
        out.corners.resize(n);
        for (std::size_t k = 0; k < n; ++k) {
            const auto u = static_cast<std::uint32_t>(k);
            out.corners[k] = {u, out.has_uvs ? u : none, out.has_normals ? u : none};
        }
        return true;
    }

    const tinygltf::Model& m_;
    const std::string& file_;
    std::string& notes_;
    std::vector<bool> on_path_;
    std::vector<gltf_part<T>> parts_;
};

}  // namespace

template <class T>
std::vector<gltf_part<T>> read_gltf(byte_source& in, const std::string& file, std::string& notes) {
    // glTF is not streamed: its JSON and buffers are random access. Limit: what memory allows.
    std::string data;
    char buf[1 << 16];
    for (std::size_t n; (n = in.read(buf, sizeof buf)) > 0;) data.append(buf, n);
    if (data.empty()) fail(file, "the file is empty");
    if (data.size() > 0xffffffffu) fail(file, "larger than 4 GiB (tinygltf's limit)");
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(no_images, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const auto slash = file.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "." : file.substr(0, slash);
    bool ok = false;
    try {
        if (data.size() >= 4 && std::memcmp(data.data(), "glTF", 4) == 0) {
            ok = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(data.data()),
                                             static_cast<unsigned int>(data.size()), dir);
        } else {
            ok = loader.LoadASCIIFromString(&model, &err, &warn, data.data(), static_cast<unsigned int>(data.size()), dir);
        }
    } catch (const std::exception& e) {
        fail(file, std::string("not a valid glTF file: ") + e.what());
    }
    if (!ok) {
        while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
        fail(file, "not a valid glTF 2.0 file: " + (err.empty() ? std::string("tinygltf refused it") : err.substr(0, 300)));
    }
    return scene_reader<T>(model, file, notes).run();
}

template std::vector<gltf_part<float>> read_gltf<float>(byte_source&, const std::string&, std::string&);
template std::vector<gltf_part<double>> read_gltf<double>(byte_source&, const std::string&, std::string&);

}  // namespace cxform_bake
