// cxform-bake — evaluation, mesh transformation and the output formats (C, C++, JSON, binary).
// Distributed under the Boost Software License, Version 1.0.
#include "evaluate.hpp"  // first: it sets CXFORM_ASSERT_HANDLER

#include <cxform/cast.hpp>
#include <cxform/fixed.hpp>
#include <cxform/geometry.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <list>
#include <memory>
#include <type_traits>
#include <vector>

#include "core.hpp"
#include "gltf.hpp"
#include "obj.hpp"
#include "huge_pages.hpp"

namespace cxform_bake {

[[noreturn]] void precondition_failed(const char* name) noexcept {
    std::fprintf(stderr, "cxform-bake: internal error: cxform precondition '%s' violated "
                         "(please report this input)\n", name ? name : "?");
    std::abort();
}

bool is_reserved_name(std::string_view s) {
    // Names the generated headers include or rely on (<stdint.h>, <array>, <cxform/...>), the
    // library's namespaces, and the usual C library macros and typedefs.
    static constexpr std::string_view reserved[] = {
        "std", "cxform", "boost", "main", "NULL", "EOF", "assert", "errno", "offsetof", "stdin",
        "stdout", "stderr", "FILE", "INFINITY", "NAN", "HUGE_VAL", "CHAR_BIT", "MB_LEN_MAX",
        "RAND_MAX", "BUFSIZ", "EXIT_SUCCESS", "EXIT_FAILURE", "SEEK_SET", "SEEK_CUR", "SEEK_END",
        "WEOF", "FOPEN_MAX", "FILENAME_MAX", "L_tmpnam", "TMP_MAX", "CLOCKS_PER_SEC"};
    for (const auto r : reserved)
        if (s == r) return true;
    auto starts = [&](std::string_view p) { return s.substr(0, p.size()) == p; };
    auto ends = [&](std::string_view p) { return s.size() >= p.size() && s.substr(s.size() - p.size()) == p; };
    // int16_t, uint32_t, size_t, ...: every typedef of <stdint.h>/<stddef.h> (POSIX reserves *_t).
    if (ends("_t")) return true;
    // INT16_MAX, UINT32_C, INTMAX_MIN, PTRDIFF_MAX, SIZE_MAX, WCHAR_MIN, ...: <stdint.h>'s macros.
    const bool limit_suffix = ends("_MAX") || ends("_MIN") || ends("_C") || ends("_WIDTH");
    const std::string_view t = s.substr(s[0] == 'U' ? 1 : 0);  // UINT... as INT...
    if (limit_suffix && t.size() > 3 && t.substr(0, 3) == "INT" &&
        ((t[3] >= '0' && t[3] <= '9') || t[3] == '_' || t.substr(3, 4) == "MAX_" || t.substr(3, 4) == "PTR_"))
        return true;
    for (const auto p : {"PTRDIFF_", "SIZE_", "SIG_ATOMIC_", "WCHAR_", "WINT_"})
        if (starts(p) && limit_suffix) return true;
    // cxform's macros and the verify namespace's prefix.
    if (starts("CXFORM_") || starts("cxform_bake_")) return true;
    // A double underscore anywhere is reserved to the implementation in C++.
    return s.find("__") != std::string_view::npos;
}

bool is_keyword(std::string_view s) {
    // Keywords (and alternative tokens) of C and C++ cannot name the symbol.
    static constexpr std::string_view keywords[] = {
        "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break",
        "case", "catch", "char", "char8_t", "char16_t", "char32_t", "class", "compl",
        "concept", "const", "const_cast", "consteval", "constexpr", "constinit", "continue",
        "co_await", "co_return", "co_yield", "decltype", "default", "delete", "do", "double",
        "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for",
        "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new",
        "noexcept", "not", "not_eq", "nullptr", "operator", "or", "or_eq", "private", "protected",
        "public", "register", "reinterpret_cast", "requires", "restrict", "return", "short",
        "signed", "sizeof", "static", "static_assert", "static_cast", "struct", "switch",
        "template", "this", "thread_local", "throw", "true", "try", "typedef", "typeid",
        "typename", "union", "unsigned", "using", "virtual", "void", "volatile", "wchar_t",
        "while", "xor", "xor_eq"};
    for (const auto k : keywords)
        if (s == k) return true;
    return false;
}

bool is_c_identifier(std::string_view s) {
    if (s.empty() || s.size() > 200 || is_keyword(s)) return false;
    if (!(std::isalpha(static_cast<unsigned char>(s[0])))) return false;
    for (char c : s)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
    return !is_reserved_name(s);
}

namespace {

std::string upper(std::string s) {
    for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

std::string json_escape(std::string_view s) {
    std::string o;
    for (char c : s) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            o += '\\';
            o += c;
        } else if (u < 0x20 || u == 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", u);
            o += buf;
        } else {
            o += c;
        }
    }
    return o;
}

std::string comment_safe(std::string_view s) {
    // The expression inside a /* */ comment: no "*/", no control characters.
    std::string o;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const auto u = static_cast<unsigned char>(s[i]);
        if (u < 0x20 || u == 0x7f) {
            o += ' ';
        } else if (s[i] == '*' && i + 1 < s.size() && s[i + 1] == '/') {
            o += "* ";
        } else {
            o += s[i];
        }
    }
    return o;
}

/// The element as stored in the output: T itself, or the raw integer of a fixed-point type.
template <class T, class Q>
struct storage {
    using type = T;
};
template <class T>
struct storage<T, cxform::q15> {
    using type = std::int16_t;
};
template <class T>
struct storage<T, cxform::q31> {
    using type = std::int32_t;
};

/// One piece of a mesh with its own transform: the whole OBJ file, or one glTF primitive
/// instance (its node's transform composed before the expression).
template <class T>
struct mesh_part {
    std::string name;
    obj_mesh<T> data;
};

/// Everything a bake computed, before it is spelled in a format. S: the stored element type.
template <class T, class S>
struct result {
    std::string cpp_expression;  // the transform, in C++ (evaluated in T)
    std::vector<std::pair<std::string, std::string>> literals;
    std::vector<std::string> headers;  // cxform headers the C++ expression needs (quat, euler, ...)
    bool projective = false;           // a perspective: a general 4x4, not an affine transform
    std::array<S, 16> matrix{};
    bool mesh = false, points = false, has_normals = false, has_uvs = false;
    std::size_t vertex_count = 0, normal_count = 0;  // points: positions and normals, each its own count
    std::vector<S> positions, normals, uvs;          // 3, 3 and 2 per vertex
    std::vector<std::uint32_t> indices;
    std::vector<mesh_group> groups;
    // cpp format only: the inputs (in T) per output entry, for the CXFORM_BAKE_VERIFY checks; for
    // a glTF scene the C++ transform of each part (node * expression) and each vertex's part.
    std::vector<T> in_positions, in_normals, in_uvs;
    std::vector<std::string> part_transforms;
    std::vector<std::uint32_t> vertex_part;
};

