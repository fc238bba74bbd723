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
#include <cxform/euler.hpp>
#include <cxform/perspective.hpp>
#include <cxform/projection.hpp>
#include <cxform/quat.hpp>
#include <cxform/reflection.hpp>
#include <cxform/rotation.hpp>
#include <cxform/scale.hpp>
#include <cxform/shear.hpp>
#include <cxform/view.hpp>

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
    enum class kind { number, angle, vector, quaternion, convention, transform };
    kind k = kind::number;
    T num{};
    std::string unit;  // angle: deg, rad or turn (num is in that unit)
    cxform::vec<T, 3> v{};
    cxform::quat<T> q{T(1), T(0), T(0), T(0)};  // quaternion (not necessarily unit)
    cxform::clip_convention conv{};            // convention
    cxform::affine<T, 3> a{};                  // transform, unless projective
    bool projective = false;                   // transform: a general 4x4 (a perspective) in h
    cxform::mat<T, 4, 4> h{};
    std::size_t projective_column = 0;  // projective: where the (first) perspective is
    std::string cpp;  // the C++ expression with the same value
    std::string src;  // quaternion: its text in the expression (for hints)
    std::size_t column = 0;
};

/// The result: the affine transform and the C++ expression that computes the same bits, and
/// each number literal as written with the exact value the tool read (hex), so a generated
/// header can check that the compiler reads the decimal literal the same way.
/// A perspective makes the value a general 4x4 (`projective`): then `matrix` holds it, `cpp` is a
/// cxform::mat<T, 4, 4> expression and `transform` is unused; otherwise matrix == transform.dense().
/// `headers`: the cxform headers (beyond the chapter-5 ones) the C++ expression needs.
template <class T>
struct evaluated {
    cxform::affine<T, 3> transform;
    std::string cpp;
    std::vector<std::pair<std::string, std::string>> literals;  // (C++ decimal literal, hex)
    bool projective = false;
    cxform::mat<T, 4, 4> matrix{};
    std::size_t projective_column = 0;
    std::vector<std::string> headers;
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
        if (r.k == value<T>::kind::quaternion) r = as_transform(r);
        if (r.k != value<T>::kind::transform)
            throw input_error("the expression is " + kind_name(r.k) + ", not a transform", r.column);
        evaluated<T> e;
        e.transform = r.a;
        e.cpp = r.cpp;
        e.literals = std::move(literals_);
        e.projective = r.projective;
        e.matrix = r.projective ? r.h : r.a.dense();
        e.projective_column = r.projective_column;
        e.headers = std::move(headers_);
        return e;
    }

