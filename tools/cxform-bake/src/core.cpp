// cxform-bake — evaluation and the three output formats.
// Distributed under the Boost Software License, Version 1.0.
#include "evaluate.hpp"  // first: it sets CXFORM_ASSERT_HANDLER

#include <cxform/cast.hpp>
#include <cxform/fixed.hpp>
#include <cxform/geometry.hpp>

#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <optional>
#include <vector>

#include "core.hpp"
#include "obj.hpp"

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

bool is_c_identifier(std::string_view s) {
    if (s.empty() || s.size() > 200) return false;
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
        if (s == k) return false;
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

/// A table of numbers with its C/C++/JSON spellings.
struct table {
    std::string name;            // C symbol suffix ("" for the matrix)
    std::size_t rows = 0, cols = 0;
    std::vector<std::string> c;  // literal per entry (C and C++)
    std::vector<std::string> j;  // JSON number per entry
    std::vector<std::string> d;  // floating types: the shortest decimal, for a C comment
};

template <class T>
std::string json_number(T x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, std::is_same_v<T, float> ? "%.9g" : "%.17g", static_cast<double>(x));
    std::string s = buf;
    if (s == "-0") s = "-0.0";
    return s;
}

struct fixed_info {
    const char* c_type;
    const char* cpp_type;
    int frac_bits;
};

// `file`/`line`: the mesh line the value comes from (empty for the matrix).
template <class Q>
void push_fixed(table& t, double x, const std::string& where, std::string& warnings,
                const std::string& file = {}, std::size_t line = 0) {
    if (!(x >= -1.0 && x <= 1.0)) {
        input_error e(where + " is " + json_number(x) + ", outside the fixed-point range [-1, 1)");
        e.file = file;
        e.line = line;
        throw e;
    }
    const Q q = cxform::cast<Q>(x);
    if (x == 1.0)
        warnings += "warning: " + (file.empty() ? std::string() : file + ":" + std::to_string(line) + ": ") + where +
                    " is 1.0, saturated to the fixed-point maximum\n";
    t.c.push_back(std::to_string(static_cast<long long>(q.raw())));
    t.j.push_back(std::to_string(static_cast<long long>(q.raw())));
}

template <class T>
void push_float(table& t, T x) {
    t.c.push_back(hex_literal(x));
    t.j.push_back(json_number(x));
    t.d.push_back(short_decimal(x));
}

struct result {
    std::string cpp_expression;  // the transform, in C++ (double for fixed types)
    std::string eval_type;       // the type it is evaluated in
    std::vector<std::pair<std::string, std::string>> literals;
    table matrix;
    std::vector<table> mesh;     // positions, normals
    std::vector<std::string> position_inputs, normal_inputs;  // C++ spellings of the inputs
};

template <class T>
void check_finite(const cxform::vec<T, 3>& v, const std::string& file, std::size_t line, const char* what) {
    if (!cxform::is_finite(v)) {
        input_error e(std::string("the transformed ") + what + " is not finite (overflow)");
        e.file = file;
        e.line = line;
        throw e;
    }
}

template <class T>
cxform::vec<T, 3> parse_obj_vec(const std::array<std::string, 3>& xyz, const std::string& file, std::size_t line) {
    cxform::vec<T, 3> v{};
    for (std::size_t i = 0; i < 3; ++i) {
        try {
            v[i] = parse_number<T>(xyz[i], 0);
        } catch (input_error& e) {
            input_error f(e.what());
            f.file = file;
            f.line = line;
            throw f;
        }
    }
    return v;
}

