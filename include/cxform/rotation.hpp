// cxform — rotation (book §5.1): in 2D, about the cardinal axes, and about an arbitrary unit axis.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <concepts>
#include <optional>
#include <type_traits>

#include "angle.hpp"
#include "classify.hpp"
#include "config.hpp"
#include "detail/preconditions.hpp"
#include "mat.hpp"
#include "math/detail/fp.hpp"
#include "scalar.hpp"
#include "structure.hpp"
#include "vec.hpp"

/// A NaN or infinite angle reached a rotation inside a constant expression (at run time such an
/// angle gives a NaN matrix instead).
CXFORM_DECLARE_VIOLATION(angle_must_be_finite)

CXFORM_FP_BEGIN

namespace cxform {

/// Structures of the cardinal rotations (which entries are exactly 0 or 1).
inline constexpr pattern<3, 3> rotation_x_pattern = pattern_from<3, 3>("100 0gg 0gg");
inline constexpr pattern<3, 3> rotation_y_pattern = pattern_from<3, 3>("g0g 010 g0g");
inline constexpr pattern<3, 3> rotation_z_pattern = pattern_from<3, 3>("gg0 gg0 001");

/// The types of the cardinal rotations: structured_mat storing cos θ and ± sin θ only.
template <std::floating_point T>
using rotation_x_mat = structured_mat<T, 3, 3, rotation_x_pattern>;
template <std::floating_point T>
using rotation_y_mat = structured_mat<T, 3, 3, rotation_y_pattern>;
template <std::floating_point T>
using rotation_z_mat = structured_mat<T, 3, 3, rotation_z_pattern>;

namespace detail {
// Constant evaluation costs one Clang step per statement and about two per function call, so
// the code below is a few long expressions with products spelled CXFORM_MUL (a macro, not a
// call, that no compiler may fuse into an FMA): ~70 steps for rotation(n, θ) with sincos.

// In a constant expression a NaN or infinite angle stops here with a named diagnostic (sin of
// such an angle is NaN: the comparison is false), before arithmetic the evaluator would reject.
#define CXFORM_DETAIL_CHECK_ANGLE(sc)                                                          \
    if (std::is_constant_evaluated() && !((sc).sin <= T(1) && (sc).sin >= T(-1)))              \
    ::cxform::violations::angle_must_be_finite()

// |n|² within unit_length_tolerance<T> of 1, components screened with comparisons first (so a
// NaN, infinite or huge axis is a precondition violation, never arithmetic on specials); the
// same sum order as dot, so this agrees with is_unit_length exactly.
#define CXFORM_DETAIL_UNIT3(x, y, z)                                                           \
    ((x) <= T(2) && (x) >= T(-2) && (y) <= T(2) && (y) >= T(-2) && (z) <= T(2) &&             \
     (z) >= T(-2) &&                                                                           \
     CXFORM_MUL(x, x) + CXFORM_MUL(y, y) + CXFORM_MUL(z, z) - T(1) <= unit_length_tolerance<T> && \
     CXFORM_MUL(x, x) + CXFORM_MUL(y, y) + CXFORM_MUL(z, z) - T(1) >= -unit_length_tolerance<T>)

// The book's matrix built from p', q', r' (the images of the basis vectors, its rows), for a
// unit n. The diagonal n_i² + (1 − n_i²) cos θ is the book's n_i²(1 − cos θ) + cos θ rearranged
// so that it is exactly 1 for n_i = ±1 and exactly cos θ for n_i = 0; with the off-diagonal
// products vanishing when a component is 0, a cardinal axis gives R_x, R_y or R_z bit for bit.
template <std::floating_point T>
constexpr mat<T, 3, 3> rotation_about(const T x, const T y, const T z, const T c,
                                      const T s) noexcept {
    const T t = T(1) - c, xx = CXFORM_MUL(x, x), yy = CXFORM_MUL(y, y), zz = CXFORM_MUL(z, z),
            xyt = CXFORM_MUL(CXFORM_MUL(x, y), t), xzt = CXFORM_MUL(CXFORM_MUL(x, z), t),
            yzt = CXFORM_MUL(CXFORM_MUL(y, z), t), xs = CXFORM_MUL(x, s), ys = CXFORM_MUL(y, s),
            zs = CXFORM_MUL(z, s);
    return {{{xx + CXFORM_MUL(T(1) - xx, c), xyt + zs, xzt - ys},
             {xyt - zs, yy + CXFORM_MUL(T(1) - yy, c), yzt + xs},
             {xzt + ys, yzt - xs, zz + CXFORM_MUL(T(1) - zz, c)}}};
}
// The vector form (§5.1.3), one expression per component.
template <std::floating_point T>
constexpr vec<T, 3> rotate_about(const vec<T, 3>& v, const T x, const T y, const T z, const T c,
                                 const T s) noexcept {
    const T vx = v.elems[0], vy = v.elems[1], vz = v.elems[2],
            d = CXFORM_MUL(vx, x) + CXFORM_MUL(vy, y) + CXFORM_MUL(vz, z),  // v·n
            px = CXFORM_MUL(d, x), py = CXFORM_MUL(d, y), pz = CXFORM_MUL(d, z);  // (v·n) n
    // cos θ (v − (v·n) n) + sin θ (n × v) + (v·n) n
    return {CXFORM_MUL(c, vx - px) + CXFORM_MUL(s, CXFORM_MUL(y, vz) - CXFORM_MUL(z, vy)) + px,
            CXFORM_MUL(c, vy - py) + CXFORM_MUL(s, CXFORM_MUL(z, vx) - CXFORM_MUL(x, vz)) + py,
            CXFORM_MUL(c, vz - pz) + CXFORM_MUL(s, CXFORM_MUL(x, vy) - CXFORM_MUL(y, vx)) + pz};
}
// 2D rotation of a vector.
template <std::floating_point T>
constexpr vec<T, 2> rotate2(const vec<T, 2>& v, const T c, const T s) noexcept {
    return {CXFORM_MUL(v.elems[0], c) + CXFORM_MUL(v.elems[1], -s),
            CXFORM_MUL(v.elems[0], s) + CXFORM_MUL(v.elems[1], c)};
}
}  // namespace detail

/// 2D rotation by theta (book §5.1.1), counterclockwise for positive theta with x right and y up,
/// for row vectors (v' = v R): R(θ) = [[cos θ, sin θ], [−sin θ, cos θ]]. Dense (every entry is
/// general). Exact for multiples of 90° or of a quarter turn. A NaN or infinite angle gives a
/// NaN matrix at run time and does not compile in a constant expression.
template <std::floating_point T>
[[nodiscard]] constexpr mat<T, 2, 2> rotation(const angle<T>& theta) noexcept {
    const auto sc = sincos(theta);
    CXFORM_DETAIL_CHECK_ANGLE(sc);
    return {{{sc.cos, sc.sin}, {-sc.sin, sc.cos}}};
}

/// Rotation about the x axis by theta (book §5.1.2; the book's sense, the left-hand rule in its
/// left-handed space: ŷ ↦ ẑ for +90°), row vectors:
/// R_x(θ) = [[1, 0, 0], [0, cos θ, sin θ], [0, −sin θ, cos θ]]. A structured_mat storing 4 entries.
template <std::floating_point T>
[[nodiscard]] constexpr rotation_x_mat<T> rotation_x(const angle<T>& theta) noexcept {
    const auto sc = sincos(theta);
    CXFORM_DETAIL_CHECK_ANGLE(sc);
    return {{sc.cos, sc.sin, -sc.sin, sc.cos}};
}

/// Rotation about the y axis by theta (book §5.1.2), row vectors:
/// R_y(θ) = [[cos θ, 0, −sin θ], [0, 1, 0], [sin θ, 0, cos θ]] (ẑ ↦ x̂ for +90°). A structured_mat
/// storing 4 entries.
template <std::floating_point T>
[[nodiscard]] constexpr rotation_y_mat<T> rotation_y(const angle<T>& theta) noexcept {
    const auto sc = sincos(theta);
    CXFORM_DETAIL_CHECK_ANGLE(sc);
    return {{sc.cos, -sc.sin, sc.sin, sc.cos}};
}

/// Rotation about the z axis by theta (book §5.1.2), row vectors:
/// R_z(θ) = [[cos θ, sin θ, 0], [−sin θ, cos θ, 0], [0, 0, 1]] (x̂ ↦ ŷ for +90°). A structured_mat
/// storing 4 entries. `rotation_z(90_deg)` is exactly [[0, 1, 0], [−1, 0, 0], [0, 0, 1]].
template <std::floating_point T>
[[nodiscard]] constexpr rotation_z_mat<T> rotation_z(const angle<T>& theta) noexcept {
    const auto sc = sincos(theta);
    CXFORM_DETAIL_CHECK_ANGLE(sc);
    return {{sc.cos, sc.sin, -sc.sin, sc.cos}};
}

/// Rotation about the unit axis n by theta (book §5.1.3: the matrix whose rows are p', q', r',
/// the rotated basis vectors), for row vectors: v' = v R(n, θ). Same sense as rotation_x/y/z:
/// R(x̂, θ) == rotation_x(θ) etc. bit for bit. Dense.
/// Precondition: |n|² within unit_length_tolerance<T> (4 ε) of 1; in a constant expression a
/// violation is the compile error `axis_must_be_unit_length`, at run time a checked precondition.
/// Untrusted axes: try_rotation. Accuracy: each entry within 4 ε (absolute) of the exact matrix
/// for the given n and θ, given sincos within 1 ulp. Measured error and constant-evaluation cost
/// (Clang steps per call): docs/transforms.md.
template <std::floating_point T>
[[nodiscard]] constexpr mat<T, 3, 3> rotation(const vec<T, 3>& n,
                                              const angle<std::type_identity_t<T>>& theta) noexcept {
    const T x = n.elems[0], y = n.elems[1], z = n.elems[2];
    CXFORM_EXPECTS(CXFORM_DETAIL_UNIT3(x, y, z), axis_must_be_unit_length);
    const auto sc = sincos(theta);
    CXFORM_DETAIL_CHECK_ANGLE(sc);
    return detail::rotation_about(x, y, z, sc.cos, sc.sin);
}

namespace diagnostics {
/// rotation(n, θ) / rotate(v, n, θ): the angle has another scalar type than the axis, e.g. a vec3f
/// axis with 30_deg (angle<double>): write 30_degf, or degrees(30.0f), or use a vec3d axis.
template <class AxisScalar, class AngleScalar>
struct angle_scalar_type_must_match_axis_use_30_degf_for_float;
/// A bare number where an angle is wanted: write degrees(x), radians(x), or a literal (30_deg).
template <class Number>
struct angle_must_be_an_angle_write_degrees_x_or_radians_x;
template <class A>
concept not_an_angle = std::is_arithmetic_v<A>;
}  // namespace diagnostics

// The mistakes, as declarations whose return type names them (see diagnostics in mat.hpp): a
// wrong angle selects one of these, so the one error says what to write.
template <std::floating_point T, class U>
    requires(!std::same_as<T, U>)
diagnostics::angle_scalar_type_must_match_axis_use_30_degf_for_float<T, U> rotation(
    const vec<T, 3>& n, const angle<U>& theta) noexcept;
template <std::floating_point T, diagnostics::not_an_angle A>
diagnostics::angle_must_be_an_angle_write_degrees_x_or_radians_x<A> rotation(const vec<T, 3>& n,
                                                                             const A& theta) noexcept;
template <diagnostics::not_an_angle A>
diagnostics::angle_must_be_an_angle_write_degrees_x_or_radians_x<A> rotation(const A& theta) noexcept;
template <diagnostics::not_an_angle A>
diagnostics::angle_must_be_an_angle_write_degrees_x_or_radians_x<A> rotation_x(const A& theta) noexcept;
template <diagnostics::not_an_angle A>
diagnostics::angle_must_be_an_angle_write_degrees_x_or_radians_x<A> rotation_y(const A& theta) noexcept;
template <diagnostics::not_an_angle A>
diagnostics::angle_must_be_an_angle_write_degrees_x_or_radians_x<A> rotation_z(const A& theta) noexcept;

/// rotation(normalize(axis), theta) for an untrusted axis, or nullopt when the axis is zero or
/// not finite (a huge or tiny but finite axis is scaled by a power of two first, and works).
/// Never traps (a NaN angle gives a NaN matrix at run
/// time).
template <std::floating_point T>
[[nodiscard]] constexpr std::optional<mat<T, 3, 3>> try_rotation(
    const vec<T, 3>& axis, const angle<std::type_identity_t<T>>& theta) noexcept {
    const auto n = try_normalize(axis);
    if (!n) return std::nullopt;
    const auto sc = sincos(theta);
    CXFORM_DETAIL_CHECK_ANGLE(sc);
    return detail::rotation_about(n->elems[0], n->elems[1], n->elems[2], sc.cos, sc.sin);
}

/// v rotated by theta about the unit axis n, by the book's vector form (§5.1.3):
/// v' = cos θ (v − (v·n) n) + sin θ (n × v) + (v·n) n. Agrees with v * rotation(n, θ) to a few ε
/// (|v| scaled). Precondition as rotation(n, θ).
template <std::floating_point T>
[[nodiscard]] constexpr vec<T, 3> rotate(const vec<T, 3>& v, const vec<T, 3>& n,
                                         const angle<std::type_identity_t<T>>& theta) noexcept {
    const T x = n.elems[0], y = n.elems[1], z = n.elems[2];
    CXFORM_EXPECTS(CXFORM_DETAIL_UNIT3(x, y, z), axis_must_be_unit_length);
    const auto sc = sincos(theta);
    CXFORM_DETAIL_CHECK_ANGLE(sc);
    return detail::rotate_about(v, x, y, z, sc.cos, sc.sin);
}

/// v rotated by theta in 2D: (x cos θ − y sin θ, x sin θ + y cos θ), equal to v * rotation(θ).
template <std::floating_point T>
[[nodiscard]] constexpr vec<T, 2> rotate(const vec<T, 2>& v,
                                         const angle<std::type_identity_t<T>>& theta) noexcept {
    const auto sc = sincos(theta);
    CXFORM_DETAIL_CHECK_ANGLE(sc);
    return detail::rotate2(v, sc.cos, sc.sin);
}

}  // namespace cxform

#undef CXFORM_DETAIL_CHECK_ANGLE
#undef CXFORM_DETAIL_UNIT3

CXFORM_FP_END