/// Collects warnings, at most `max_lines` of them (then one summary line).
class warning_log {
public:
    explicit warning_log(std::string& out) : out_(out) {}
    ~warning_log() {
        if (dropped_ > 0)
            out_ += "cxform-bake: warning: " + std::to_string(dropped_) + " more warning" + (dropped_ == 1 ? "" : "s") +
                    " of the same kinds\n";
    }
    warning_log(const warning_log&) = delete;
    warning_log& operator=(const warning_log&) = delete;
    void add(const std::string& msg) {
        if (lines_ >= max_lines) {
            ++dropped_;
            return;
        }
        ++lines_;
        out_ += "cxform-bake: warning: ";
        out_ += msg;
        out_ += '\n';
    }

private:
    static constexpr std::size_t max_lines = 20;
    std::string& out_;
    std::size_t lines_ = 0, dropped_ = 0;
};

[[noreturn]] void fail_at(const std::string& file, std::size_t line, const std::string& msg) {
    input_error e(msg);
    e.file = file;
    e.line = line;
    throw e;
}

template <class T>
std::string json_number(T x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, std::is_same_v<T, float> ? "%.9g" : "%.17g", static_cast<double>(x));
    std::string s = buf;
    if (s == "-0") s = "-0.0";
    return s;
}

/// x (in T) as stored: unchanged for floating output; for Q, the raw integer of cast<Q>(x) after
/// the range check. `where` names the value in messages; file/line the mesh line (empty: matrix).
template <class T, class Q>
typename storage<T, Q>::type store(T x, const char* where, warning_log* warnings, const std::string& file = {},
                                   std::size_t line = 0) {
    if constexpr (std::is_void_v<Q>) {
        return x;
    } else {
        if (!(x >= -1.0 && x <= 1.0))
            fail_at(file, line, std::string(where) + " is " + json_number(x) + ", outside the fixed-point range [-1, 1)");
        if (x == 1.0 && warnings)
            warnings->add((file.empty() ? std::string() : file + ":" + std::to_string(line) + ": ") + where +
                          " is 1.0, saturated to the fixed-point maximum");
        return cxform::cast<Q>(x).raw();
    }
}

template <class T>
void check_finite(const cxform::vec<T, 3>& v, const std::string& file, std::size_t line, const char* what) {
    if (!cxform::is_finite(v)) fail_at(file, line, std::string("the transformed ") + what + " is not finite (overflow)");
}

constexpr const char* axis_names[3][3] = {
    {"the transformed position's x", "the transformed position's y", "the transformed position's z"},
    {"the transformed normal's x", "the transformed normal's y", "the transformed normal's z"},
    {"the uv's u", "the uv's v", ""}};

// Transforms one mesh by `transform` and appends its vertices (and indices, not yet offset) to r,
// with r.has_normals / r.has_uvs saying which attributes to emit. `file`: where, for errors.
template <class T, class Q>
void add_part(result<T, typename storage<T, Q>::type>& r, const cxform::affine<T, 3>& transform, obj_mesh<T>& m,
              const std::string& file, bool cpp, warning_log& warnings) {
    using S = typename storage<T, Q>::type;
    // Every position and normal of the file is transformed once, then gathered per vertex.
    const std::size_t nv = m.v.size() / 3, nn = m.vn.size() / 3, nt = m.vt.size() / 2;
    auto line_of = [](const std::vector<std::uint32_t>& lines, std::size_t k) -> std::size_t {
        return k < lines.size() ? lines[k] : 0;
    };
    std::vector<S> tp, tn;
    reserve_huge(tp, 3 * nv);
    for (std::size_t k = 0; k < nv; ++k) {
        const cxform::point<T, 3> p{m.v[3 * k], m.v[3 * k + 1], m.v[3 * k + 2]};
        const auto q = cxform::transform_point(p, transform);
        check_finite(q.coords, file, line_of(m.v_line, k), "position");
        for (std::size_t i = 0; i < 3; ++i)
            tp.push_back(store<T, Q>(q[i], axis_names[0][i], &warnings, file, line_of(m.v_line, k)));
    }
    if (!cpp) std::vector<T>().swap(m.v);  // only the verify checks need the inputs again: free them
    const bool normals = r.has_normals;
    if (normals) {
        if (!(cxform::determinant(transform.linear) != T(0)))
            fail_at(file, line_of(m.vn_line, 0), "the transform is singular (e.g. a projection): the mesh's normals have no image");
        const auto nm = cxform::normal_matrix(transform);
        reserve_huge(tn, 3 * nn);
        tn.resize(3 * nn);
        for (std::size_t k = 0; k < nn; ++k) {
            const std::size_t line = line_of(m.vn_line, k);
            const cxform::vec<T, 3> n{m.vn[3 * k], m.vn[3 * k + 1], m.vn[3 * k + 2]};
            if (!cxform::try_normalize(n * nm)) fail_at(file, line, "the normal is zero or overflows after the transform");
            const auto q = cxform::apply_normal_matrix(cxform::normal<T, 3>(n), nm);
            check_finite(q.coords, file, line, "normal");
            for (std::size_t i = 0; i < 3; ++i) tn[3 * k + i] = store<T, Q>(q[i], axis_names[1][i], &warnings, file, line);
        }
        if (!cpp) std::vector<T>().swap(m.vn);
    }
    if (r.points) {
        r.vertex_count = nv;
        r.normal_count = normals ? nn : 0;
        r.positions = std::move(tp);
        r.normals = std::move(tn);
        if (cpp) {
            r.in_positions = m.v;
            r.in_normals = m.vn;
        }
        return;
    }
    // Indexed: one vertex per distinct (v, vt, vn) of the faces.
    const bool uvs = r.has_uvs;
    const std::size_t n = m.corners.size(), at = r.vertex_count;
    r.vertex_count += n;
    reserve_huge(r.positions, 3 * r.vertex_count);
    r.positions.resize(3 * r.vertex_count);
    if (normals) {
        reserve_huge(r.normals, 3 * r.vertex_count);
        r.normals.resize(3 * r.vertex_count);
    }
    if (uvs) {
        reserve_huge(r.uvs, 2 * r.vertex_count);
        r.uvs.resize(2 * r.vertex_count);
    }
    std::vector<S> tuv;
    if (uvs) {
        reserve_huge(tuv, 2 * nt);
        tuv.resize(2 * nt);
        for (std::size_t k = 0; k < nt; ++k)
            for (std::size_t i = 0; i < 2; ++i) tuv[2 * k + i] = store<T, Q>(m.vt[2 * k + i], axis_names[2][i], &warnings, file, 0);
    }
    if (cpp) {
        r.in_positions.resize(3 * r.vertex_count);
        if (normals) r.in_normals.resize(3 * r.vertex_count);
        if (uvs) r.in_uvs.resize(2 * r.vertex_count);
    }
    for (std::size_t k = 0; k < n; ++k) {
        const auto& c = m.corners[k];
        const std::size_t o = at + k;
        for (std::size_t i = 0; i < 3; ++i) r.positions[3 * o + i] = tp[3 * c.v + i];
        if (normals)
            for (std::size_t i = 0; i < 3; ++i) r.normals[3 * o + i] = tn[3 * c.vn + i];
        if (uvs)
            for (std::size_t i = 0; i < 2; ++i) r.uvs[2 * o + i] = tuv[2 * c.vt + i];
        if (cpp) {
            for (std::size_t i = 0; i < 3; ++i) r.in_positions[3 * o + i] = m.v[3 * c.v + i];
            if (normals)
                for (std::size_t i = 0; i < 3; ++i) r.in_normals[3 * o + i] = m.vn[3 * c.vn + i];
            if (uvs)
                for (std::size_t i = 0; i < 2; ++i) r.in_uvs[2 * o + i] = m.vt[2 * c.vt + i];
        }
    }
    if (r.indices.empty())
        r.indices = std::move(m.indices);  // the first (or only) part: no copy
    else
        r.indices.insert(r.indices.end(), m.indices.begin(), m.indices.end());
}

