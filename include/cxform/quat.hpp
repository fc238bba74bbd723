// cxform — quaternions (book §8.5) and their conversions to and from matrices and axis-angle
// (§8.7.3, §8.7.4), in the book's row-vector convention.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <concepts>
#include <cstddef>
#include <limits>
#include <optional>
#include <type_traits>

#include "angle.hpp"
#include "axis_angle.hpp"
#include "classify.hpp"
#include "config.hpp"
#include "detail/preconditions.hpp"
#include "mat.hpp"
#include "math/detail/fp.hpp"
#include "math/inverse_trig.hpp"
#include "math/sqrt.hpp"
#include "math/trig.hpp"
#include "scalar.hpp"
#include "vec.hpp"

/// A quaternion that must be a unit quaternion (a rotation) is not: |q|² is more than
/// unit_quat_tolerance<T> away from 1 (or not finite).
CXFORM_DECLARE_VIOLATION(quaternion_must_be_unit)
/// A quaternion that is divided by its magnitude (normalize, inverse) is zero or not finite.
CXFORM_DECLARE_VIOLATION(quaternion_must_be_nonzero)
/// exp() takes a pure quaternion [0, v] (the book's exp of [0, αn̂]); its w was not 0.
CXFORM_DECLARE_VIOLATION(quaternion_must_be_pure)
/// A matrix that must be a rotation (orthogonal within orthogonal_tolerance, det > 0) is not.
CXFORM_DECLARE_VIOLATION(matrix_must_be_rotation)

CXFORM_FP_BEGIN

namespace cxform {

/// A quaternion [w, (x, y, z)] = w + x i + y j + z k (book §8.5): w is the scalar part, (x, y, z)
/// the vector part. An aggregate and a structural type: `quat<double>{w, x, y, z}`, w first (as
/// the book writes [w, v]; glTF and Eigen's storage put w last, Eigen's constructor first).
/// A unit quaternion [cos(θ/2), n̂ sin(θ/2)] is the rotation by θ about the unit axis n̂, the
/// same rotation as rotation(n̂, θ) (rotation.hpp), for row vectors: v * to_matrix(q) is the
/// vector part of q [0, v] q⁻¹. q and −q are the same rotation.
/// Product convention: the standard (Hamilton) product, i j = k (book §8.5.7, 2nd ed.). Rotating
/// by a, then by b, is the quaternion b * a (q v q⁻¹ nests right to left), while the row-vector
/// matrices compose left to right: to_matrix(b * a) == to_matrix(a) * to_matrix(b) up to rounding.
template <std::floating_point T>
struct quat;

namespace detail {
template <std::floating_point T>
constexpr mat<T, 3, 3> quat_dense(const quat<T>& q) noexcept;
}  // namespace detail

template <std::floating_point T>
struct quat {
    using value_type = T;
    /// A unit quaternion is also a 3×3 matrix_like (its to_matrix), so it works wherever a
    /// rotation matrix does: `v * q` is v * to_matrix(q), `q * m` and `m * q` compose with
    /// matrices, Hana pipelines and compose() accept it. quat * quat stays the Hamilton product.
    static constexpr std::size_t row_count = 3;
    static constexpr std::size_t col_count = 3;
    T w;
    T x;
    T y;
    T z;

    /// to_matrix(*this) (precondition: unit, `quaternion_must_be_unit`).
    [[nodiscard]] constexpr mat<T, 3, 3> dense() const noexcept { return detail::quat_dense(*this); }