private:
    using val = value<T>;
    using kind = typename val::kind;

    static std::string kind_name(kind k) {
        switch (k) {
            case kind::number: return "a number";
            case kind::angle: return "an angle";
            case kind::vector: return "a vector";
            case kind::quaternion: return "a quaternion";
            case kind::convention: return "a clip convention";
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
        if (r.projective) {
            for (const auto& row : r.h.rows)
                if (!cxform::is_finite(row)) throw input_error("overflow: the result is not finite", n.column);
            return;
        }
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

    /// A general 4x4 (a perspective, or a product with one).
    val make_projective(const node& n, const cxform::mat<T, 4, 4>& h, std::string cpp, std::size_t where) {
        val r;
        r.k = kind::transform;
        r.projective = true;
        r.h = h;
        r.projective_column = where;
        r.cpp = std::move(cpp);
        r.column = n.column;
        check_finite_transform(r, n);
        return r;
    }

    void need(const char* header) {
        if (std::find(headers_.begin(), headers_.end(), header) == headers_.end()) headers_.emplace_back(header);
    }

    std::string quat_text(const cxform::quat<T>& q) const {
        std::string s = "(";
        s += num_text(q.w) + ", " + num_text(q.x) + ", " + num_text(q.y) + ", " + num_text(q.z) + ")";
        return s;
    }

    /// A quaternion must be unit where it is a rotation (as a transform, an argument of slerp):
    /// the library's is_unit (|q|² within 16 ε of 1), else the hint normalize(...).
    const cxform::quat<T>& unit_quat(const val& x, const std::string& where) const {
        if (!cxform::is_unit(x.q))
            throw input_error(where + "the quaternion " + quat_text(x.q) + " is not unit (|q| = " +
                                  num_text(cxform::magnitude(x.q)) + "), so it is not a rotation; write normalize(" +
                                  x.src + ")",
                              x.column);
        return x.q;
    }

    /// A unit quaternion as the affine transform of its rotation matrix: to_affine(q).
    val as_transform(const val& x) {
        unit_quat(x, x.src.rfind("quat", 0) == 0 ? "quat: " : "");
        val r;
        r.k = kind::transform;
        r.a = cxform::to_affine(x.q);
        r.cpp = "cxform::to_affine(" + x.cpp + ")";
        r.column = x.column;
        return r;
    }

    /// x as a transform: a transform as it is, a quaternion as its rotation; else the error.
    val transform_arg(const val& x, const node& call, const char* what) {
        if (x.k == kind::quaternion) return as_transform(x);
        expect(x, kind::transform, call, what);
        return x;
    }

    static cxform::mat<T, 4, 4> dense4(const val& x) { return x.projective ? x.h : cxform::dense(x.a); }
    static std::string dense4_cpp(const val& x) { return "cxform::dense(" + x.cpp + ")"; }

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
                if (acc.k == kind::quaternion) acc = as_transform(acc);
                if (acc.k != kind::transform)
                    throw input_error("'*' composes transforms; this is " + kind_name(acc.k), acc.column);
                for (std::size_t i = 1; i < n.children.size(); ++i) {
                    val rhs = eval(*n.children[i]);
                    if (rhs.k == kind::quaternion) rhs = as_transform(rhs);
                    if (rhs.k != kind::transform)
                        throw input_error("'*' composes transforms; this is " + kind_name(rhs.k), rhs.column);
                    if (acc.projective || rhs.projective) {
                        // A perspective in the product: the 4x4 homogeneous product of the dense forms.
                        const std::size_t where = acc.projective ? acc.projective_column : rhs.projective_column;
                        acc = make_projective(n, dense4(acc) * dense4(rhs),
                                              "(" + dense4_cpp(acc) + " * " + dense4_cpp(rhs) + ")", where);
                    } else {
                        acc = make_transform(n, acc.a * rhs.a, "(" + acc.cpp + " * " + rhs.cpp + ")");
                    }
                }
                acc.column = n.column;
                return acc;
            }
            case node::kind::call: return call(n);
            case node::kind::name: return constant(n);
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
        if (f == "normalize" && args.size() == 1 && args[0].k == kind::quaternion) {
            const auto& x = args[0];
            if (!cxform::try_normalize(x.q))
                throw input_error("normalize: the quaternion " + quat_text(x.q) + " is zero (or its magnitude under/overflows in " + type_name<T>() + ")", x.column);
            val r = x;
            r.q = cxform::normalize(x.q);
            r.column = n.column;
            r.src = source(n);
            r.cpp = "cxform::normalize(" + x.cpp + ")";
            return r;
        }
        if (f == "normalize") {
            arity(n, args, 1, "normalize(axis(x, y, z)) or normalize(quat(w, x, y, z))");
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
            const val x = transform_arg(args[0], n, "the argument");
            if (x.projective) {
                if (f == "rigid_inverse")
                    throw input_error("rigid_inverse: a perspective transform is not rigid; use inverse(...)", x.column);
                // The library's inverse(mat) (classical adjoint over the determinant), guarded
                // by its own determinant so the precondition (matrix_is_singular) never fires.
                const T det = cxform::determinant(x.h);
                if (!(det != T(0)) || !cxform::is_finite(det) || !cxform::try_inverse(x.h))
                    throw input_error("inverse: the 4x4 matrix is singular (matrix_is_singular): it has no inverse", x.column);
                return make_projective(n, cxform::inverse(x.h), "cxform::inverse(" + x.cpp + ")", x.projective_column);
            }
            if (f == "rigid_inverse") {
                if (!cxform::is_rigid(x.a))
                    throw input_error("rigid_inverse: the transform is not rigid (its linear part is not orthonormal); use inverse(...)", x.column);
                return make_transform(n, cxform::rigid_inverse(x.a), "cxform::rigid_inverse(" + x.cpp + ")");
            }
            const auto inv = cxform::try_inverse(x.a);
            if (!inv) throw input_error("inverse: the transform is singular (a projection has no inverse)", x.column);
            return make_transform(n, *inv, "cxform::inverse(" + x.cpp + ")");
        }
        if (f == "quat") {
            arity(n, args, 4, "quat(w, x, y, z)");
            T c[4];
            for (std::size_t i = 0; i < 4; ++i) c[i] = expect(args[i], kind::number, n, "each component").num;
            val r;
            r.k = kind::quaternion;
            r.column = n.column;
            r.q = cxform::quat<T>{c[0], c[1], c[2], c[3]};
            r.src = source(n);
            r.cpp = "cxform::quat<" + T_ + ">{" + hex_literal(c[0]) + ", " + hex_literal(c[1]) + ", " +
                    hex_literal(c[2]) + ", " + hex_literal(c[3]) + "}";
            need("quat");
            return r;
        }
        if (f == "slerp") {
            arity(n, args, 3, "slerp(quat(...), quat(...), t)");
            const auto& a = unit_quat(expect(args[0], kind::quaternion, n, "the first argument"), "slerp: ");
            const auto& b = unit_quat(expect(args[1], kind::quaternion, n, "the second argument"), "slerp: ");
            const T t = expect(args[2], kind::number, n, "t").num;
            val r;
            r.k = kind::quaternion;
            r.column = n.column;
            r.q = cxform::slerp(a, b, t);
            r.src = source(n);
            r.cpp = "cxform::slerp(" + args[0].cpp + ", " + args[1].cpp + ", " + hex_literal(t) + ")";
            return r;
        }
        if (f == "heading_pitch_bank" || f == "upright_to_object") {
            arity(n, args, 3, (f + "(heading, pitch, bank)").c_str());
            const auto& h = expect(args[0], kind::angle, n, "the heading");
            const auto& p = expect(args[1], kind::angle, n, "the pitch");
            const auto& b = expect(args[2], kind::angle, n, "the bank");
            const cxform::heading_pitch_bank<T> e{angle_of(h), angle_of(p), angle_of(b)};
            const std::string e_cpp = "cxform::heading_pitch_bank<" + T_ + ">{" + angle_cpp(h) + ", " + angle_cpp(p) +
                                      ", " + angle_cpp(b) + "}";
            need("euler");
            if (f == "upright_to_object")
                return make_transform(n, cxform::to_affine(cxform::upright_to_object(e)),
                                      "cxform::to_affine(cxform::upright_to_object(" + e_cpp + "))");
            return make_transform(n, cxform::to_affine(cxform::object_to_upright(e)),
                                  "cxform::to_affine(cxform::object_to_upright(" + e_cpp + "))");
        }
        if (f.rfind("euler_", 0) == 0) {
            for (const auto& o : euler_orders()) {
                if (f != o.tool_name) continue;
                arity(n, args, 3, (f + "(first, second, third)").c_str());
                const auto& a = expect(args[0], kind::angle, n, "the first angle");
                const auto& b = expect(args[1], kind::angle, n, "the second angle");
                const auto& c = expect(args[2], kind::angle, n, "the third angle");
                need("euler");
                return make_transform(n, o.make(angle_of(a), angle_of(b), angle_of(c)),
                                      "cxform::to_affine(cxform::euler_angles<" + T_ + ", cxform::" + o.order_name +
                                          ">{" + angle_cpp(a) + ", " + angle_cpp(b) + ", " + angle_cpp(c) + "})");
            }
        }
        if (f == "look_at_rh" || f == "look_at_lh") {
            arity(n, args, 3, (f + "(axis(eye), axis(target), axis(up))").c_str());
            const auto& eye = expect(args[0], kind::vector, n, "the eye");
            const auto& target = expect(args[1], kind::vector, n, "the target");
            const auto& up = expect(args[2], kind::vector, n, "the up vector");
            const bool lh = f == "look_at_lh";
            // The library's own test (detail::make_frame), so the tool refuses exactly what would
            // violate look_at's preconditions, with the precondition's name.
            const int why = cxform::detail::make_frame(eye.v, target.v, up.v,
                                                       lh ? cxform::handedness::left : cxform::handedness::right)
                                .error;
            if (why == 1)
                throw input_error(f + ": the eye " + vec_text(eye.v) + " and the target " + vec_text(target.v) +
                                      " are the same point, so there is no forward direction (look_at_eye_equals_target)",
                                  eye.column);
            if (why != 0)
                throw input_error(f + ": the up vector " + vec_text(up.v) +
                                      " is zero or parallel to the forward direction, so there is no right axis "
                                      "(look_at_up_parallel_to_forward)",
                                  up.column);
            need("view");
            const auto a = lh ? cxform::look_at_lh(eye.v, target.v, up.v) : cxform::look_at_rh(eye.v, target.v, up.v);
            return make_transform(n, a, "cxform::" + f + "(" + eye.cpp + ", " + target.cpp + ", " + up.cpp + ")");
        }
        if (f == "reversed") {
            arity(n, args, 1, "reversed(opengl), reversed(direct3d), reversed(vulkan) or reversed(metal)");
            val r = expect(args[0], kind::convention, n, "the argument");
            r.conv = cxform::reversed(r.conv);
            r.cpp = "cxform::reversed(" + r.cpp + ")";
            r.column = n.column;
            return r;
        }
        if (f == "perspective" || f == "perspective_infinite") {
            const bool inf = f == "perspective_infinite";
            const std::size_t base = inf ? 3 : 4;
            const char* usage = inf ? "perspective_infinite(fov_y, aspect, near[, convention])"
                                    : "perspective(fov_y, aspect, near, far[, convention])";
            if (args.size() != base && args.size() != base + 1)
                throw input_error(f + " takes " + std::to_string(base) + " or " + std::to_string(base + 1) +
                                      " arguments: " + usage,
                                  n.column);
            const auto& fov = expect(args[0], kind::angle, n, "the vertical field of view");
            const auto& aspect = expect(args[1], kind::number, n, "the aspect ratio");
            const auto& nr = expect(args[2], kind::number, n, "the near distance");
            const val* fr = inf ? nullptr : &expect(args[3], kind::number, n, "the far distance");
            cxform::clip_convention c = cxform::opengl;
            std::string c_cpp = "cxform::opengl";
            if (args.size() == base + 1) {
                const auto& cv = expect(args[base], kind::convention, n, "the convention");
                c = cv.conv;
                c_cpp = cv.cpp;
            }
            // The library's preconditions, in its order, with their names.
            const cxform::angle<T> th = angle_of(fov);
            if (!cxform::detail::fov_ok(th))
                throw input_error(f + ": the field of view must be in (0deg, 180deg) (field_of_view_must_be_in_0_180)", fov.column);
            if (!cxform::detail::positive_finite(aspect.num))
                throw input_error(f + ": the aspect ratio (width / height) must be > 0 (aspect_must_be_positive)", aspect.column);
            if (!cxform::detail::positive_finite(nr.num))
                throw input_error(f + ": the near distance must be > 0 (near_must_be_positive)", nr.column);
            if (fr && !(fr->num > nr.num))
                throw input_error(f + ": the far distance must be greater than the near distance " + num_text(nr.num) +
                                      " (far_must_exceed_near)",
                                  fr->column);
            need("perspective");
            if (inf)
                return make_projective(n, cxform::perspective_infinite(th, aspect.num, nr.num, c),
                                       "cxform::perspective_infinite(" + angle_cpp(fov) + ", " + hex_literal(aspect.num) +
                                           ", " + hex_literal(nr.num) + ", " + c_cpp + ")",
                                       n.column);
            return make_projective(n, cxform::perspective(th, aspect.num, nr.num, fr->num, c),
                                   "cxform::perspective(" + angle_cpp(fov) + ", " + hex_literal(aspect.num) + ", " +
                                       hex_literal(nr.num) + ", " + hex_literal(fr->num) + ", " + c_cpp + ")",
                                   n.column);
        }
        if (f == "opengl" || f == "direct3d" || f == "vulkan" || f == "metal")
            throw input_error("'" + f + "' is a clip convention, written without parentheses: perspective(60deg, 1.5, 0.1, 100, " + f + ")", n.column);
        if (f == "nan" || f == "NaN" || f == "inf" || f == "infinity")
            throw input_error("'" + f + "' is not allowed: every value must be a finite number", n.column);
        throw input_error("unknown function '" + f + "'" + suggestion(f) + " (see cxform-bake --help for the list)",
                          n.column);
    }

    /// A bare name: a clip convention of <cxform/perspective.hpp>, or the parser's old error.
    val constant(const node& n) {
        val r;
        r.k = kind::convention;
        r.column = n.column;
        r.cpp = "cxform::" + n.text;
        if (n.text == "opengl") r.conv = cxform::opengl;
        else if (n.text == "direct3d") r.conv = cxform::direct3d;
        else if (n.text == "vulkan") r.conv = cxform::vulkan;
        else if (n.text == "metal") r.conv = cxform::metal;
        else throw input_error("expected '(' after '" + n.text + "'", n.after);
        need("perspective");
        return r;
    }

    /// The 24 Euler orders of <cxform/euler.hpp> (intrinsic_xyz, extrinsic_zxz, ...) as the tool's
    /// functions euler_intrinsic_xyz(...), euler_extrinsic_zxz(...), each
    /// to_affine(euler_angles<T, order>{first, second, third}).
    struct euler_entry {
        const char* tool_name;
        const char* order_name;
        cxform::affine<T, 3> (*make)(const cxform::angle<T>&, const cxform::angle<T>&, const cxform::angle<T>&);
    };
    template <cxform::euler_order O>
    static cxform::affine<T, 3> euler_affine(const cxform::angle<T>& a, const cxform::angle<T>& b,
                                             const cxform::angle<T>& c) {
        return cxform::to_affine(cxform::euler_angles<T, O>{a, b, c});
    }
    static const std::vector<euler_entry>& euler_orders() {
#define CXFORM_BAKE_EULER(abc) {"euler_intrinsic_" #abc, "intrinsic_" #abc, &euler_affine<cxform::intrinsic_##abc>}, \
                               {"euler_extrinsic_" #abc, "extrinsic_" #abc, &euler_affine<cxform::extrinsic_##abc>}
        static const std::vector<euler_entry> table{
            CXFORM_BAKE_EULER(xyz), CXFORM_BAKE_EULER(xzy), CXFORM_BAKE_EULER(yxz), CXFORM_BAKE_EULER(yzx),
            CXFORM_BAKE_EULER(zxy), CXFORM_BAKE_EULER(zyx), CXFORM_BAKE_EULER(xyx), CXFORM_BAKE_EULER(xzx),
            CXFORM_BAKE_EULER(yxy), CXFORM_BAKE_EULER(yzy), CXFORM_BAKE_EULER(zxz), CXFORM_BAKE_EULER(zyz)};
#undef CXFORM_BAKE_EULER
        return table;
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
            {"deg", "degrees"},           {"rad", "radians"},         {"id", "identity"},
            {"quaternion", "quat"},       {"lookat", "look_at_rh"},   {"look_at", "look_at_rh or look_at_lh"},
            {"lookAt", "look_at_rh"},     {"perspective_fov", "perspective"},
            {"euler", "euler_intrinsic_zyx (or another order: euler_{intrinsic,extrinsic}_xyz, ...)"},
            {"hpb", "heading_pitch_bank"}};
        for (const auto& [from, to] : aliases)
            if (f == from) return "; did you mean " + std::string(to) + "?";
        static constexpr std::string_view known[] = {
            "axis", "vec", "normalize", "degrees", "radians", "turns", "identity", "rotation", "rotation_x",
            "rotation_y", "rotation_z", "scale", "projection", "reflection", "projection_xy", "projection_xz",
            "projection_yz", "reflection_xy", "reflection_xz", "reflection_yz", "shear_xy", "shear_xz", "shear_yz",
            "translation", "inverse", "rigid_inverse", "quat", "slerp", "heading_pitch_bank", "upright_to_object",
            "look_at_rh", "look_at_lh", "perspective", "perspective_infinite", "reversed",
            "euler_intrinsic_xyz", "euler_intrinsic_xzy", "euler_intrinsic_yxz", "euler_intrinsic_yzx",
            "euler_intrinsic_zxy", "euler_intrinsic_zyx", "euler_intrinsic_xyx", "euler_intrinsic_xzx",
            "euler_intrinsic_yxy", "euler_intrinsic_yzy", "euler_intrinsic_zxz", "euler_intrinsic_zyz",
            "euler_extrinsic_xyz", "euler_extrinsic_xzy", "euler_extrinsic_yxz", "euler_extrinsic_yzx",
            "euler_extrinsic_zxy", "euler_extrinsic_zyx", "euler_extrinsic_xyx", "euler_extrinsic_xzx",
            "euler_extrinsic_yxy", "euler_extrinsic_yzy", "euler_extrinsic_zxz", "euler_extrinsic_zyz"};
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
    std::vector<std::string> headers_;
};

/// Parses and evaluates `expression` in element type T.
template <class T>
evaluated<T> evaluate(std::string_view expression) {
    const auto tree = parse(expression);
    return evaluator<T>(expression).run(*tree);
}

}  // namespace cxform_bake