// T: the evaluation type (float, double); Q: void for floating output, else the fixed type.
template <class T, class Q>
result<T, typename storage<T, Q>::type> compute(const options& opt, std::string_view expression,
                                                const mesh_input* mesh, std::string& warning_text) {
    using S = typename storage<T, Q>::type;
    warning_log warnings(warning_text);
    const evaluated<T> ev = evaluate<T>(expression);
    result<T, S> r;
    r.cpp_expression = ev.cpp;
    r.literals = ev.literals;
    r.headers = ev.headers;
    r.projective = ev.projective;
    const auto& h = ev.matrix;
    static constexpr const char* entry_names[16] = {
        "matrix entry [0][0]", "matrix entry [0][1]", "matrix entry [0][2]", "matrix entry [0][3]",
        "matrix entry [1][0]", "matrix entry [1][1]", "matrix entry [1][2]", "matrix entry [1][3]",
        "matrix entry [2][0]", "matrix entry [2][1]", "matrix entry [2][2]", "matrix entry [2][3]",
        "matrix entry [3][0]", "matrix entry [3][1]", "matrix entry [3][2]", "matrix entry [3][3]"};
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < 4; ++j)
            // The last column (0, 0, 0, 1) is the homogeneous structure, not data: its 1
            // saturating to the maximum is expected and not worth a warning.
            // (A perspective's last column is data.)
            r.matrix[i * 4 + j] = store<T, Q>(h[i][j], entry_names[i * 4 + j], j == 3 && !r.projective ? nullptr : &warnings);
    if (!mesh) return r;
    if (ev.projective)
        throw input_error("a perspective transform cannot bake a mesh: its points would need the division by w "
                          "(and the ones on the camera plane have no image) and normals have no perspective image; "
                          "bake the mesh with the affine part (the look_at) and apply the projection at draw time",
                          ev.projective_column);
    r.mesh = true;
    r.points = opt.points;
    const bool cpp = opt.format == output_format::cpp;
    if (mesh->kind == mesh_kind::gltf) {
        if (opt.points) fail_at(mesh->file, 0, "--points applies to OBJ files only");
        std::string notes;
        auto parts = read_gltf<T>(*mesh->source, mesh->file, notes);
        for (std::size_t b = 0, e; (e = notes.find('\n', b)) != std::string::npos; b = e + 1)
            warnings.add(mesh->file + ": " + notes.substr(b, e - b));
        bool first = true;
        for (std::size_t k = 0; k < parts.size(); ++k) {
            auto& part = parts[k];
            if (!first && (part.mesh.has_normals != r.has_normals || part.mesh.has_uvs != r.has_uvs)) {
                // One vertex layout for the whole scene: drop what not every primitive has.
                warnings.add(mesh->file + ": " + part.name + " has " + (part.mesh.has_normals ? "" : "no ") + "normals and " +
                             (part.mesh.has_uvs ? "" : "no ") + "uvs, unlike the first primitive: baked without the "
                             "attributes not every primitive has");
            }
            if (first) {
                r.has_normals = part.mesh.has_normals;
                r.has_uvs = part.mesh.has_uvs;
                first = false;
            } else {
                r.has_normals = r.has_normals && part.mesh.has_normals;
                r.has_uvs = r.has_uvs && part.mesh.has_uvs;
            }
        }
        for (std::size_t k = 0; k < parts.size(); ++k) {
            auto& part = parts[k];
            part.mesh.has_normals = r.has_normals;
            part.mesh.has_uvs = r.has_uvs;
            const auto transform = opt.per_node ? ev.transform : part.node * ev.transform;
            if (!(cxform::is_finite(transform.translation) && cxform::is_finite(transform.linear[0]) &&
                  cxform::is_finite(transform.linear[1]) && cxform::is_finite(transform.linear[2])))
                fail_at(mesh->file, 0, part.name + ": the node's transform times the expression overflows");
            if (cpp) {
                r.part_transforms.push_back(opt.per_node ? std::string("transform") : "(" + part.node_cpp + " * transform)");
            }
            const std::size_t base = r.vertex_count;
            const std::size_t first_index = r.indices.size();
            add_part<T, Q>(r, transform, part.mesh, mesh->file + ": " + part.name, cpp, warnings);
            for (std::size_t i = first_index; i < r.indices.size(); ++i) r.indices[i] += static_cast<std::uint32_t>(base);
            r.groups.push_back({part.name, first_index, r.indices.size() - first_index});
            if (cpp) r.vertex_part.resize(r.vertex_count, static_cast<std::uint32_t>(k));
        }
        if (r.vertex_count == 0) fail_at(mesh->file, 0, "the scene has no triangles to bake");
        return r;
    }
    const std::string& file = mesh->file;
    obj_mesh<T> m = read_obj<T>(*mesh->source, file);
    if (m.v.empty()) fail_at(file, 0, "the mesh is empty: it has no vertices ('v' lines)");
    if (!opt.points && m.indices.empty())
        fail_at(file, 0, "the mesh has no faces ('f' lines), so nothing could render it; --points bakes its "
                         "positions and normals without faces");
    if (m.polygons_over_4)
        warnings.add(file + ": " + std::to_string(m.polygons_over_4) +
                     (m.polygons_over_4 == 1 ? " face" : " faces") +
                     " with more than 4 corners triangulated as a fan (correct for convex polygons)");
    if (m.ignored_colours) warnings.add(file + ": vertex colours (v x y z r g b) are not baked");
    r.has_normals = opt.points ? !m.vn.empty() : m.has_normals;
    r.has_uvs = !opt.points && m.has_uvs;
    add_part<T, Q>(r, ev.transform, m, file, cpp, warnings);
    r.groups = std::move(m.groups);
    return r;
}

