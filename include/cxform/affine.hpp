// cxform — affine<T, N>: a linear transform followed by a translation, in the book's row-vector
// convention (homogeneous form: the linear part in the upper-left block, the translation in the
// bottom row). translation(), composition with any matrix_like, inverse, rigid_inverse,
// transform_point / transform_direction.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <concepts>
#include <cstddef>
#include <limits>
#include <optional>

#include "classify.hpp"
#include "config.hpp"
#include "detail/preconditions.hpp"
#include "mat.hpp"
#include "scalar.hpp"
#include "vec.hpp"

CXFORM_DECLARE_VIOLATION(not_an_affine_matrix)
CXFORM_DECLARE_VIOLATION(linear_part_must_be_orthonormal)

CXFORM_FP_BEGIN

namespace cxform {

/// An affine transform of N-dimensional points: p' = p * linear + translation (row vectors, the
/// book's convention), i.e. the (N+1)×(N+1) homogeneous matrix
///     [ linear  0 ]
///     [ t       1 ]
/// with the translation t in the bottom row. `p * A * B` applies A first. An aggregate and a
/// structural type: `affine<double, 3>{identity<double, 3>(), {1.0, 2.0, 3.0}}`.
/// It models matrix_like as its homogeneous matrix, so a homogeneous row vector (x, y, z, 1)
/// times it and `determinant`, `transpose`, `operator<<` work as for the dense (N+1)×(N+1) form.
template <scalar T, std::size_t N>
    requires(N > 0)
struct affine {
    using value_type = T;
    static constexpr std::size_t dimension = N;
    static constexpr std::size_t row_count = N + 1;
    static constexpr std::size_t col_count = N + 1;

    mat<T, N, N> linear;     ///< the linear part (rows: images of the basis vectors)
    vec<T, N> translation;   ///< added after the linear part

    /// The homogeneous (N+1)×(N+1) matrix, translation in the bottom row.
    [[nodiscard]] constexpr mat<T, N + 1, N + 1> dense() const noexcept {
        mat<T, N + 1, N + 1> h{};
        for (std::size_t i = 0; i < N; ++i) {
            for (std::size_t j = 0; j < N; ++j) h.rows[i].elems[j] = linear.rows[i].elems[j];
            h.rows[i].elems[N] = T(0);
            h.rows[N].elems[i] = translation.elems[i];
        }
        h.rows[N].elems[N] = T(1);
        return h;
    }

