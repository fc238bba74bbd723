// cxform — decomposing an affine transform into translation, rotation (a quaternion), scale and
// shear, composing those back (glTF's TRS), and the inverse of a TRS composition.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <concepts>
#include <optional>

#include "affine.hpp"
#include "config.hpp"
#include "detail/preconditions.hpp"
#include "mat.hpp"
#include "math/sqrt.hpp"
#include "quat.hpp"
#include "scalar.hpp"
#include "vec.hpp"

/// decompose() met a linear part with negative determinant (a reflection) and the caller did
/// not pass reflections::allow.
CXFORM_DECLARE_VIOLATION(matrix_has_reflection)

CXFORM_FP_BEGIN

namespace cxform {

/// Whether decompose may fold a reflection into a negative scale.
enum class reflections { forbid, allow };

/// Translation, rotation, scale: the affine transform p' = ((p * diag(scale)) * R(rotation)) +
/// translation, row vectors — scale first, then rotate, then translate (glTF's TRS node,
/// column-vector M = T R S).
template <std::floating_point T>
struct trs {
    vec<T, 3> translation;
    quat<T> rotation;
    vec<T, 3> scale;
};

/// A TRS with shear: p' = p * H * diag(scale) * R + translation, where
/// H = [[1, 0, 0], [xy, 1, 0], [xz, yz, 1]] (row vectors: x' = x + xy y + xz z, y' = y + yz z,
/// the book's shears H_x, H_y composed) applies first.
template <std::floating_point T>
struct trs_shear {
    vec<T, 3> translation;
    quat<T> rotation;
    vec<T, 3> scale;
    T xy;
    T xz;
    T yz;
};

/// The affine transform of a TRS: linear part diag(scale) * to_matrix(rotation), translation as is.
/// Precondition: rotation unit (`quaternion_must_be_unit`).
template <std::floating_point T>
[[nodiscard]] constexpr affine<T, 3> to_affine(const trs<T>& d) noexcept {
    mat<T, 3, 3> l = to_matrix(d.rotation);
    for (std::size_t i = 0; i < 3; ++i) l.rows[i] = d.scale.elems[i] * l.rows[i];
    return {l, d.translation};
}

/// The affine transform of a TRS with shear: H * diag(scale) * to_matrix(rotation), translation.
template <std::floating_point T>
[[nodiscard]] constexpr affine<T, 3> to_affine(const trs_shear<T>& d) noexcept {
    const mat<T, 3, 3> h{{{T(1), T(0), T(0)}, {d.xy, T(1), T(0)}, {d.xz, d.yz, T(1)}}};
    return {h * to_affine(trs<T>{d.translation, d.rotation, d.scale}).linear, d.translation};
}

/// The inverse of a TRS composition, as an affine transform (it is not a TRS unless the scale is
/// uniform): linear part R⁻¹ diag(1/scale) = R(rotation)ᵀ diag(1/s), translation −t of that.
/// No general matrix inverse: a transpose and three divisions. Precondition: rotation unit, every
/// scale non-zero (`matrix_is_singular`).
template <std::floating_point T>
[[nodiscard]] constexpr affine<T, 3> inverse(const trs<T>& d) noexcept {
    CXFORM_EXPECTS(d.scale.elems[0] < T(0) || d.scale.elems[0] > T(0), matrix_is_singular);
    CXFORM_EXPECTS(d.scale.elems[1] < T(0) || d.scale.elems[1] > T(0), matrix_is_singular);
    CXFORM_EXPECTS(d.scale.elems[2] < T(0) || d.scale.elems[2] > T(0), matrix_is_singular);
    mat<T, 3, 3> l = transpose(to_matrix(d.rotation));
    for (auto& row : l.rows)
        for (std::size_t j = 0; j < 3; ++j) row.elems[j] = row.elems[j] / d.scale.elems[j];
    return {l, -(d.translation * l)};
}

namespace detail {
template <class T>
struct decomposed {
    trs_shear<T> value;
    int error;  // 0 ok, 1 singular or not finite, 2 reflection not allowed
};
// Gram–Schmidt on the rows of L = H S R: s₀ = |r₀|, u₀ = r₀/s₀; r₁ − (r₁·u₀)u₀ gives s₁, u₁;
// r₂ minus its projections gives s₂, u₂. Then L = K R with K lower triangular
// [[s₀, 0, 0], [h₀₁, s₁, 0], [h₀₂, h₁₂, s₂]] = H diag(s), H's shears hᵢⱼ / sᵢ.
template <class T>
constexpr decomposed<T> decompose_affine(const affine<T, 3>& a, reflections allow) noexcept {
    for (const auto& row : a.linear.rows)
        if (!is_finite(row)) return {{}, 1};
    if (!is_finite(a.translation)) return {{}, 1};
    const vec<T, 3> r0 = a.linear.rows[0], r1 = a.linear.rows[1], r2 = a.linear.rows[2];
    // A row that loses all but 2^-(p/2) of its length to the projections is dependent: singular.
    constexpr T rel = T(1) / T(1 << (std::numeric_limits<T>::digits / 4)) / T(1 << (std::numeric_limits<T>::digits / 4));
    const T s0 = length(r0);
    if (!(s0 > T(0))) return {{}, 1};
    const vec<T, 3> u0 = r0 / s0;
    // Each projection is done twice ("twice is enough", Kahan–Parlett): one classical pass
    // leaves an orthogonality error of ε times the scale ratio, the second brings it to ε.
    T h01 = dot(r1, u0);
    vec<T, 3> p1 = r1 - h01 * u0;
    const T c01 = dot(p1, u0);
    h01 = h01 + c01;
    p1 = p1 - c01 * u0;
    const T s1 = length(p1);
    if (!(s1 > rel * length(r1))) return {{}, 1};
    const vec<T, 3> u1 = p1 / s1;
    T h02 = dot(r2, u0);
    vec<T, 3> q2 = r2 - h02 * u0;
    T h12 = dot(q2, u1);
    vec<T, 3> p2 = q2 - h12 * u1;
    const T c02 = dot(p2, u0);
    h02 = h02 + c02;
    p2 = p2 - c02 * u0;
    const T c12 = dot(p2, u1);
    h12 = h12 + c12;
    p2 = p2 - c12 * u1;
    T s2 = length(p2);
    if (!(s2 > rel * length(r2))) return {{}, 1};
    vec<T, 3> u2 = p2 / s2;
    // u₀, u₁, u₂ orthonormal: det = ±1; −1 is a reflection, folded into the z scale if allowed.
    if (dot(u2, cross(u0, u1)) < T(0)) {
        if (allow == reflections::forbid) return {{}, 2};
        s2 = -s2;
        u2 = -u2;
    }
    const mat<T, 3, 3> r{{u0, u1, u2}};
    // K = H diag(s): K₁₀ = H₁₀ s₀, K₂₀ = H₂₀ s₀, K₂₁ = H₂₁ s₁.
    return {{a.translation, normalize(matrix_to_quat(r)), {s0, s1, s2}, h01 / s0, h02 / s0, h12 / s1}, 0};
}
}  // namespace detail

/// An affine transform as translation + rotation (a unit quaternion, w ≥ 0) + scale + shear
/// (see trs_shear), by Gram–Schmidt on the rows of the linear part: to_affine(decompose_shear(a))
/// ≈ a (within ~8 ε relative per entry). Without shear the shear factors are 0 up to rounding.
/// A reflection (det < 0) is an error (`matrix_has_reflection`) unless reflections::allow, which
/// folds it into a negative z scale. A singular or non-finite linear part is `matrix_is_singular`.
/// Untrusted input: try_decompose_shear.
template <std::floating_point T>
[[nodiscard]] constexpr trs_shear<T> decompose_shear(const affine<T, 3>& a,
                                                     reflections allow = reflections::forbid) noexcept {
    const auto d = detail::decompose_affine(a, allow);
    CXFORM_EXPECTS(d.error != 1, matrix_is_singular);
    CXFORM_EXPECTS(d.error != 2, matrix_has_reflection);
    return d.value;
}

/// decompose_shear(a, allow), or nullopt on a singular, non-finite or (unless allowed) reflecting
/// linear part.
template <std::floating_point T>
[[nodiscard]] constexpr std::optional<trs_shear<T>> try_decompose_shear(
    const affine<T, 3>& a, reflections allow = reflections::forbid) noexcept {
    const auto d = detail::decompose_affine(a, allow);
    if (d.error != 0) return std::nullopt;
    return d.value;
}

/// An affine transform without shear as translation + rotation + scale (glTF TRS). The shear
/// that decompose_shear would find is dropped: for an affine with shear, to_affine(decompose(a))
/// is not a; check with decompose_shear when that matters. Errors as decompose_shear.
template <std::floating_point T>
[[nodiscard]] constexpr trs<T> decompose(const affine<T, 3>& a, reflections allow = reflections::forbid) noexcept {
    const trs_shear<T> d = decompose_shear(a, allow);
    return {d.translation, d.rotation, d.scale};
}

/// decompose(a, allow), or nullopt on failure.
template <std::floating_point T>
[[nodiscard]] constexpr std::optional<trs<T>> try_decompose(const affine<T, 3>& a,
                                                            reflections allow = reflections::forbid) noexcept {
    const auto d = try_decompose_shear(a, allow);
    if (!d) return std::nullopt;
    return trs<T>{d->translation, d->rotation, d->scale};
}

}  // namespace cxform

CXFORM_FP_END