// --- spelling numbers ----------------------------------------------------------------------

/// The C / C++ literal of a stored value (hex float with the decimal beside it when `comment`).
template <class S>
void append_literal(std::string& o, S x, bool comment) {
    if constexpr (std::is_floating_point_v<S>) {
        o += hex_literal(x);
        if (comment) {
            // The value in decimal beside the exact hex literal, for the reader.
            o += " /* ";
            o += short_decimal(x);
            o += " */";
        }
    } else {
        o += std::to_string(static_cast<long long>(x));
    }
}

template <class S>
void append_json(std::string& o, S x) {
    if constexpr (std::is_floating_point_v<S>) {
        o += json_number(x);
    } else {
        o += std::to_string(static_cast<long long>(x));
    }
}

std::string c_string(std::string_view s) {
    // A C string literal of s: printable ASCII as is, everything else as an octal escape.
    std::string o = "\"";
    for (char c : s) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            o += '\\';
            o += c;
        } else if (u < 0x20 || u >= 0x7f || c == '?') {  // '?': no trigraphs
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\%03o", u);
            o += buf;
        } else {
            o += c;
        }
    }
    return o + "\"";
}

struct names {
    std::string version, guard, type_word, scalar_c, upper_name;
    bool fixed = false;
};

names names_of(const options& opt) {
    names n;
    n.fixed = opt.type == element_type::q15 || opt.type == element_type::q31;
    n.scalar_c = opt.type == element_type::f32   ? "float"
                 : opt.type == element_type::f64 ? "double"
                 : opt.type == element_type::q15 ? "int16_t"
                                                 : "int32_t";
    n.type_word = opt.type == element_type::f32   ? "float"
                  : opt.type == element_type::f64 ? "double"
                  : opt.type == element_type::q15 ? "q15"
                                                  : "q31";
    n.version = std::to_string(CXFORM_VERSION_MAJOR) + "." + std::to_string(CXFORM_VERSION_MINOR) + "." +
                std::to_string(CXFORM_VERSION_PATCH);
    // The guard keeps the name's case, so the headers of -n demo and -n DEMO can be included together.
    n.guard = "CXFORM_BAKE_" + opt.name + "_H";
    n.upper_name = upper(opt.name);
    return n;
}

template <class T, class S>
std::string head_comment(const options& opt, const names& n, std::string_view expression, const result<T, S>& r) {
    std::string o = "/* Generated by cxform-bake " + n.version + ". Do not edit.\n * Expression: ";
    o += comment_safe(expression);
    o += "\n * Element type: ";
    o += n.type_word;
    if (n.fixed) {
        o += " (raw integers; value = raw / 2^";
        o += opt.type == element_type::q15 ? "15" : "31";
        o += ")";
    } else {
        o += " (hex-float literals: exact bits)";
    }
    o += "\n * Convention: row vectors, v' = v M; 4x4 homogeneous matrix, row-major, translation\n"
         " * in the bottom row.";
    if (r.projective)
        o += "\n * A perspective (not affine): (x, y, z, 1) M is the clip position; divide by its w.";
    if (r.mesh && r.points) {
        o += " Mesh positions and normals are already transformed.\n";
    } else if (r.mesh) {
        o += " Mesh: indexed triangles (3 indices each, counter-clockwise as in the\n"
             " * file); positions transformed as points, normals by the normal matrix, uvs unchanged;\n * layout: ";
        o += opt.layout == mesh_layout::interleaved ? "interleaved (one struct per vertex)" : "one array per attribute";
        o += ".\n";
    } else {
        o += "\n";
    }
    return o + " */\n";
}

/// Rows of `cols` values from `v` as C initialisers: "    {a, b, c},\n".
template <class S>
void c_rows(std::string& o, const std::vector<S>& v, std::size_t cols, bool comment, const char* indent = "    ") {
    const std::size_t rows = v.size() / cols;
    for (std::size_t i = 0; i < rows; ++i) {
        o += indent;
        o += '{';
        for (std::size_t j = 0; j < cols; ++j) {
            if (j) o += ", ";
            append_literal(o, v[i * cols + j], comment);
        }
        o += i + 1 < rows ? "},\n" : "}\n";
    }
}

void c_indices(std::string& o, const std::vector<std::uint32_t>& idx) {
    for (std::size_t i = 0; i < idx.size(); ++i) {
        o += i % 12 == 0 ? "    " : " ";
        o += std::to_string(idx[i]);
        if (i + 1 < idx.size()) o += ',';
        if (i % 12 == 11 || i + 1 == idx.size()) o += '\n';
    }
}