    /// Exact component-wise equality (IEEE ==: NaN != NaN, -0 == +0). q and −q are the same
    /// rotation but compare unequal: compare rotations with same_rotation (or their matrices).
    friend constexpr bool operator==(const quat& a, const quat& b) noexcept {
        // a <= b && b <= a is IEEE == (false for NaN, true for -0 vs +0), spelled so that
        // -Wfloat-equal stays quiet in user code that enables it.
        return a.w <= b.w && b.w <= a.w && a.x <= b.x && b.x <= a.x && a.y <= b.y && b.y <= a.y &&
               a.z <= b.z && b.z <= a.z;
    }
};

using quatf = quat<float>;
using quatd = quat<double>;

/// True for every quat<T>.
template <class Q>
inline constexpr bool is_quat_v = false;
template <class T>
inline constexpr bool is_quat_v<quat<T>> = true;

/// The tolerance on |q|² − 1 under which a quaternion counts as unit (a rotation): 16 epsilon of
/// T (double: 3.6e-15). Every normalize(q) passes (|q|² within 4 ε), and so do products of a
/// few unit quaternions; renormalise long chains of products.
template <std::floating_point T>
inline constexpr T unit_quat_tolerance = T(16) * std::numeric_limits<T>::epsilon();

/// The identity rotation [1, 0].
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> quat_identity() noexcept {
    return {T(1), T(0), T(0), T(0)};
}

/// The vector part (x, y, z).
template <std::floating_point T>
[[nodiscard]] constexpr vec<T, 3> vector_part(const quat<T>& q) noexcept {
    return {q.x, q.y, q.z};
}

/// The quaternion's four components as vec<T, 4> (w, x, y, z), and back.
template <std::floating_point T>
[[nodiscard]] constexpr vec<T, 4> to_vec(const quat<T>& q) noexcept {
    return {q.w, q.x, q.y, q.z};
}
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> to_quat(const vec<T, 4>& v) noexcept {
    return {v.elems[0], v.elems[1], v.elems[2], v.elems[3]};
}

/// Negation −q (book §8.5.4): the same rotation (the other of the two quaternions for it). Exact.
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> operator-(const quat<T>& q) noexcept {
    return {-q.w, -q.x, -q.y, -q.z};
}
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> operator+(const quat<T>& q) noexcept {
    return q;
}
/// Component-wise sum and difference (for interpolation formulas; not a rotation operation).
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> operator+(const quat<T>& a, const quat<T>& b) noexcept {
    return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> operator-(const quat<T>& a, const quat<T>& b) noexcept {
    return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
}
/// Scalar multiple k q (component-wise).
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> operator*(const quat<T>& q, const std::type_identity_t<T>& k) noexcept {
    return {q.w * k, q.x * k, q.y * k, q.z * k};
}
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> operator*(const std::type_identity_t<T>& k, const quat<T>& q) noexcept {
    return {k * q.w, k * q.x, k * q.y, k * q.z};
}
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> operator/(const quat<T>& q, const std::type_identity_t<T>& k) noexcept {
    return {q.w / k, q.x / k, q.y / k, q.z / k};
}

/// The quaternion dot product a·b = a.w b.w + a.x b.x + a.y b.y + a.z b.z (book §8.5.10), summed
/// in that order with no fused multiply-add. For unit a, b it is cos(ω) of the angle ω between
/// them on the 4D sphere (half the angle of the rotation a⁻¹ b, up to sign).
template <std::floating_point T>
[[nodiscard]] constexpr T dot(const quat<T>& a, const quat<T>& b) noexcept {
    return CXFORM_MUL(a.w, b.w) + CXFORM_MUL(a.x, b.x) + CXFORM_MUL(a.y, b.y) + CXFORM_MUL(a.z, b.z);
}

/// The magnitude |q| = sqrt(w² + x² + y² + z²) (book §8.5.5), accurate over the whole finite
/// range (as length(vec), which it is: huge or tiny components are scaled by a power of two).
template <std::floating_point T>
[[nodiscard]] constexpr T magnitude(const quat<T>& q) noexcept {
    return length(to_vec(q));
}

/// True when every component is finite.
template <std::floating_point T>
[[nodiscard]] constexpr bool is_finite(const quat<T>& q) noexcept {
    return is_finite(q.w) && is_finite(q.x) && is_finite(q.y) && is_finite(q.z);
}

/// True when |q|² is within `tolerance` (default unit_quat_tolerance<T>) of 1: q is a rotation.
/// Comparisons first, so NaN, infinite or huge components give false, never a compile error.
template <std::floating_point T>
[[nodiscard]] constexpr bool is_unit(const quat<T>& q, const std::type_identity_t<T>& tolerance =
                                                           unit_quat_tolerance<T>) noexcept {
    if (!(q.w <= T(2) && q.w >= T(-2) && q.x <= T(2) && q.x >= T(-2) && q.y <= T(2) &&
          q.y >= T(-2) && q.z <= T(2) && q.z >= T(-2)))
        return false;
    const T e = dot(q, q) - T(1);
    return e <= tolerance && e >= -tolerance;
}

/// q / |q|. Precondition: q is non-zero and finite (`quaternion_must_be_nonzero`). Any finite
/// non-zero q works (power-of-two scaling as normalize(vec)); the result has |q|² within 4 ε of 1.
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> normalize(const quat<T>& q) noexcept {
    const auto n = try_normalize(to_vec(q));
    CXFORM_EXPECTS(n.has_value(), quaternion_must_be_nonzero);
    return n ? to_quat(*n) : q;
}

/// q / |q|, or nullopt when q is zero or has a NaN or infinite component. Safe on any input.
template <std::floating_point T>
[[nodiscard]] constexpr std::optional<quat<T>> try_normalize(const quat<T>& q) noexcept {
    const auto n = try_normalize(to_vec(q));
    if (!n) return std::nullopt;
    return to_quat(*n);
}

/// The conjugate q* = [w, −v] (book §8.5.6). For a unit q it is the inverse: the opposite rotation.
/// Exact.
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> conjugate(const quat<T>& q) noexcept {
    return {q.w, -q.x, -q.y, -q.z};
}

/// The inverse q⁻¹ = q* / |q|² (book §8.5.6): q q⁻¹ = q⁻¹ q = [1, 0] up to rounding.
/// Precondition: q non-zero and finite (`quaternion_must_be_nonzero`); for a unit quaternion
/// conjugate(q) is the same rotation and exact.
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> inverse(const quat<T>& q) noexcept {
    CXFORM_EXPECTS(is_finite(q) && detail::max_abs(to_vec(q)) > T(0), quaternion_must_be_nonzero);
    // Scaled by a power of two first (exact), so |q|² neither overflows nor underflows.
    const vec<T, 4> v = detail::range_scaled(to_vec(q));
    const T n = dot(v, v);
    const quat<T> r{v.elems[0] / n, -v.elems[1] / n, -v.elems[2] / n, -v.elems[3] / n};
    if constexpr (ieee_floating<T>) {
        const int e = detail::length_exponent(to_vec(q));
        if (e != 0) return to_quat(detail::scale_by_pow2(to_vec(r), -e));
    }
    return r;
}

/// The standard (Hamilton) product a b (book §8.5.7): [a.w b.w − a.v·b.v, a.w b.v + b.w a.v +
/// a.v × b.v], each component one sum of four products with no fused multiply-add. Associative,
/// not commutative. As rotations, a * b is "b, then a" (see quat).
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> operator*(const quat<T>& a, const quat<T>& b) noexcept {
    return {CXFORM_MUL(a.w, b.w) - CXFORM_MUL(a.x, b.x) - CXFORM_MUL(a.y, b.y) - CXFORM_MUL(a.z, b.z),
            CXFORM_MUL(a.w, b.x) + CXFORM_MUL(a.x, b.w) + CXFORM_MUL(a.y, b.z) - CXFORM_MUL(a.z, b.y),
            CXFORM_MUL(a.w, b.y) - CXFORM_MUL(a.x, b.z) + CXFORM_MUL(a.y, b.w) + CXFORM_MUL(a.z, b.x),
            CXFORM_MUL(a.w, b.z) + CXFORM_MUL(a.x, b.y) - CXFORM_MUL(a.y, b.x) + CXFORM_MUL(a.z, b.w)};
}

/// The rotation "first a, then b" as one quaternion: b * a (the matrices' a-then-b order, so
/// to_matrix(then(a, b)) == to_matrix(a) * to_matrix(b) up to rounding).
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> then(const quat<T>& first, const quat<T>& second) noexcept {
    return second * first;
}

/// The angular difference from a to b (book §8.5.8): the rotation d with "a, then d" equal to b,
/// d = b a* (so d * a == b and to_matrix(a) * to_matrix(d) == to_matrix(b), up to rounding).
/// Precondition: a and b unit (`quaternion_must_be_unit`).
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> difference(const quat<T>& a, const quat<T>& b) noexcept {
    CXFORM_EXPECTS(is_unit(a) && is_unit(b), quaternion_must_be_unit);
    return b * conjugate(a);
}

/// True when a and b are the same rotation within `tolerance` on |a·b| (|a·b| = cos of half the
/// angle between them): q and −q are the same rotation. Unit inputs assumed.
template <std::floating_point T>
[[nodiscard]] constexpr bool same_rotation(const quat<T>& a, const quat<T>& b,
                                           const std::type_identity_t<T>& tolerance =
                                               unit_quat_tolerance<T>) noexcept {
    const T d = dot(a, b);
    return (d < T(0) ? -d : d) >= T(1) - tolerance;
}

/// The logarithm of a unit quaternion (book §8.5.9): log [cos α, n̂ sin α] = [0, α n̂], α ∈ [0, π]
/// = atan2(|v|, w) (accurate at every α, unlike acos w). log [±1, 0] = [0, 0] (for −1 the axis
/// is undefined). Precondition: q unit (`quaternion_must_be_unit`). Accuracy: α within ~2 ε.
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> log(const quat<T>& q) noexcept {
    CXFORM_EXPECTS(is_unit(q), quaternion_must_be_unit);
    const T v = length(vector_part(q));
    if (!(v > T(0))) return {T(0), T(0), T(0), T(0)};
    const T k = cxform::atan2(v, q.w) / v;
    return {T(0), q.x * k, q.y * k, q.z * k};
}

/// The exponential of a pure quaternion (book §8.5.9): exp [0, α n̂] = [cos α, n̂ sin α], a unit
/// quaternion (exp(log(q)) == q up to a few ε). Precondition: p.w == 0 (`quaternion_must_be_pure`).
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> exp(const quat<T>& p) noexcept {
    CXFORM_EXPECTS(p.w <= T(0) && p.w >= T(0), quaternion_must_be_pure);
    const T a = length(vector_part(p));
    if (!(a > T(0))) return quat_identity<T>();
    const auto sc = cxform::sincos(a);
    const T k = sc.sin / a;
    return {sc.cos, p.x * k, p.y * k, p.z * k};
}

/// The power q^t of a unit quaternion (book §8.5.11): the rotation about the same axis by t times
/// the angle, [cos tα, n̂ sin tα] with α = atan2(|v|, w). q^0 = identity, q^1 = q up to ~2 ε;
/// [±1, 0]^t = [±1, 0] (the axis is undefined). Precondition: q unit (`quaternion_must_be_unit`).
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> pow(const quat<T>& q, const std::type_identity_t<T>& t) noexcept {
    CXFORM_EXPECTS(is_unit(q), quaternion_must_be_unit);
    // |components| <= 1 + ε: the sum of squares can neither overflow nor lose the result.
    const T v = cxform::sqrt(CXFORM_MUL(q.x, q.x) + CXFORM_MUL(q.y, q.y) + CXFORM_MUL(q.z, q.z));
    if (!(v > T(0))) return q;
    const auto sc = cxform::sincos(t * cxform::atan2(v, q.w));
    const T k = sc.sin / v;
    return {sc.cos, q.x * k, q.y * k, q.z * k};
}

/// Spherical linear interpolation (book §8.5.12) from a (t = 0) to b (t = 1) along the shorter
/// arc: b is negated when a·b < 0 (the same rotation), so the path turns by at most 180°.
/// slerp(a, b, 0) == a and slerp(a, b, 1) == ±b exactly (the sign of the shorter arc); between,
/// k₀ a + k₁ b with k₀ = sin((1 − t)ω)/sin ω, k₁ = sin(tω)/sin ω. The arc ω is taken from
/// ω/2 = atan(|b − a| / |b + a|), not acos(a·b), and sin ω = 2r/(1 + r²) with r that ratio, so
/// the weights are accurate for tiny ω as well as for ω → π/2 (rotations 180° apart); a == b
/// gives a. Values of t outside [0, 1] extrapolate. Precondition: a and b unit
/// (`quaternion_must_be_unit`). Accuracy: ||slerp| − 1| and each component within ~4 ε
/// (docs/orientation.md has the measured figures and the Clang constexpr steps per call).
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> slerp(const quat<T>& a, const quat<T>& b,
                                      const std::type_identity_t<T>& t) noexcept {
    CXFORM_EXPECTS(is_unit(a) && is_unit(b), quaternion_must_be_unit);
    const T k = dot(a, b) < T(0) ? T(-1) : T(1);
    const T bw = k * b.w, bx = k * b.x, by = k * b.y, bz = k * b.z;
    if (t <= T(0) && t >= T(0)) return a;
    if (t <= T(1) && t >= T(1)) return {bw, bx, by, bz};
    const T dw = bw - a.w, dx = bx - a.x, dy = by - a.y, dz = bz - a.z;
    const T sw = bw + a.w, sx = bx + a.x, sy = by + a.y, sz = bz + a.z;
    const T d2 = CXFORM_MUL(dw, dw) + CXFORM_MUL(dx, dx) + CXFORM_MUL(dy, dy) + CXFORM_MUL(dz, dz);
    if (!(d2 > T(0))) return a;
    const T s2 = CXFORM_MUL(sw, sw) + CXFORM_MUL(sx, sx) + CXFORM_MUL(sy, sy) + CXFORM_MUL(sz, sz);
    const T r = cxform::sqrt(d2 / s2);                    // tan(ω/2) ∈ (0, 1]
    const T omega = T(2) * cxform::atan(r);               // ω ∈ (0, π/2]
    const T inv_sin = (T(1) + CXFORM_MUL(r, r)) / (T(2) * r);  // 1 / sin ω
    const T k0 = cxform::sin((T(1) - t) * omega) * inv_sin, k1 = cxform::sin(t * omega) * inv_sin;
    return {CXFORM_MUL(k0, a.w) + CXFORM_MUL(k1, bw), CXFORM_MUL(k0, a.x) + CXFORM_MUL(k1, bx),
            CXFORM_MUL(k0, a.y) + CXFORM_MUL(k1, by), CXFORM_MUL(k0, a.z) + CXFORM_MUL(k1, bz)};
}

/// Normalised linear interpolation: normalize((1 − t) a + t b) along the shorter arc (b negated
/// when a·b < 0). Cheaper than slerp, the same path, but not constant angular speed (the speed
/// error is largest mid-way: about 8 % at ω = 90°). nlerp(a, b, 0) == a and nlerp(a, b, 1) == ±b
/// exactly. Precondition: a and b unit (`quaternion_must_be_unit`).
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> nlerp(const quat<T>& a, const quat<T>& b,
                                      const std::type_identity_t<T>& t) noexcept {
    CXFORM_EXPECTS(is_unit(a) && is_unit(b), quaternion_must_be_unit);
    const T k = dot(a, b) < T(0) ? T(-1) : T(1);
    const quat<T> bb{k * b.w, k * b.x, k * b.y, k * b.z};
    if (t <= T(0) && t >= T(0)) return a;
    if (t <= T(1) && t >= T(1)) return bb;
    const T u = T(1) - t;
    const quat<T> m{CXFORM_MUL(u, a.w) + CXFORM_MUL(t, bb.w), CXFORM_MUL(u, a.x) + CXFORM_MUL(t, bb.x),
                    CXFORM_MUL(u, a.y) + CXFORM_MUL(t, bb.y), CXFORM_MUL(u, a.z) + CXFORM_MUL(t, bb.z)};
    // |m| ∈ [√½, 1] for unit a, b on the shorter arc: no range scaling needed.
    const T len = cxform::sqrt(dot(m, m));
    return {m.w / len, m.x / len, m.y / len, m.z / len};
}


namespace detail {
// is_rotation(d) with the default tolerance, as a few long expressions (the loops of
// is_orthogonal cost ~250 Clang constexpr steps; this ~10): entries screened by comparisons
// first, then every entry of d dᵀ − I and det > 0.
template <std::floating_point T>
constexpr bool is_rotation3(const mat<T, 3, 3>& d) noexcept {
    const vec<T, 3>&r0 = d.rows[0], &r1 = d.rows[1], &r2 = d.rows[2];
    if (!(components_within_two(r0) && components_within_two(r1) && components_within_two(r2)))
        return false;
    constexpr T tol = orthogonal_tolerance<T, 3>;
    const T e00 = dot(r0, r0) - T(1), e11 = dot(r1, r1) - T(1), e22 = dot(r2, r2) - T(1),
            e01 = dot(r0, r1), e02 = dot(r0, r2), e12 = dot(r1, r2);
    return abs_le(e00, tol) && abs_le(e11, tol) && abs_le(e22, tol) && abs_le(e01, tol) &&
           abs_le(e02, tol) && abs_le(e12, tol) && T(0) < dot(r0, cross(r1, r2));
}

// The book's eq. 8.20 with every term divided by n = |q|²: 1 − 2(y² + z²)/n, 2(xy + wz)/n, ...
// Dividing (rather than multiplying by 2/n) makes a quaternion whose non-zero components have
// equal magnitude — the rounded quarter turns [√½, √½ x̂] and the like — give exact 0 and ±1:
// 2(w z)/n = 2a/2a and 1 − 2z²/n = 1 − 1. For |q| = 1 exactly it is the book's formula.
template <std::floating_point T>
constexpr mat<T, 3, 3> quat_to_matrix(const T w, const T x, const T y,
                                                                const T z) noexcept {
    const T ww = CXFORM_MUL(w, w), xx = CXFORM_MUL(x, x), yy = CXFORM_MUL(y, y), zz = CXFORM_MUL(z, z),
            xy = CXFORM_MUL(x, y), xz = CXFORM_MUL(x, z), yz = CXFORM_MUL(y, z),
            wx = CXFORM_MUL(w, x), wy = CXFORM_MUL(w, y), wz = CXFORM_MUL(w, z),
            n = ww + xx + yy + zz;
    return {{{T(1) - T(2) * (yy + zz) / n, T(2) * (xy + wz) / n, T(2) * (xz - wy) / n},
             {T(2) * (xy - wz) / n, T(1) - T(2) * (xx + zz) / n, T(2) * (yz + wx) / n},
             {T(2) * (xz + wy) / n, T(2) * (yz - wx) / n, T(1) - T(2) * (xx + yy) / n}}};
}

// §8.7.4 by the largest component (Shepperd): 4w² = 1 + tr, 4x² = 1 + m00 − m11 − m22, ...;
// the largest of them is taken by a square root r = 2|c|, the others from the off-diagonal
// sums and differences times r / (2 (1 + d)) = 1 / (4 |c|): written with r over the exact
// argument rather than 1/(2r), so that for a rounded quarter turn the off components come out
// bit-identical to the square-rooted one (r/4 · 2 = r/2). w ≥ 0 on return (canonical sign).
template <std::floating_point T>
constexpr quat<T> matrix_to_quat(const mat<T, 3, 3>& d) noexcept {
    const T m00 = d.rows[0].elems[0], m01 = d.rows[0].elems[1], m02 = d.rows[0].elems[2];
    const T m10 = d.rows[1].elems[0], m11 = d.rows[1].elems[1], m12 = d.rows[1].elems[2];
    const T m20 = d.rows[2].elems[0], m21 = d.rows[2].elems[1], m22 = d.rows[2].elems[2];
    const T tr = m00 + m11 + m22;
    quat<T> q{};
    if (tr >= m00 && tr >= m11 && tr >= m22) {
        const T a = T(1) + tr, r = cxform::sqrt(a), f = r / (T(2) * a);
        q = {T(0.5) * r, (m12 - m21) * f, (m20 - m02) * f, (m01 - m10) * f};
    } else if (m00 >= m11 && m00 >= m22) {
        const T a = T(1) + m00 - m11 - m22, r = cxform::sqrt(a), f = r / (T(2) * a);
        q = {(m12 - m21) * f, T(0.5) * r, (m01 + m10) * f, (m02 + m20) * f};
    } else if (m11 >= m22) {
        const T a = T(1) - m00 + m11 - m22, r = cxform::sqrt(a), f = r / (T(2) * a);
        q = {(m20 - m02) * f, (m01 + m10) * f, T(0.5) * r, (m12 + m21) * f};
    } else {
        const T a = T(1) - m00 - m11 + m22, r = cxform::sqrt(a), f = r / (T(2) * a);
        q = {(m01 - m10) * f, (m02 + m20) * f, (m12 + m21) * f, T(0.5) * r};
    }
    return q.w < T(0) ? quat<T>{-q.w, -q.x, -q.y, -q.z} : q;
}
}  // namespace detail

/// The rotation matrix of a unit quaternion, for row vectors (book §8.7.3, eq. 8.20):
///     [ 1 − 2y² − 2z²   2xy + 2wz       2xz − 2wy     ]
///     [ 2xy − 2wz       1 − 2x² − 2z²   2yz + 2wx     ]
///     [ 2xz + 2wy       2yz − 2wx       1 − 2x² − 2y² ]
/// so v * to_matrix(q) is q [0, v] q⁻¹, and to_matrix(to_quat(n, θ)) == rotation(n, θ) up to
/// rounding. Every term is divided by |q|² (≈ 1), which makes the rounded quarter and half turns
/// about the cardinal axes exact: to_matrix(to_quat(ẑ, 90_deg)) == rotation_z(90_deg) ==
/// [[0, 1, 0], [−1, 0, 0], [0, 0, 1]] bit for bit. q and −q give bit-identical matrices.
/// Precondition: q unit within unit_quat_tolerance<T> (`quaternion_must_be_unit`); untrusted
/// input: try_to_matrix. Accuracy: each entry within ~3 ε (absolute) of the exact matrix of q.
template <std::floating_point T>
[[nodiscard]] constexpr mat<T, 3, 3> to_matrix(const quat<T>& q) noexcept {
    CXFORM_EXPECTS(is_unit(q), quaternion_must_be_unit);
    return detail::quat_to_matrix(q.w, q.x, q.y, q.z);
}

/// The rotation matrix of normalize(q) for any non-zero finite q (the formula divides by |q|²
/// anyway), or nullopt for a zero or non-finite q.
template <std::floating_point T>
[[nodiscard]] constexpr std::optional<mat<T, 3, 3>> try_to_matrix(const quat<T>& q) noexcept {
    const auto n = try_normalize(q);
    if (!n) return std::nullopt;
    return detail::quat_to_matrix(n->w, n->x, n->y, n->z);
}

namespace detail {
template <std::floating_point T>
constexpr mat<T, 3, 3> quat_dense(const quat<T>& q) noexcept {
    return to_matrix(q);
}
}  // namespace detail

/// The unit quaternion of a rotation matrix (book §8.7.4, row vectors: to_matrix(to_quat(m)) ≈ m),
/// by the largest-component method, which is accurate for every rotation (near 180° too); the
/// result has w ≥ 0. Exact for the cardinal quarter and half turns: to_quat(rotation_z(90_deg))
/// == quat{√½, 0, 0, √½} with both √½ the same correctly rounded value, and
/// to_quat(to_matrix(q)) == q bit for bit for those. Precondition: m is a rotation
/// (is_rotation(m), `matrix_must_be_rotation`). Untrusted input: try_to_quat. Accuracy: each
/// component within ~2 ε of the exact quaternion of m (for m orthogonal within a few ε).
template <square_matrix_like M>
    requires(M::row_count == 3 && std::floating_point<typename M::value_type>)
[[nodiscard]] constexpr quat<typename M::value_type> to_quat(const M& m) noexcept {
    const mat<typename M::value_type, 3, 3> d = dense(m);
    CXFORM_EXPECTS(detail::is_rotation3(d), matrix_must_be_rotation);
    return detail::matrix_to_quat(d);
}

/// to_quat(m), or nullopt when m is not a rotation (is_rotation with the default tolerance:
/// not orthogonal, a reflection, NaN or infinite entries).
template <square_matrix_like M>
    requires(M::row_count == 3 && std::floating_point<typename M::value_type>)
[[nodiscard]] constexpr std::optional<quat<typename M::value_type>> try_to_quat(const M& m) noexcept {
    const mat<typename M::value_type, 3, 3> d = dense(m);
    if (!detail::is_rotation3(d)) return std::nullopt;
    return detail::matrix_to_quat(d);
}

/// The unit quaternion [cos(θ/2), n̂ sin(θ/2)] of the rotation by theta about the unit axis n
/// (book §8.5.3): the rotation(n, θ) of rotation.hpp. The half angle is taken in θ's own unit
/// (exact), so degrees and turns keep their exactness: to_quat(ẑ, 90_deg) has w == z exactly,
/// to_quat(x̂, 180_deg) == {0, 1, 0, 0}. Precondition: |n|² within unit_length_tolerance<T> of 1
/// (`axis_must_be_unit_length`). Untrusted axes: try_to_quat(axis, theta).
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> to_quat(const vec<T, 3>& n,
                                        const angle<std::type_identity_t<T>>& theta) noexcept {
    CXFORM_EXPECTS(is_unit_length(n), axis_must_be_unit_length);
    const auto sc = sincos(angle<T>{theta.value * T(0.5), theta.unit});
    return {sc.cos, n.elems[0] * sc.sin, n.elems[1] * sc.sin, n.elems[2] * sc.sin};
}

/// to_quat(normalize(axis), theta), or nullopt for a zero or non-finite axis.
template <std::floating_point T>
[[nodiscard]] constexpr std::optional<quat<T>> try_to_quat(
    const vec<T, 3>& axis, const angle<std::type_identity_t<T>>& theta) noexcept {
    const auto n = try_normalize(axis);
    if (!n) return std::nullopt;
    const auto sc = sincos(angle<T>{theta.value * T(0.5), theta.unit});
    return quat<T>{sc.cos, n->elems[0] * sc.sin, n->elems[1] * sc.sin, n->elems[2] * sc.sin};
}

/// to_quat(a.axis, a.angle).
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> to_quat(const axis_angle<T>& a) noexcept {
    return to_quat(a.axis, a.angle);
}

/// The axis and angle of a unit quaternion: θ = 2 atan2(|v|, w) ∈ [0, π] after choosing the sign
/// with w ≥ 0 (accurate at every angle), axis v / |v|; the identity gives axis (0, 0, 1), angle 0
/// (as to_axis_angle of a matrix). Precondition: q unit (`quaternion_must_be_unit`).
template <std::floating_point T>
[[nodiscard]] constexpr axis_angle<T> to_axis_angle(const quat<T>& q) noexcept {
    CXFORM_EXPECTS(is_unit(q), quaternion_must_be_unit);
    const quat<T> p = q.w < T(0) ? -q : q;
    const T v = length(vector_part(p));
    if (!(v > T(0))) return {{T(0), T(0), T(1)}, radians(T(0))};
    return {{p.x / v, p.y / v, p.z / v}, radians(T(2) * cxform::atan2(v, p.w))};
}

/// v rotated by the unit quaternion q: the vector part of q [0, v] q⁻¹ (book §8.5.7), evaluated
/// as v + w t + q_v × t with t = 2 q_v × v. Agrees with v * to_matrix(q) to a few ε |v|.
/// Precondition: q unit (`quaternion_must_be_unit`).
template <std::floating_point T>
[[nodiscard]] constexpr vec<T, 3> rotate(const vec<T, 3>& v, const quat<T>& q) noexcept {
    CXFORM_EXPECTS(is_unit(q), quaternion_must_be_unit);
    const T vx = v.elems[0], vy = v.elems[1], vz = v.elems[2];
    const T tx = T(2) * (CXFORM_MUL(q.y, vz) - CXFORM_MUL(q.z, vy)),
            ty = T(2) * (CXFORM_MUL(q.z, vx) - CXFORM_MUL(q.x, vz)),
            tz = T(2) * (CXFORM_MUL(q.x, vy) - CXFORM_MUL(q.y, vx));
    return {vx + CXFORM_MUL(q.w, tx) + (CXFORM_MUL(q.y, tz) - CXFORM_MUL(q.z, ty)),
            vy + CXFORM_MUL(q.w, ty) + (CXFORM_MUL(q.z, tx) - CXFORM_MUL(q.x, tz)),
            vz + CXFORM_MUL(q.w, tz) + (CXFORM_MUL(q.x, ty) - CXFORM_MUL(q.y, tx))};
}

}  // namespace cxform


CXFORM_FP_END
