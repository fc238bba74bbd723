// cxform-bake — evaluation of a parsed expression with cxform's own constexpr functions, run at
// run time in element type T (float or double), so the result has the bits the compiler bakes
// for the equivalent C++ expression (which evaluate() also spells out, for verification).
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

// A violated cxform precondition inside the tool is a bug in the tool (every input is checked
// before it reaches the library): it aborts loudly, so the fuzzer reports it.
#ifdef CXFORM_VERSION
#  error "evaluate.hpp must be included before any cxform header (it sets CXFORM_ASSERT_HANDLER)"
#endif
namespace cxform_bake {
[[noreturn]] void precondition_failed(const char* name) noexcept;
}
#define CXFORM_ASSERT_HANDLER(message) ::cxform_bake::precondition_failed(message)

#include <cxform/affine.hpp>
#include <cxform/angle.hpp>
#include <cxform/classify.hpp>
#include <cxform/projection.hpp>
#include <cxform/reflection.hpp>
#include <cxform/rotation.hpp>
#include <cxform/scale.hpp>
#include <cxform/shear.hpp>

#include "expression.hpp"

namespace cxform_bake {

/// A C/C++ literal with exactly the value x: a hex float (`0x1.8p+1`, float with suffix f), so
/// the bits survive any compiler.
template <class T>
std::string hex_literal(T x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%a", static_cast<double>(x));
    std::string s = buf;
    if constexpr (std::is_same_v<T, float>) s += 'f';
    return s;
}

/// The shortest decimal text that reads back (strtof / strtod) as exactly x: for comments beside
/// hex literals, so a person can read the value (`0x1.bb67aep-1f /* 0.8660254 */`).
template <class T>
std::string short_decimal(T x) {
    char buf[64];
    // At least the integer digits, so 10 reads "10", not "1e+01".
    const int max_p = std::is_same_v<T, float> ? 9 : 17;
    int start = 1;
    for (double a = std::fabs(static_cast<double>(x)); a >= 10 && start < max_p; a /= 10) ++start;
    for (int p = start; p <= max_p; ++p) {
        std::snprintf(buf, sizeof buf, "%.*g", p, static_cast<double>(x));
        const T back = std::is_same_v<T, float> ? static_cast<T>(std::strtof(buf, nullptr))
                                                : static_cast<T>(std::strtod(buf, nullptr));
        if (std::memcmp(&back, &x, sizeof x) == 0) break;
    }
    return buf;
}

/// The C++ spelling of the element type.
template <class T>
constexpr const char* type_name() noexcept {
    return std::is_same_v<T, float> ? "float" : "double";
}

/// True when [first, last) is a decimal number: digits, an optional fraction, an optional
/// exponent, one optional leading sign (no hex, inf, nan, spaces).
inline bool is_decimal_syntax(const char* first, const char* last) noexcept {
    const char* p = first;
    if (p != last && (*p == '+' || *p == '-')) ++p;
    bool digits = false;
    while (p != last && *p >= '0' && *p <= '9') ++p, digits = true;
    if (p != last && *p == '.') {
        ++p;
        while (p != last && *p >= '0' && *p <= '9') ++p, digits = true;
    }
    if (!digits) return false;
    if (p != last && (*p == 'e' || *p == 'E')) {
        ++p;
        if (p != last && (*p == '+' || *p == '-')) ++p;
        if (p == last || !(*p >= '0' && *p <= '9')) return false;
        while (p != last && *p >= '0' && *p <= '9') ++p;
    }
    return p == last;
}

/// What reading a decimal number gave.
enum class read_status { ok, huge, malformed };

/// Reads the decimal number [first, last) into x, correctly rounded to T (as a C++ compiler reads
/// the literal). A result that underflows to a subnormal or zero is ok (and rounded correctly);
/// one that overflows is `huge`. No sign is accepted here: the caller strips one '+'.
template <class T>
read_status read_decimal(const char* first, const char* last, T& x) {
#if defined(__cpp_lib_to_chars) && !defined(CXFORM_BAKE_NO_FROM_CHARS)
    const auto r = std::from_chars(first, last, x);
    if (r.ec == std::errc() && r.ptr == last) return std::isfinite(x) ? read_status::ok : read_status::malformed;  // inf, nan
    if (r.ec != std::errc::result_out_of_range) return read_status::malformed;
    // from_chars reports an underflow to a subnormal or zero as out of range too: read tiny values
    // with strtof/strtod (correctly rounded, like the compiler) below, reject the huge ones.
#endif
    // libc++ 14 (and other libraries without floating-point from_chars): strtof/strtod, correctly
    // rounded on glibc and musl, read under the "C" locale (the tool never calls setlocale), and
    // only after the syntax check, so strtod's extras (hex, inf, nan, spaces) never apply; the end
    // pointer must reach the end of the field.
    if (!is_decimal_syntax(first, last) || last - first >= 512) return read_status::malformed;
    char buf[512];
    const auto n = static_cast<std::size_t>(last - first);
    std::memcpy(buf, first, n);
    buf[n] = '\0';
    char* end = nullptr;
    const T t = std::is_same_v<T, float> ? static_cast<T>(std::strtof(buf, &end)) : static_cast<T>(std::strtod(buf, &end));
    if (end != buf + n) return read_status::malformed;
    if (!std::isfinite(t)) return read_status::huge;  // HUGE_VAL on overflow
    x = t;
    return read_status::ok;
}

/// Parses a decimal number the way a C++ compiler reads the literal (correctly rounded to T).
/// Rejects what would not give a finite T.
/// One leading '+' is accepted (OBJ writes `v +1 2 3`); the whole text must be the number.
template <class T>
T parse_number(std::string_view text, std::size_t column) {
    // A second sign after the '+' ("+-1") stays malformed.
    const std::size_t skip = text.size() > 1 && text[0] == '+' && text[1] != '+' && text[1] != '-' ? 1 : 0;
    T x{};
    switch (read_decimal(text.data() + skip, text.data() + text.size(), x)) {
        case read_status::ok: return x;
        case read_status::huge:
            throw input_error("number " + std::string(text) + " is out of range for " + type_name<T>(), column);
        case read_status::malformed: break;
    }
    throw input_error("malformed number '" + std::string(text) + "'", column);
}

/// The evaluated value of a (sub)expression.
template <class T>
struct value {
    enum class kind { number, angle, vector, transform };
    kind k = kind::number;
    T num{};
    std::string unit;  // angle: deg, rad or turn (num is in that unit)
    cxform::vec<T, 3> v{};
    cxform::affine<T, 3> a{};
    std::string cpp;  // the C++ expression with the same value
    std::size_t column = 0;
};

/// The result: the affine transform and the C++ expression that computes the same bits, and
/// each number literal as written with the exact value the tool read (hex), so a generated
/// header can check that the compiler reads the decimal literal the same way.
template <class T>
struct evaluated {
    cxform::affine<T, 3> transform;
    std::string cpp;
    std::vector<std::pair<std::string, std::string>> literals;  // (C++ decimal literal, hex)
};

/// `text` (a number as the expression spells it) as a C++ floating literal of type T.
template <class T>
std::string decimal_literal(const std::string& text) {
    std::string s = text;
    if (s.find_first_of(".eE") == std::string::npos) s += ".0";
    if constexpr (std::is_same_v<T, float>) s += 'f';
    return s;
}

template <class T>
class evaluator {
public:
    explicit evaluator(std::string_view expression) : expr_(expression) {}