template <class T, class S>
std::string render_c(const options& opt, std::string_view expression, const result<T, S>& r) {
    const names n = names_of(opt);
    const bool comment = !n.fixed;
    std::string o = head_comment(opt, n, expression, r);
    o += "#ifndef " + n.guard + "\n#define " + n.guard + "\n\n";
    if (n.fixed || (r.mesh && !r.points)) o += "#include <stdint.h>\n\n";
    o += "static const " + n.scalar_c + " " + opt.name + "[4][4] = {\n";
    c_rows(o, std::vector<S>(r.matrix.begin(), r.matrix.end()), 4, comment);
    o += "};\n";
    if (!r.mesh) return o + "\n#endif /* " + n.guard + " */\n";
    auto array = [&](const std::string& suffix, const std::vector<S>& v, std::size_t cols) {
        const std::size_t rows = v.size() / cols;
        if (rows == 0) {
            o += "/* " + opt.name + "_" + suffix + ": no entries */\n";
            return;
        }
        o += "static const " + n.scalar_c + " " + opt.name + "_" + suffix + "[" + std::to_string(rows) + "][" +
             std::to_string(cols) + "] = {\n";
        c_rows(o, v, cols, comment);
        o += "};\n";
    };
    if (r.points) {
        o += "\n#define " + n.upper_name + "_POSITIONS_COUNT " + std::to_string(r.vertex_count) + "\n";
        array("positions", r.positions, 3);
        if (r.has_normals) {
            o += "\n#define " + n.upper_name + "_NORMALS_COUNT " + std::to_string(r.normal_count) + "\n";
            array("normals", r.normals, 3);
        }
        return o + "\n#endif /* " + n.guard + " */\n";
    }
    o += "\n#define " + n.upper_name + "_VERTEX_COUNT " + std::to_string(r.vertex_count) + "\n";
    if (opt.layout == mesh_layout::interleaved) {
        o += "struct " + opt.name + "_vertex {\n    " + n.scalar_c + " position[3];\n";
        if (r.has_normals) o += "    " + n.scalar_c + " normal[3];\n";
        if (r.has_uvs) o += "    " + n.scalar_c + " uv[2];\n";
        o += "};\nstatic const struct " + opt.name + "_vertex " + opt.name + "_vertices[" + std::to_string(r.vertex_count) +
             "] = {\n";
        for (std::size_t k = 0; k < r.vertex_count; ++k) {
            auto part = [&](const std::vector<S>& v, std::size_t cols) {
                o += '{';
                for (std::size_t j = 0; j < cols; ++j) {
                    if (j) o += ", ";
                    append_literal(o, v[k * cols + j], comment);
                }
                o += '}';
            };
            o += "    {";
            part(r.positions, 3);
            if (r.has_normals) {
                o += ", ";
                part(r.normals, 3);
            }
            if (r.has_uvs) {
                o += ", ";
                part(r.uvs, 2);
            }
            o += k + 1 < r.vertex_count ? "},\n" : "}\n";
        }
        o += "};\n";
    } else {
        array("positions", r.positions, 3);
        if (r.has_normals) array("normals", r.normals, 3);
        if (r.has_uvs) array("uvs", r.uvs, 2);
    }
    o += "\n#define " + n.upper_name + "_INDEX_COUNT " + std::to_string(r.indices.size()) + "\n";
    o += "static const uint32_t " + opt.name + "_indices[" + std::to_string(r.indices.size()) + "] = {\n";
    c_indices(o, r.indices);
    o += "};\n";
    if (!r.groups.empty()) {
        o += "\n/* Groups (OBJ g / o; glTF: one per node primitive): a name and a range of the index buffer (first index, index count). */\n";
        o += "#define " + n.upper_name + "_GROUP_COUNT " + std::to_string(r.groups.size()) + "\n";
        o += "static const char *const " + opt.name + "_group_names[" + std::to_string(r.groups.size()) + "] = {\n";
        for (std::size_t g = 0; g < r.groups.size(); ++g)
            o += "    " + c_string(r.groups[g].name) + (g + 1 < r.groups.size() ? ",\n" : "\n");
        o += "};\nstatic const uint32_t " + opt.name + "_groups[" + std::to_string(r.groups.size()) + "][2] = {\n";
        for (std::size_t g = 0; g < r.groups.size(); ++g)
            o += "    {" + std::to_string(r.groups[g].first_index) + ", " + std::to_string(r.groups[g].index_count) +
                 (g + 1 < r.groups.size() ? "},\n" : "}\n");
        o += "};\n";
    }
    return o + "\n#endif /* " + n.guard + " */\n";
}

template <class T, class S>
std::string render_json(const options& opt, std::string_view expression, const result<T, S>& r) {
    const names n = names_of(opt);
    std::string o = "{\n  \"generator\": \"cxform-bake " + n.version + "\",\n";
    o += "  \"expression\": \"" + json_escape(expression) + "\",\n";
    o += "  \"name\": \"" + opt.name + "\",\n  \"type\": \"" + n.type_word + "\",\n";
    if (n.fixed) o += std::string("  \"scale\": ") + (opt.type == element_type::q15 ? "32768" : "2147483648") + ",\n";
    o += "  \"convention\": \"row vectors (v' = v M); 4x4 homogeneous matrix, row-major, translation in the bottom row\",\n";
    if (r.mesh && !r.points)
        o += "  \"mesh\": \"indexed triangles: 3 indices each into positions, normals and uvs (positions as points, "
             "normals by the normal matrix, uvs unchanged)\",\n";
    bool first = true;
    auto table = [&](const char* key, const std::vector<S>& v, std::size_t cols) {
        o += first ? "" : ",\n";
        first = false;
        o += "  \"";
        o += key;
        o += "\": [";
        const std::size_t rows = v.size() / cols;
        for (std::size_t i = 0; i < rows; ++i) {
            o += i ? ",\n    [" : "\n    [";
            for (std::size_t j = 0; j < cols; ++j) {
                if (j) o += ", ";
                append_json(o, v[i * cols + j]);
            }
            o += "]";
        }
        o += rows ? "\n  ]" : "]";
    };
    table("matrix", std::vector<S>(r.matrix.begin(), r.matrix.end()), 4);
    if (r.mesh) {
        table("positions", r.positions, 3);
        if (r.has_normals) table("normals", r.normals, 3);
        if (r.has_uvs) table("uvs", r.uvs, 2);
        if (!r.points) {
            o += ",\n  \"indices\": [\n";
            c_indices(o, r.indices);
            o += "  ]";
            if (!r.groups.empty()) {
                o += ",\n  \"groups\": [";
                for (std::size_t g = 0; g < r.groups.size(); ++g)
                    o += std::string(g ? ",\n    " : "\n    ") + "{\"name\": \"" + json_escape(r.groups[g].name) +
                         "\", \"first_index\": " + std::to_string(r.groups[g].first_index) +
                         ", \"index_count\": " + std::to_string(r.groups[g].index_count) + "}";
                o += "\n  ]";
            }
        }
    }
    return o + "\n}\n";
}