    /// Exact equality of linear part and translation (IEEE ==).
    friend constexpr bool operator==(const affine&, const affine&) noexcept = default;
};

using affine2f = affine<float, 2>;
using affine3f = affine<float, 3>;
using affine2d = affine<double, 2>;
using affine3d = affine<double, 3>;

/// True for every affine<T, N>.
template <class A>
inline constexpr bool is_affine_v = false;
template <class T, std::size_t N>
inline constexpr bool is_affine_v<affine<T, N>> = true;

/// The identity affine transform.
template <scalar T, std::size_t N>
[[nodiscard]] constexpr affine<T, N> affine_identity() noexcept {
    return {identity<T, N>(), zero_vec<T, N>()};
}

/// Translation by t: p' = p + t (directions are unchanged).
template <scalar T, std::size_t N>
[[nodiscard]] constexpr affine<T, N> translation(const vec<T, N>& t) noexcept {
    return {identity<T, N>(), t};
}

/// Translation by (x, y) or (x, y, z): `translation(1.0, 0.0, 0.0)`.
template <scalar T, std::same_as<T>... U>
    requires(sizeof...(U) >= 1)
[[nodiscard]] constexpr affine<T, 1 + sizeof...(U)> translation(const T& x, const U&... rest) noexcept {
    return translation(vec<T, 1 + sizeof...(U)>{x, rest...});
}

/// Any N×N matrix_like (a chapter-5 transform, dense or structured) as the affine transform with
/// that linear part and no translation.
template <matrix_like M>
    requires(M::row_count == M::col_count)
[[nodiscard]] constexpr affine<typename M::value_type, M::row_count> to_affine(const M& m) noexcept {
    using T = typename M::value_type;
    return {dense(m), zero_vec<T, M::row_count>()};
}

/// An affine transform is its own affine form.
template <scalar T, std::size_t N>
[[nodiscard]] constexpr affine<T, N> to_affine(const affine<T, N>& a) noexcept {
    return a;
}

/// The affine transform held by a homogeneous (N+1)×(N+1) matrix in the row-vector convention
/// (translation in the bottom row), or nullopt when its last column is not exactly
/// (0, ..., 0, 1) (a perspective matrix is not affine).
template <scalar T, std::size_t N1>
    requires(N1 >= 2)
[[nodiscard]] constexpr std::optional<affine<T, N1 - 1>> try_affine_from_homogeneous(
    const mat<T, N1, N1>& h) noexcept {
    constexpr std::size_t N = N1 - 1;
    affine<T, N> a{};
    for (std::size_t i = 0; i < N1; ++i)
        if (!detail::exactly_equal(h.rows[i].elems[N], T(i == N ? 1 : 0))) return std::nullopt;
    for (std::size_t i = 0; i < N; ++i) {
        for (std::size_t j = 0; j < N; ++j) a.linear.rows[i].elems[j] = h.rows[i].elems[j];
        a.translation.elems[i] = h.rows[N].elems[i];
    }
    return a;
}

/// The affine transform held by a homogeneous (N+1)×(N+1) matrix in the row-vector convention.
/// Precondition: its last column is (0, ..., 0, 1) exactly (`not_an_affine_matrix` otherwise;
/// a perspective matrix is not affine). Untrusted input: try_affine_from_homogeneous.
template <scalar T, std::size_t N1>
    requires(N1 >= 2)
[[nodiscard]] constexpr affine<T, N1 - 1> affine_from_homogeneous(const mat<T, N1, N1>& h) noexcept {
    const auto a = try_affine_from_homogeneous(h);
    CXFORM_EXPECTS(a.has_value(), not_an_affine_matrix);
    return a.has_value() ? *a : affine<T, N1 - 1>{};
}

/// Composition: p * (a * b) == (p * a) * b, so a applies first. Linear part a.L b.L, translation
/// a.t b.L + b.t.
template <scalar T, std::size_t N>
[[nodiscard]] constexpr affine<T, N> operator*(const affine<T, N>& a, const affine<T, N>& b) noexcept {
    return {a.linear * b.linear, a.translation * b.linear + b.translation};
}

/// Affine then linear: any N×N matrix_like m (rotation, scale, shear, projection, reflection,
/// dense or structured) applied after a; the translation is transformed too.
template <scalar T, std::size_t N, matrix_like M>
    requires(M::row_count == N && M::col_count == N && std::same_as<typename M::value_type, T>)
[[nodiscard]] constexpr affine<T, N> operator*(const affine<T, N>& a, const M& m) noexcept {
    return {a.linear * m, a.translation * m};
}

/// Linear then affine: m applied first, then a.
template <matrix_like M, scalar T, std::size_t N>
    requires(M::row_count == N && M::col_count == N && std::same_as<typename M::value_type, T>)
[[nodiscard]] constexpr affine<T, N> operator*(const M& m, const affine<T, N>& a) noexcept {
    return {m * a.linear, a.translation};
}

/// The image of the point p: p * linear + translation.
template <scalar T, std::size_t N>
[[nodiscard]] constexpr vec<T, N> transform_point(const vec<T, N>& p, const affine<T, N>& a) noexcept {
    return p * a.linear + a.translation;
}

/// The image of the direction (displacement) d: d * linear. Translation does not move directions.
template <scalar T, std::size_t N>
[[nodiscard]] constexpr vec<T, N> transform_direction(const vec<T, N>& d,
                                                      const affine<T, N>& a) noexcept {
    return d * a.linear;
}

/// Inverse of a general affine transform: linear part L⁻¹ (classical adjoint, mat.hpp's inverse),
/// translation −t L⁻¹. Precondition: L is not singular (`matrix_is_singular`). Untrusted input:
/// try_inverse.
template <field_scalar T, std::size_t N>
[[nodiscard]] constexpr affine<T, N> inverse(const affine<T, N>& a) noexcept {
    const mat<T, N, N> li = inverse(a.linear);
    return {li, -(a.translation * li)};
}

/// Inverse, or nullopt when the linear part is singular or not finite, or the translation is not
/// finite.
template <field_scalar T, std::size_t N>
[[nodiscard]] constexpr std::optional<affine<T, N>> try_inverse(const affine<T, N>& a) noexcept {
    if (!is_finite(a.translation)) return std::nullopt;
    const auto li = try_inverse(a.linear);
    if (!li) return std::nullopt;
    return affine<T, N>{*li, -(a.translation * *li)};
}

/// True when the linear part is orthonormal (L Lᵀ = I): is_orthogonal(a.linear, tolerance) of
/// classify.hpp, with its default tolerance orthogonal_tolerance<T, N> (8·N ε per entry of L Lᵀ −
/// I). A rotation or reflection, so `rigid_inverse` applies. False, never a compile error, for
/// NaN or infinite entries.
template <field_scalar T, std::size_t N>
[[nodiscard]] constexpr bool is_rigid(const affine<T, N>& a,
                                      const std::type_identity_t<T>& tolerance =
                                          orthogonal_tolerance<T, N>) noexcept {
    return is_orthogonal(a.linear, tolerance);
}

/// Inverse of a rigid transform (orthonormal linear part: rotations, reflections, translations):
/// Lᵀ and −t Lᵀ — a transpose and one vector product, no determinant or division.
/// Precondition: is_rigid(a) (`linear_part_must_be_orthonormal`).
template <field_scalar T, std::size_t N>
[[nodiscard]] constexpr affine<T, N> rigid_inverse(const affine<T, N>& a) noexcept {
    CXFORM_EXPECTS(is_rigid(a), linear_part_must_be_orthonormal);
    const mat<T, N, N> lt = transpose(a.linear);
    return {lt, -(a.translation * lt)};
}

}  // namespace cxform

CXFORM_FP_END