// T: the evaluation type (float, double); Q: void for floating output, else the fixed type.
template <class T, class Q>
result compute(std::string_view expression, const mesh_input* mesh, std::string& warnings) {
    const evaluated<T> ev = evaluate<T>(expression);
    result r;
    r.cpp_expression = ev.cpp;
    r.eval_type = type_name<T>();
    r.literals = ev.literals;
    const auto h = ev.transform.dense();
    r.matrix.rows = 4;
    r.matrix.cols = 4;
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < 4; ++j) {
            if constexpr (std::is_void_v<Q>) {
                push_float(r.matrix, h[i][j]);
            } else {
                // The last column (0, 0, 0, 1) is the homogeneous structure, not data: its 1
                // saturating to the maximum is expected and not worth a warning.
                std::string ignored;
                push_fixed<Q>(r.matrix, h[i][j], "matrix entry [" + std::to_string(i) + "][" + std::to_string(j) + "]",
                              j == 3 ? ignored : warnings);
            }
        }
    if (!mesh) return r;
    const obj_data obj = parse_obj(mesh->text, mesh->file);
    table pos{"positions", obj.positions.size(), 3, {}, {}, {}};
    for (std::size_t k = 0; k < obj.positions.size(); ++k) {
        const auto p = parse_obj_vec<T>(obj.positions[k], mesh->file, obj.position_lines[k]);
        const auto q = cxform::transform_point(cxform::point<T, 3>(p), ev.transform);
        check_finite(q.coords, mesh->file, obj.position_lines[k], "position");
        r.position_inputs.push_back(std::string("cxform::point<") + type_name<T>() + ", 3>{" + hex_literal(p[0]) +
                                    ", " + hex_literal(p[1]) + ", " + hex_literal(p[2]) + "}");
        for (std::size_t i = 0; i < 3; ++i) {
            if constexpr (std::is_void_v<Q>) {
                push_float(pos, q[i]);
            } else {
                push_fixed<Q>(pos, q[i], std::string("the transformed position's ") + "xyz"[i], warnings, mesh->file,
                              obj.position_lines[k]);
            }
        }
    }
    r.mesh.push_back(std::move(pos));
    if (!obj.normals.empty()) {
        if (!(cxform::determinant(ev.transform.linear) != T(0))) {
            input_error e("the transform is singular (e.g. a projection): the mesh's normals have no image");
            e.file = mesh->file;
            e.line = obj.normal_lines[0];
            throw e;
        }
        const auto nm = cxform::normal_matrix(ev.transform);
        table nor{"normals", obj.normals.size(), 3, {}, {}, {}};
        for (std::size_t k = 0; k < obj.normals.size(); ++k) {
            const std::size_t line = obj.normal_lines[k];
            const auto n = parse_obj_vec<T>(obj.normals[k], mesh->file, line);
            const auto img = n * nm;
            if (!cxform::try_normalize(img)) {
                input_error e("the normal is zero or overflows after the transform");
                e.file = mesh->file;
                e.line = line;
                throw e;
            }
            const auto q = cxform::apply_normal_matrix(cxform::normal<T, 3>(n), nm);
            check_finite(q.coords, mesh->file, line, "normal");
            r.normal_inputs.push_back(std::string("cxform::normal<") + type_name<T>() + ", 3>{" + hex_literal(n[0]) +
                                      ", " + hex_literal(n[1]) + ", " + hex_literal(n[2]) + "}");
            for (std::size_t i = 0; i < 3; ++i) {
                if constexpr (std::is_void_v<Q>) {
                    push_float(nor, q[i]);
                } else {
                    push_fixed<Q>(nor, q[i], std::string("the transformed normal's ") + "xyz"[i], warnings, mesh->file,
                                  line);
                }
            }
        }
        r.mesh.push_back(std::move(nor));
    }
    return r;
}

std::string c_array(const std::string& type, const std::string& name, const table& t, const char* qual) {
    std::string o = std::string(qual) + type + " " + name + "[" + std::to_string(t.rows) + "][" + std::to_string(t.cols) + "]";
    if (t.rows == 0) return "/* " + name + ": no entries */\n";
    o += " = {\n";
    for (std::size_t i = 0; i < t.rows; ++i) {
        o += "    {";
        for (std::size_t j = 0; j < t.cols; ++j) {
            if (j) o += ", ";
            o += t.c[i * t.cols + j];
            if (!t.d.empty()) {
                // The value in decimal beside the exact hex literal, for the reader.
                o += " /* ";
                o += t.d[i * t.cols + j];
                o += " */";
            }
        }
        o += i + 1 < t.rows ? "},\n" : "}\n";
    }
    return o + "};\n";
}