template <class T, class S>
std::string render_cpp(const options& opt, std::string_view expression, const result<T, S>& r) {
    // C++: constexpr cxform types, and (under CXFORM_BAKE_VERIFY) static_asserts that the same
    // expression evaluated by the compiler gives the same bits.
    const names n = names_of(opt);
    const std::string elem = n.fixed ? "cxform::" + n.type_word : n.scalar_c;
    auto entry = [&](std::string& o, S x) {
        if (n.fixed) o += elem + "::from_raw(";
        append_literal(o, x, false);
        if (n.fixed) o += ")";
    };
    std::string o = head_comment(opt, n, expression, r);
    o += "#pragma once\n\n#include <array>\n";
    if (r.mesh && !r.points) o += "#include <cstdint>\n";
    o += "\n#include <cxform/affine.hpp>\n";
    if (n.fixed) o += "#include <cxform/fixed.hpp>\n";
    if (r.mesh) o += "#include <cxform/geometry.hpp>\n";
    o += "\n";
    auto vec_of = [&](std::string& out, const std::string& type, const S* v, std::size_t count) {
        out += type + "{";
        for (std::size_t i = 0; i < count; ++i) {
            if (i) out += ", ";
            entry(out, v[i]);
        }
        out += "}";
    };
    const std::string vec3 = "cxform::vec<" + elem + ", 3>";
    const std::string vec4 = "cxform::vec<" + elem + ", 4>";
    if (n.fixed || r.projective) {
        // Fixed point, or a perspective (not affine): the 4x4 matrix itself.
        o += "inline constexpr cxform::mat<" + elem + ", 4, 4> " + opt.name + "{{\n";
        for (std::size_t i = 0; i < 4; ++i) {
            o += "    ";
            vec_of(o, vec4, &r.matrix[i * 4], 4);
            o += i < 3 ? ",\n" : "}};\n";
        }
    } else {
        o += "inline constexpr cxform::affine<" + elem + ", 3> " + opt.name + "{\n    cxform::mat<" + elem + ", 3, 3>{{\n";
        for (std::size_t i = 0; i < 3; ++i) {
            o += "        ";
            vec_of(o, vec3, &r.matrix[i * 4], 3);
            o += i < 2 ? ",\n" : "}},\n";
        }
        o += "    ";
        vec_of(o, vec3, &r.matrix[12], 3);
        o += "};\n";
    }
    const std::string point_t = n.fixed ? vec3 : "cxform::point<" + elem + ", 3>";
    const std::string normal_t = n.fixed ? vec3 : "cxform::normal<" + elem + ", 3>";
    const std::string uv_t = "cxform::vec<" + elem + ", 2>";
    auto array = [&](const std::string& suffix, const std::string& type, const std::vector<S>& v, std::size_t cols) {
        const std::size_t rows = v.size() / cols;
        o += "\ninline constexpr std::array<" + type + ", " + std::to_string(rows) + "> " + opt.name + "_" + suffix + "{{";
        for (std::size_t i = 0; i < rows; ++i) {
            o += i ? ",\n    " : "\n    ";
            vec_of(o, type, &v[i * cols], cols);
        }
        o += "}};\n";
    };
    const bool interleaved = r.mesh && !r.points && opt.layout == mesh_layout::interleaved;
    if (r.mesh && r.points) {
        array("positions", point_t, r.positions, 3);
        if (r.has_normals) array("normals", normal_t, r.normals, 3);
    } else if (interleaved) {
        o += "\nstruct " + opt.name + "_vertex {\n    " + point_t + " position;\n";
        if (r.has_normals) o += "    " + normal_t + " normal;\n";
        if (r.has_uvs) o += "    " + uv_t + " uv;\n";
        o += "};\ninline constexpr std::array<" + opt.name + "_vertex, " + std::to_string(r.vertex_count) + "> " +
             opt.name + "_vertices{{";
        for (std::size_t k = 0; k < r.vertex_count; ++k) {
            o += k ? ",\n    {" : "\n    {";
            vec_of(o, point_t, &r.positions[3 * k], 3);
            if (r.has_normals) {
                o += ", ";
                vec_of(o, normal_t, &r.normals[3 * k], 3);
            }
            if (r.has_uvs) {
                o += ", ";
                vec_of(o, uv_t, &r.uvs[2 * k], 2);
            }
            o += "}";
        }
        o += "}};\n";
    } else if (r.mesh) {
        array("positions", point_t, r.positions, 3);
        if (r.has_normals) array("normals", normal_t, r.normals, 3);
        if (r.has_uvs) array("uvs", uv_t, r.uvs, 2);
    }
    if (r.mesh && !r.points) {
        o += "\ninline constexpr std::array<std::uint32_t, " + std::to_string(r.indices.size()) + "> " + opt.name +
             "_indices{{\n";
        c_indices(o, r.indices);
        o += "}};\n";
        if (!r.groups.empty()) {
            o += "\n// Groups (OBJ g / o; glTF: one per node primitive): a name and a range of the index buffer.\nstruct " + opt.name +
                 "_group {\n    const char* name;\n    std::uint32_t first_index, index_count;\n};\n";
            o += "inline constexpr std::array<" + opt.name + "_group, " + std::to_string(r.groups.size()) + "> " +
                 opt.name + "_groups{{\n";
            for (std::size_t g = 0; g < r.groups.size(); ++g)
                o += "    {" + c_string(r.groups[g].name) + ", " + std::to_string(r.groups[g].first_index) + ", " +
                     std::to_string(r.groups[g].index_count) + (g + 1 < r.groups.size() ? "},\n" : "}\n");
            o += "}};\n";
        }
    }
    o += "\n#ifdef CXFORM_BAKE_VERIFY\n// The compiler's own evaluation of the same expression, compared bit for bit.\n";
    o += "#include <bit>\n#include <cxform/angle.hpp>\n#include <cxform/cast.hpp>\n#include <cxform/geometry.hpp>\n"
         "#include <cxform/projection.hpp>\n#include <cxform/reflection.hpp>\n#include <cxform/rotation.hpp>\n"
         "#include <cxform/scale.hpp>\n#include <cxform/shear.hpp>\n";
    std::vector<std::string> headers = r.headers;
    if (!r.part_transforms.empty() && std::find(headers.begin(), headers.end(), "quat") == headers.end())
        headers.emplace_back("quat");
    for (const auto& h : headers) o += "#include <cxform/" + h + ".hpp>\n";
    const std::string ns = "cxform_bake_verify_" + opt.name;
    // The baked symbols are named with `::`: the namespace's own `transform` / `normal_matrix` /
    // `same_bits` would otherwise hide a symbol of the same name (-n transform) and the check
    // would compare a value with itself.
    const std::string baked = "::" + opt.name;
    o += "namespace " + ns + " {\ntemplate <class A, class B>\nconstexpr bool same_bits(const A& a, const B& b) {\n"
         "    static_assert(sizeof(A) == sizeof(B));\n"
         "    return std::bit_cast<std::array<unsigned char, sizeof(A)>>(a) ==\n"
         "           std::bit_cast<std::array<unsigned char, sizeof(B)>>(b);\n}\n";
    for (const auto& [dec, hex] : r.literals)
        o += "static_assert(same_bits(" + dec + ", " + hex + "));  // the literal reads as the tool read it\n";
    o += "inline constexpr auto transform = " + r.cpp_expression + ";\n";
    if (n.fixed) {
        o += "static_assert(same_bits(" + baked + ", cxform::cast<" + elem + ">(transform.dense())));\n";
    } else {
        o += "static_assert(same_bits(" + baked + ", transform));\n";
    }
    const std::string T_ = type_name<T>();
    auto input = [&](const char* type, const std::vector<T>& v, std::size_t k, std::size_t cols) {
        std::string s = std::string(type) + "<" + T_ + (cols == 2 ? ", 2>{" : ", 3>{");
        for (std::size_t i = 0; i < cols; ++i) s += (i ? ", " : "") + hex_literal(v[k * cols + i]);
        return s + "}";
    };
    auto baked_at = [&](const char* array_suffix, const char* member, std::size_t k) {
        return interleaved ? baked + "_vertices[" + std::to_string(k) + "]." + member
                           : baked + "_" + array_suffix + "[" + std::to_string(k) + "]";
    };
    auto cast = [&](const std::string& img, const char* coords) {
        return n.fixed ? "cxform::cast<" + elem + ">(" + img + coords + ")" : img;
    };
    // A glTF scene: each part's transform (its node's, composed in C++ from the node's TRS or
    // matrix and its parents', times the expression).
    const bool parts = !r.part_transforms.empty();
    for (std::size_t k = 0; k < r.part_transforms.size(); ++k) {
        o += "inline constexpr auto transform_" + std::to_string(k) + " = " + r.part_transforms[k] + ";\n";
        if (!r.in_normals.empty())
            o += "inline constexpr auto normal_matrix_" + std::to_string(k) + " = cxform::normal_matrix(transform_" +
                 std::to_string(k) + ");\n";
    }
    auto transform_of = [&](const char* what, std::size_t k) {
        return parts ? std::string(what) + "_" + std::to_string(r.vertex_part[k]) : std::string(what);
    };
    for (std::size_t k = 0; k < r.in_positions.size() / 3; ++k) {
        const std::string img = "cxform::transform_point(" + input("cxform::point", r.in_positions, k, 3) + ", " +
                                transform_of("transform", k) + ")";
        o += "static_assert(same_bits(" + baked_at("positions", "position", k) + ", " + cast(img, ".coords") + "));\n";
    }
    if (!r.in_normals.empty()) {
        if (!parts) o += "inline constexpr auto normal_matrix = cxform::normal_matrix(transform);\n";
        for (std::size_t k = 0; k < r.in_normals.size() / 3; ++k) {
            const std::string img = "cxform::apply_normal_matrix(" + input("cxform::normal", r.in_normals, k, 3) + ", " +
                                    transform_of("normal_matrix", k) + ")";
            o += "static_assert(same_bits(" + baked_at("normals", "normal", k) + ", " + cast(img, ".coords") + "));\n";
        }
    }
    for (std::size_t k = 0; k < r.in_uvs.size() / 2; ++k)
        o += "static_assert(same_bits(" + baked_at("uvs", "uv", k) + ", " + cast(input("cxform::vec", r.in_uvs, k, 2), "") +
             "));  // uvs are not transformed\n";
    o += "}  // namespace " + ns + "\n#endif  // CXFORM_BAKE_VERIFY\n";
    return o;
}