    evaluated<T> run(const node& root) {
        value<T> r = eval(root);
        if (r.k != value<T>::kind::transform)
            throw input_error("the expression is " + kind_name(r.k) + ", not a transform", r.column);
        return {r.a, r.cpp, std::move(literals_)};
    }

private:
    using val = value<T>;
    using kind = typename val::kind;

    static std::string kind_name(kind k) {
        switch (k) {
            case kind::number: return "a number";
            case kind::angle: return "an angle";
            case kind::vector: return "a vector";
            default: return "a transform";
        }
    }

    static std::string num_text(T x) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(x));
        return buf;
    }
    static std::string vec_text(const cxform::vec<T, 3>& v) {
        // Appended to one string: `"(" + std::string(...)` inlined at -O3 trips GCC 12's false
        // -Wrestrict inside std::string (GCC PR 105651).
        std::string s = "(";
        for (std::size_t i = 0; i < 3; ++i) {
            s += num_text(v[i]);
            s += i < 2 ? ", " : ")";
        }
        return s;
    }
    std::string source(const node& n) const {
        // The text of a call node, for suggestions: from its column to its matching ')'.
        std::size_t depth = 0, i = n.column;
        for (; i < expr_.size(); ++i) {
            if (expr_[i] == '(') ++depth;
            if (expr_[i] == ')' && --depth == 0) break;
        }
        return std::string(expr_.substr(n.column, i + 1 - n.column));
    }
    std::string vec_cpp(const cxform::vec<T, 3>& v) const {
        return std::string("cxform::vec<") + type_name<T>() + ", 3>{" + hex_literal(v[0]) + ", " +
               hex_literal(v[1]) + ", " + hex_literal(v[2]) + "}";
    }

    static void check_finite_transform(const val& r, const node& n) {
        for (const auto& row : r.a.linear.rows)
            if (!cxform::is_finite(row)) throw input_error("overflow: the result is not finite", n.column);
        if (!cxform::is_finite(r.a.translation))
            throw input_error("overflow: the result is not finite", n.column);
    }

    val make_transform(const node& n, const cxform::affine<T, 3>& a, std::string cpp) {
        val r;
        r.k = kind::transform;
        r.a = a;
        r.cpp = std::move(cpp);
        r.column = n.column;
        check_finite_transform(r, n);
        return r;
    }

    const val& expect(const val& x, kind k, const node& call, const char* what) {
        if (x.k != k) {
            std::string msg = call.text + ": " + what + " must be " + kind_name(k) + ", not " + kind_name(x.k);
            if (k == kind::angle && x.k == kind::number)
                msg += " (give a unit: 30deg, 0.5rad, 0.25turn, or degrees(30))";
            if (k == kind::vector && x.k == kind::number) msg += " (write axis(x, y, z))";
            throw input_error(msg, x.column);
        }
        return x;
    }

    std::string angle_cpp(const val& x) const {
        const std::string f = x.unit == "deg" ? "degrees" : x.unit == "rad" ? "radians" : "turns";
        return "cxform::" + f + "(" + hex_literal(x.num) + ")";
    }
    cxform::angle<T> angle_of(const val& x) const {
        if (x.unit == "deg") return cxform::degrees(x.num);
        if (x.unit == "rad") return cxform::radians(x.num);
        return cxform::turns(x.num);
    }

    void arity(const node& n, const std::vector<val>& args, std::size_t count, const char* usage) {
        if (args.size() != count)
            throw input_error(n.text + " takes " + std::to_string(count) + " argument" +
                                  (count == 1 ? "" : "s") + ": " + usage,
                              n.column);
    }

    const cxform::vec<T, 3>& unit_axis(const node& call, const val& x, const char* what) {
        expect(x, kind::vector, call, what);
        if (!cxform::is_unit_length(x.v)) {
            const std::size_t idx = [&] {
                for (std::size_t i = 0; i < call.children.size(); ++i)
                    if (call.children[i]->column == x.column) return i;
                return std::size_t(0);
            }();
            const std::string arg = call.children.empty() ? "..." : source(*call.children[idx]);
            throw input_error(call.text + ": the " + what + " " + vec_text(x.v) +
                                  " is not unit length (|n| = " + num_text(cxform::length(x.v)) +
                                  "); write normalize(" + arg + ")",
                              x.column);
        }
        return x.v;
    }

    val eval(const node& n) {
        switch (n.k) {
            case node::kind::number: {
                val r;
                r.column = n.column;
                r.num = parse_number<T>(n.text, n.column);
                if (literals_.size() < 256) literals_.emplace_back(decimal_literal<T>(n.text), hex_literal(r.num));
                r.unit = n.unit;
                r.k = n.unit.empty() ? kind::number : kind::angle;
                return r;
            }
            case node::kind::negate: {
                val r = eval(*n.children[0]);
                if (r.k != kind::number && r.k != kind::angle)
                    throw input_error("'-' applies to numbers and angles only", n.column);
                r.num = -r.num;
                r.column = n.column;
                return r;
            }
            case node::kind::product: {
                val acc = eval(*n.children[0]);
                if (acc.k != kind::transform)
                    throw input_error("'*' composes transforms; this is " + kind_name(acc.k), acc.column);
                for (std::size_t i = 1; i < n.children.size(); ++i) {
                    const val rhs = eval(*n.children[i]);
                    if (rhs.k != kind::transform)
                        throw input_error("'*' composes transforms; this is " + kind_name(rhs.k), rhs.column);
                    acc = make_transform(n, acc.a * rhs.a, "(" + acc.cpp + " * " + rhs.cpp + ")");
                }
                acc.column = n.column;
                return acc;
            }
            case node::kind::call: return call(n);
        }
        throw input_error("internal: unknown node", n.column);
    }

    val call(const node& n) {
        std::vector<val> args;
        args.reserve(n.children.size());
        for (const auto& c : n.children) args.push_back(eval(*c));
        const std::string& f = n.text;
        const std::string T_ = type_name<T>();

        if (f == "axis" || f == "vec") {
            arity(n, args, 3, "axis(x, y, z)");
            val r;
            r.k = kind::vector;
            r.column = n.column;
            for (std::size_t i = 0; i < 3; ++i) r.v[i] = expect(args[i], kind::number, n, "each component").num;
            r.cpp = vec_cpp(r.v);
            return r;
        }
        if (f == "normalize") {
            arity(n, args, 1, "normalize(axis(x, y, z))");
            const auto& x = expect(args[0], kind::vector, n, "the argument");
            const auto u = cxform::try_normalize(x.v);
            if (!u) throw input_error("normalize: the vector " + vec_text(x.v) + " has no direction (it is zero, or its length under/overflows in " + type_name<T>() + ")", x.column);
            val r = x;
            r.v = *u;
            r.column = n.column;
            r.cpp = "cxform::normalize(" + x.cpp + ")";
            return r;
        }
        if (f == "degrees" || f == "radians" || f == "turns") {
            arity(n, args, 1, (f + "(x)").c_str());
            val r = expect(args[0], kind::number, n, "the argument");
            r.k = kind::angle;
            r.unit = f == "degrees" ? "deg" : f == "radians" ? "rad" : "turn";
            r.column = n.column;
            return r;
        }
        if (f == "identity") {
            arity(n, args, 0, "identity()");
            return make_transform(n, cxform::affine_identity<T, 3>(),
                                  "cxform::affine_identity<" + T_ + ", 3>()");
        }
        if (f == "rotation") {
            if (args.size() == 1) throw input_error("rotation(angle) is the 2D rotation; cxform-bake bakes 3D transforms: use rotation_z(angle) or rotation(axis, angle)", n.column);
            arity(n, args, 2, "rotation(axis(x, y, z), angle)");
            const auto& ax = unit_axis(n, args[0], "axis");
            const auto& an = expect(args[1], kind::angle, n, "the angle");
            return make_transform(n, cxform::to_affine(cxform::rotation(ax, angle_of(an))),
                                  "cxform::to_affine(cxform::rotation(" + vec_cpp(ax) + ", " + angle_cpp(an) + "))");
        }
        if (f == "rotation_x" || f == "rotation_y" || f == "rotation_z") {
            arity(n, args, 1, (f + "(angle)").c_str());
            const auto& an = expect(args[0], kind::angle, n, "the angle");
            const auto th = angle_of(an);
            const auto a = f == "rotation_x" ? cxform::to_affine(cxform::rotation_x(th))
                           : f == "rotation_y" ? cxform::to_affine(cxform::rotation_y(th))
                                               : cxform::to_affine(cxform::rotation_z(th));
            return make_transform(n, a, "cxform::to_affine(cxform::" + f + "(" + angle_cpp(an) + "))");
        }
        if (f == "scale") {
            if (args.size() == 1) {
                const T k = expect(args[0], kind::number, n, "the factor").num;
                return make_transform(n, cxform::to_affine(cxform::uniform_scale<3>(k)),
                                      "cxform::to_affine(cxform::uniform_scale<3>(" + hex_literal(k) + "))");
            }
            if (args.size() == 2) {
                const auto& ax = unit_axis(n, args[0], "axis");
                const T k = expect(args[1], kind::number, n, "the factor").num;
                return make_transform(n, cxform::to_affine(cxform::scale(ax, k)),
                                      "cxform::to_affine(cxform::scale(" + vec_cpp(ax) + ", " + hex_literal(k) + "))");
            }
            arity(n, args, 3, "scale(kx, ky, kz), scale(k) or scale(axis(x, y, z), k)");
            T k[3];
            for (std::size_t i = 0; i < 3; ++i) k[i] = expect(args[i], kind::number, n, "each factor").num;
            return make_transform(n, cxform::to_affine(cxform::scale(k[0], k[1], k[2])),
                                  "cxform::to_affine(cxform::scale(" + hex_literal(k[0]) + ", " +
                                      hex_literal(k[1]) + ", " + hex_literal(k[2]) + "))");
        }
        if (f == "projection" || f == "reflection") {
            arity(n, args, 1, (f + "(normal)").c_str());
            const auto& nn = unit_axis(n, args[0], "normal");
            const auto m = f == "projection" ? cxform::projection(nn) : cxform::reflection(nn);
            return make_transform(n, cxform::to_affine(m), "cxform::to_affine(cxform::" + f + "(" + vec_cpp(nn) + "))");
        }
        if (f == "projection_xy" || f == "projection_xz" || f == "projection_yz" ||
            f == "reflection_xy" || f == "reflection_xz" || f == "reflection_yz") {
            arity(n, args, 0, (f + "()").c_str());
            cxform::affine<T, 3> a{};
            if (f == "projection_xy") a = cxform::to_affine(cxform::projection_xy<T>());
            if (f == "projection_xz") a = cxform::to_affine(cxform::projection_xz<T>());
            if (f == "projection_yz") a = cxform::to_affine(cxform::projection_yz<T>());
            if (f == "reflection_xy") a = cxform::to_affine(cxform::reflection_xy<T>());
            if (f == "reflection_xz") a = cxform::to_affine(cxform::reflection_xz<T>());
            if (f == "reflection_yz") a = cxform::to_affine(cxform::reflection_yz<T>());
            return make_transform(n, a, "cxform::to_affine(cxform::" + f + "<" + T_ + ">())");
        }
        if (f == "shear_xy" || f == "shear_xz" || f == "shear_yz") {
            arity(n, args, 2, (f + "(s, t)").c_str());
            const T s = expect(args[0], kind::number, n, "s").num;
            const T t = expect(args[1], kind::number, n, "t").num;
            const auto a = f == "shear_xy" ? cxform::to_affine(cxform::shear_xy(s, t))
                           : f == "shear_xz" ? cxform::to_affine(cxform::shear_xz(s, t))
                                             : cxform::to_affine(cxform::shear_yz(s, t));
            return make_transform(n, a, "cxform::to_affine(cxform::" + f + "(" + hex_literal(s) + ", " + hex_literal(t) + "))");
        }
        if (f == "translation") {
            cxform::vec<T, 3> t{};
            if (args.size() == 1) {
                t = expect(args[0], kind::vector, n, "the offset").v;
            } else {
                arity(n, args, 3, "translation(x, y, z) or translation(axis(x, y, z))");
                for (std::size_t i = 0; i < 3; ++i) t[i] = expect(args[i], kind::number, n, "each offset").num;
            }
            return make_transform(n, cxform::translation(t), "cxform::translation(" + vec_cpp(t) + ")");
        }
        if (f == "inverse" || f == "rigid_inverse") {
            arity(n, args, 1, (f + "(transform)").c_str());
            const auto& x = expect(args[0], kind::transform, n, "the argument");
            if (f == "rigid_inverse") {
                if (!cxform::is_rigid(x.a))
                    throw input_error("rigid_inverse: the transform is not rigid (its linear part is not orthonormal); use inverse(...)", x.column);
                return make_transform(n, cxform::rigid_inverse(x.a), "cxform::rigid_inverse(" + x.cpp + ")");
            }
            const auto inv = cxform::try_inverse(x.a);
            if (!inv) throw input_error("inverse: the transform is singular (a projection has no inverse)", x.column);
            return make_transform(n, *inv, "cxform::inverse(" + x.cpp + ")");
        }
        if (f == "nan" || f == "NaN" || f == "inf" || f == "infinity")
            throw input_error("'" + f + "' is not allowed: every value must be a finite number", n.column);
        throw input_error("unknown function '" + f + "'" + suggestion(f) + " (see cxform-bake --help for the list)",
                          n.column);
    }

    // "; did you mean 'translation'?" for a misspelt or other-library name, or "".
    static std::string suggestion(const std::string& f) {
        static constexpr std::pair<std::string_view, std::string_view> aliases[] = {
            {"translate", "translation"}, {"move", "translation"},     {"rotate", "rotation"},
            {"rotate_x", "rotation_x"},   {"rotate_y", "rotation_y"}, {"rotate_z", "rotation_z"},
            {"rotx", "rotation_x"},       {"roty", "rotation_y"},     {"rotz", "rotation_z"},
            {"scaling", "scale"},         {"reflect", "reflection"},  {"mirror", "reflection"},
            {"project", "projection"},    {"invert", "inverse"},      {"inv", "inverse"},
            {"normalise", "normalize"},   {"vector", "axis"},         {"vec3", "axis"},
            {"deg", "degrees"},           {"rad", "radians"},         {"id", "identity"}};
        for (const auto& [from, to] : aliases)
            if (f == from) return "; did you mean " + std::string(to) + "?";
        static constexpr std::string_view known[] = {
            "axis", "vec", "normalize", "degrees", "radians", "turns", "identity", "rotation", "rotation_x",
            "rotation_y", "rotation_z", "scale", "projection", "reflection", "projection_xy", "projection_xz",
            "projection_yz", "reflection_xy", "reflection_xz", "reflection_yz", "shear_xy", "shear_xz", "shear_yz",
            "translation", "inverse", "rigid_inverse"};
        // The closest known name within edit distance 2 (case-insensitive), if there is one.
        std::string_view best;
        std::size_t best_d = 3;
        for (const auto k : known) {
            std::vector<std::size_t> row(k.size() + 1);
            for (std::size_t j = 0; j <= k.size(); ++j) row[j] = j;
            for (std::size_t i = 1; i <= f.size(); ++i) {
                std::size_t diag = row[0];
                row[0] = i;
                for (std::size_t j = 1; j <= k.size(); ++j) {
                    const std::size_t up = row[j];
                    const char a = static_cast<char>(std::tolower(static_cast<unsigned char>(f[i - 1])));
                    row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a == k[j - 1] ? 0u : 1u)});
                    diag = up;
                }
            }
            if (row[k.size()] < best_d) {
                best_d = row[k.size()];
                best = k;
            }
        }
        return best.empty() ? std::string() : "; did you mean " + std::string(best) + "?";
    }

    std::string_view expr_;
    std::vector<std::pair<std::string, std::string>> literals_;
};

/// Parses and evaluates `expression` in element type T.
template <class T>
evaluated<T> evaluate(std::string_view expression) {
    const auto tree = parse(expression);
    return evaluator<T>(expression).run(*tree);
}

}  // namespace cxform_bake