std::string render(const options& opt, std::string_view expression, const result& r) {
    const bool fixed = opt.type == element_type::q15 || opt.type == element_type::q31;
    const std::string scalar_c = opt.type == element_type::f32   ? "float"
                                 : opt.type == element_type::f64 ? "double"
                                 : opt.type == element_type::q15 ? "int16_t"
                                                                 : "int32_t";
    const std::string type_word = opt.type == element_type::f32   ? "float"
                                  : opt.type == element_type::f64 ? "double"
                                  : opt.type == element_type::q15 ? "q15"
                                                                  : "q31";
    const std::string version = std::to_string(CXFORM_VERSION_MAJOR) + "." + std::to_string(CXFORM_VERSION_MINOR) +
                                "." + std::to_string(CXFORM_VERSION_PATCH);
    // The guard keeps the name's case, so the headers of -n demo and -n DEMO can be included together.
    const std::string guard = "CXFORM_BAKE_" + opt.name + "_H";
    std::string o;
    if (opt.format == output_format::json) {
        o += "{\n  \"generator\": \"cxform-bake " + version + "\",\n";
        o += "  \"expression\": \"" + json_escape(expression) + "\",\n";
        o += "  \"name\": \"" + opt.name + "\",\n  \"type\": \"" + type_word + "\",\n";
        if (fixed) o += std::string("  \"scale\": ") + (opt.type == element_type::q15 ? "32768" : "2147483648") + ",\n";
        o += "  \"convention\": \"row vectors (v' = v M); 4x4 homogeneous matrix, row-major, translation in the bottom row\",\n";
        auto json_table = [&](const std::string& key, const table& t, bool last) {
            o += "  \"" + key + "\": [";
            for (std::size_t i = 0; i < t.rows; ++i) {
                o += i ? ",\n    [" : "\n    [";
                for (std::size_t j = 0; j < t.cols; ++j) o += (j ? ", " : "") + t.j[i * t.cols + j];
                o += "]";
            }
            o += t.rows ? "\n  ]" : "]";
            o += last ? "\n" : ",\n";
        };
        json_table("matrix", r.matrix, r.mesh.empty());
        for (std::size_t k = 0; k < r.mesh.size(); ++k) json_table(r.mesh[k].name, r.mesh[k], k + 1 == r.mesh.size());
        return o + "}\n";
    }
    const std::string head = "/* Generated by cxform-bake " + version + ". Do not edit.\n * Expression: " +
                             comment_safe(expression) + "\n * Element type: " + type_word +
                             (fixed ? std::string(" (raw integers; value = raw / 2^") +
                                          (opt.type == element_type::q15 ? "15" : "31") + ")"
                                    : std::string(" (hex-float literals: exact bits)")) +
                             "\n * Convention: row vectors, v' = v M; 4x4 homogeneous matrix, row-major, translation\n"
                             " * in the bottom row. Mesh positions and normals are already transformed.\n */\n";
    if (opt.format == output_format::c) {
        o += head + "#ifndef " + guard + "\n#define " + guard + "\n\n";
        if (fixed) o += "#include <stdint.h>\n\n";
        o += c_array(scalar_c, opt.name, r.matrix, "static const ");
        for (const auto& t : r.mesh) {
            o += "\n#define " + upper(opt.name) + "_" + upper(t.name) + "_COUNT " + std::to_string(t.rows) + "\n";
            o += c_array(scalar_c, opt.name + "_" + t.name, t, "static const ");
        }
        return o + "\n#endif /* " + guard + " */\n";
    }
    // C++: constexpr cxform types, and (under CXFORM_BAKE_VERIFY) static_asserts that the same
    // expression evaluated by the compiler gives the same bits.
    const std::string elem = fixed ? "cxform::" + type_word : scalar_c;
    auto entry = [&](const std::string& lit) { return fixed ? elem + "::from_raw(" + lit + ")" : lit; };
    o += head + "#pragma once\n\n#include <array>\n\n#include <cxform/affine.hpp>\n";
    if (fixed) o += "#include <cxform/fixed.hpp>\n";
    if (!r.mesh.empty()) o += "#include <cxform/geometry.hpp>\n";
    o += "\n";
    auto vec_of = [&](std::size_t n, const std::string& a, const std::string& b, const std::string& c,
                      const std::string& d) {
        return "cxform::vec<" + elem + ", " + std::to_string(n) + ">{" + entry(a) + ", " + entry(b) + ", " + entry(c) +
               (n == 4 ? ", " + entry(d) : std::string()) + "}";
    };
    const auto& m = r.matrix.c;
    if (fixed) {
        o += "inline constexpr cxform::mat<" + elem + ", 4, 4> " + opt.name + "{{\n";
        for (std::size_t i = 0; i < 4; ++i)
            o += "    " + vec_of(4, m[i * 4], m[i * 4 + 1], m[i * 4 + 2], m[i * 4 + 3]) + (i < 3 ? ",\n" : "}};\n");
    } else {
        o += "inline constexpr cxform::affine<" + elem + ", 3> " + opt.name + "{\n    cxform::mat<" + elem + ", 3, 3>{{\n";
        for (std::size_t i = 0; i < 3; ++i)
            o += "        " + vec_of(3, m[i * 4], m[i * 4 + 1], m[i * 4 + 2], "") + (i < 2 ? ",\n" : "}},\n");
        o += "    " + vec_of(3, m[12], m[13], m[14], "") + "};\n";
    }
    for (const auto& t : r.mesh) {
        const std::string kind = fixed ? "cxform::vec<" + elem + ", 3>"
                                       : (t.name == "positions" ? "cxform::point<" : "cxform::normal<") + elem + ", 3>";
        o += "\ninline constexpr std::array<" + kind + ", " + std::to_string(t.rows) + "> " + opt.name + "_" + t.name + "{{";
        for (std::size_t i = 0; i < t.rows; ++i) {
            o += i ? ",\n    " : "\n    ";
            o += kind + "{" + entry(t.c[i * 3]) + ", " + entry(t.c[i * 3 + 1]) + ", " + entry(t.c[i * 3 + 2]) + "}";
        }
        o += "}};\n";
    }
    o += "\n#ifdef CXFORM_BAKE_VERIFY\n// The compiler's own evaluation of the same expression, compared bit for bit.\n";
    o += "#include <bit>\n#include <cxform/angle.hpp>\n#include <cxform/cast.hpp>\n#include <cxform/geometry.hpp>\n"
         "#include <cxform/projection.hpp>\n#include <cxform/reflection.hpp>\n#include <cxform/rotation.hpp>\n"
         "#include <cxform/scale.hpp>\n#include <cxform/shear.hpp>\n";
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
    if (fixed) {
        o += "static_assert(same_bits(" + baked + ", cxform::cast<" + elem + ">(transform.dense())));\n";
    } else {
        o += "static_assert(same_bits(" + baked + ", transform));\n";
    }
    if (!r.mesh.empty()) {
        for (std::size_t i = 0; i < r.position_inputs.size(); ++i) {
            const std::string img = "cxform::transform_point(" + r.position_inputs[i] + ", transform)";
            o += "static_assert(same_bits(" + baked + "_positions[" + std::to_string(i) + "], " +
                 (fixed ? "cxform::cast<" + elem + ">(" + img + ".coords)" : img) + "));\n";
        }
        if (!r.normal_inputs.empty()) {
            o += "inline constexpr auto normal_matrix = cxform::normal_matrix(transform);\n";
            for (std::size_t i = 0; i < r.normal_inputs.size(); ++i) {
                const std::string img = "cxform::apply_normal_matrix(" + r.normal_inputs[i] + ", normal_matrix)";
                o += "static_assert(same_bits(" + baked + "_normals[" + std::to_string(i) + "], " +
                     (fixed ? "cxform::cast<" + elem + ">(" + img + ".coords)" : img) + "));\n";
            }
        }
    }
    o += "}  // namespace " + ns + "\n#endif  // CXFORM_BAKE_VERIFY\n";
    return o;
}

}  // namespace

std::string bake(const options& opt, std::string_view expression, const mesh_input* mesh, std::string& warnings) {
    result r;
    switch (opt.type) {
        case element_type::f32: r = compute<float, void>(expression, mesh, warnings); break;
        case element_type::f64: r = compute<double, void>(expression, mesh, warnings); break;
        case element_type::q15: r = compute<double, cxform::q15>(expression, mesh, warnings); break;
        case element_type::q31: r = compute<double, cxform::q31>(expression, mesh, warnings); break;
    }
    return render(opt, expression, r);
}

}  // namespace cxform_bake