// --- binary output: a .bin of little-endian data, a header declaring it, a .S placing it ------

template <class S>
void append_bytes(std::string& data, const S* v, std::size_t count) {
    if constexpr (std::endian::native == std::endian::little) {
        data.append(reinterpret_cast<const char*>(v), count * sizeof(S));  // no zero-fill first
    } else {
        const std::size_t at = data.size();
        data.resize(at + count * sizeof(S));
        for (std::size_t i = 0; i < count; ++i) {
            unsigned char b[sizeof(S)];
            std::memcpy(b, &v[i], sizeof(S));
            for (std::size_t j = 0; j < sizeof(S); ++j) data[at + i * sizeof(S) + j] = static_cast<char>(b[sizeof(S) - 1 - j]);
        }
    }
}

std::string asm_string(std::string_view s) {
    std::string o = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') o += '\\';
        o += c;
    }
    return o + "\"";
}

template <class T, class S>
void render_bin(const options& opt, std::string_view expression, const std::shared_ptr<const result<T, S>>& owner,
                const std::string& data_path, bake_output& out) {
    const result<T, S>& r = *owner;
    const names n = names_of(opt);
    std::string& h = out.header;
    std::string& s = out.assembly;
    // The .bin's pieces: on a little-endian host each array as it is in r (no copy of tens of MB),
    // else (and for the interleaved vertices) little-endian bytes made here.
    struct bin_data {
        std::shared_ptr<const void> result;
        std::list<std::string> bytes;
    };
    const auto keep = std::make_shared<bin_data>();
    keep->result = owner;
    out.data_owner = keep;
    std::size_t bin_size = 0;
    auto put_copy = [&](const auto* v, std::size_t count) {
        std::string& b = keep->bytes.emplace_back();
        append_bytes(b, v, count);
        out.data.emplace_back(b);
        bin_size += b.size();
    };
    auto put = [&](const auto* v, std::size_t count) {
        if constexpr (std::endian::native == std::endian::little) {
            out.data.emplace_back(reinterpret_cast<const char*>(v), count * sizeof(*v));
            bin_size += count * sizeof(*v);
        } else {
            put_copy(v, count);
        }
    };
    // Each symbol: its name, its C declaration, and its byte range in the .bin.
    struct symbol {
        std::string name, decl;
        std::size_t offset, size;
    };
    std::vector<symbol> syms;
    auto add = [&](const std::string& name, const std::string& decl, auto fill) {
        const std::size_t at = bin_size;
        fill();
        syms.push_back({name, decl, at, bin_size - at});
    };
    add(opt.name, "extern const " + n.scalar_c + " " + opt.name + "[4][4];", [&] { put(r.matrix.data(), 16); });
    h = head_comment(opt, n, expression, r);
    h += "/* Binary data: the symbols below are defined by the assembler file generated with this header\n"
         " * (.incbin of the .bin file, little-endian): add that .S file to the build. */\n";
    h += "#ifndef " + n.guard + "\n#define " + n.guard + "\n\n#include <stdint.h>\n\n";
    h += "#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__\n"
         "#error \"cxform-bake's binary data is little-endian\"\n#endif\n\n";
    if (r.mesh) {
        const std::string rows = std::to_string(r.vertex_count);
        if (r.points) {
            h += "#define " + n.upper_name + "_POSITIONS_COUNT " + rows + "\n";
            if (r.has_normals) h += "#define " + n.upper_name + "_NORMALS_COUNT " + std::to_string(r.normal_count) + "\n";
        } else {
            h += "#define " + n.upper_name + "_VERTEX_COUNT " + rows + "\n";
            h += "#define " + n.upper_name + "_INDEX_COUNT " + std::to_string(r.indices.size()) + "\n";
        }
        if (!r.points && opt.layout == mesh_layout::interleaved) {
            const std::size_t per = 3 + (r.has_normals ? 3 : 0) + (r.has_uvs ? 2 : 0);
            h += "\nstruct " + opt.name + "_vertex {\n    " + n.scalar_c + " position[3];\n";
            if (r.has_normals) h += "    " + n.scalar_c + " normal[3];\n";
            if (r.has_uvs) h += "    " + n.scalar_c + " uv[2];\n";
            h += "};\n/* No padding: the .bin holds " + std::to_string(per * sizeof(S)) + " bytes per vertex. */\n";
            h += "typedef char " + opt.name + "_vertex_size_check[sizeof(struct " + opt.name + "_vertex) == " +
                 std::to_string(per * sizeof(S)) + " ? 1 : -1];\n";
            add(opt.name + "_vertices",
                "extern const struct " + opt.name + "_vertex " + opt.name + "_vertices[" + rows + "];", [&] {
                    std::vector<S> v;
                    v.reserve(per * r.vertex_count);
                    for (std::size_t k = 0; k < r.vertex_count; ++k) {
                        v.insert(v.end(), &r.positions[3 * k], &r.positions[3 * k] + 3);
                        if (r.has_normals) v.insert(v.end(), &r.normals[3 * k], &r.normals[3 * k] + 3);
                        if (r.has_uvs) v.insert(v.end(), &r.uvs[2 * k], &r.uvs[2 * k] + 2);
                    }
                    put_copy(v.data(), v.size());
                });
        } else {
            add(opt.name + "_positions", "extern const " + n.scalar_c + " " + opt.name + "_positions[" + rows + "][3];",
                [&] { put(r.positions.data(), r.positions.size()); });
            if (r.has_normals)
                add(opt.name + "_normals",
                    "extern const " + n.scalar_c + " " + opt.name + "_normals[" +
                        std::to_string(r.points ? r.normal_count : r.vertex_count) + "][3];",
                    [&] { put(r.normals.data(), r.normals.size()); });
            if (r.has_uvs)
                add(opt.name + "_uvs", "extern const " + n.scalar_c + " " + opt.name + "_uvs[" + rows + "][2];",
                    [&] { put(r.uvs.data(), r.uvs.size()); });
        }
        if (!r.points)
            add(opt.name + "_indices",
                "extern const uint32_t " + opt.name + "_indices[" + std::to_string(r.indices.size()) + "];",
                [&] { put(r.indices.data(), r.indices.size()); });
    }
    h += "\n#ifdef __cplusplus\nextern \"C\" {\n#endif\n";
    for (const auto& sym : syms) h += sym.decl + "\n";
    h += "#ifdef __cplusplus\n}\n#endif\n";
    if (r.mesh && !r.points && !r.groups.empty()) {
        h += "\n/* Groups (OBJ g / o; glTF: one per node primitive): a name and a range of the index buffer (first index, index count). */\n";
        h += "#define " + n.upper_name + "_GROUP_COUNT " + std::to_string(r.groups.size()) + "\n";
        h += "static const char *const " + opt.name + "_group_names[" + std::to_string(r.groups.size()) + "] = {\n";
        for (std::size_t g = 0; g < r.groups.size(); ++g)
            h += "    " + c_string(r.groups[g].name) + (g + 1 < r.groups.size() ? ",\n" : "\n");
        h += "};\nstatic const uint32_t " + opt.name + "_groups[" + std::to_string(r.groups.size()) + "][2] = {\n";
        for (std::size_t g = 0; g < r.groups.size(); ++g)
            h += "    {" + std::to_string(r.groups[g].first_index) + ", " + std::to_string(r.groups[g].index_count) +
                 (g + 1 < r.groups.size() ? "},\n" : "}\n");
        h += "};\n";
    }
    h += "\n#endif /* " + n.guard + " */\n";

    s = "/* Generated by cxform-bake " + n.version + ". Do not edit.\n * The data of " + opt.name +
        "'s header, read from the .bin file by .incbin: the compiler never parses it. */\n";
    s += "#if defined(__APPLE__)\n#  define CXFORM_BAKE_SYMBOL(s) _##s\n    .section __TEXT,__const\n#else\n"
         "#  define CXFORM_BAKE_SYMBOL(s) s\n    .section .rodata\n#endif\n";
    for (const auto& sym : syms) {
        s += "\n    .balign 16\n    .globl CXFORM_BAKE_SYMBOL(" + sym.name + ")\n#if defined(__ELF__)\n    .type CXFORM_BAKE_SYMBOL(" +
             sym.name + "), %object\n    .size CXFORM_BAKE_SYMBOL(" + sym.name + "), " + std::to_string(sym.size) +
             "\n#endif\nCXFORM_BAKE_SYMBOL(" + sym.name + "):\n    .incbin " + asm_string(data_path) + ", " +
             std::to_string(sym.offset) + ", " + std::to_string(sym.size) + "\n";
    }
    s += "\n#if defined(__ELF__)\n    .section .note.GNU-stack,\"\",%progbits\n#endif\n";
}

template <class T, class Q>
void bake_as(const options& opt, std::string_view expression, const mesh_input* mesh, std::string& warnings,
             const std::string& data_path, bake_output& out) {
    using S = typename storage<T, Q>::type;
    const std::shared_ptr<const result<T, S>> r =
        std::make_shared<const result<T, S>>(compute<T, Q>(opt, expression, mesh, warnings));
    switch (opt.format) {
        case output_format::c: out.text = render_c(opt, expression, *r); break;
        case output_format::cpp: out.text = render_cpp(opt, expression, *r); break;
        case output_format::json: out.text = render_json(opt, expression, *r); break;
        case output_format::bin: render_bin(opt, expression, r, data_path, out); break;
    }
}

}  // namespace

bake_output bake(const options& opt, std::string_view expression, const mesh_input* mesh, std::string& warnings,
                 const std::string& data_path) {
    bake_output out;
    switch (opt.type) {
        case element_type::f32: bake_as<float, void>(opt, expression, mesh, warnings, data_path, out); break;
        case element_type::f64: bake_as<double, void>(opt, expression, mesh, warnings, data_path, out); break;
        case element_type::q15: bake_as<double, cxform::q15>(opt, expression, mesh, warnings, data_path, out); break;
        case element_type::q31: bake_as<double, cxform::q31>(opt, expression, mesh, warnings, data_path, out); break;
    }
    return out;
}

}  // namespace cxform_bake
