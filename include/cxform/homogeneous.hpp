// cxform — 4×4 homogeneous coordinates (book §6.4): embedding 3×3 transforms and affine ones,
// points (w = 1) versus directions (w = 0), and the division by w back to 3D.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <cstddef>
#include <optional>

#include "affine.hpp"
#include "config.hpp"
#include "detail/preconditions.hpp"
#include "mat.hpp"
#include "scalar.hpp"
#include "vec.hpp"

/// A homogeneous point's w (the divisor back to 3D) was zero or not finite: a direction, or a
/// point at infinity, has no 3D position.
CXFORM_DECLARE_VIOLATION(homogeneous_w_must_be_nonzero)

CXFORM_FP_BEGIN

namespace cxform {

/// The (N+1)×(N+1) homogeneous matrix of an N×N linear transform m (any matrix_like: a chapter-5
/// transform, a to_matrix(q), dense or structured), row vectors (book §6.4.2):
///     [ m  0 ]
///     [ 0  1 ]
/// so (p, 1) * to_homogeneous(m) == (p * m, 1). Exact (copies only).
template <matrix_like M>
    requires(M::row_count == M::col_count)
[[nodiscard]] constexpr mat<typename M::value_type, M::row_count + 1, M::row_count + 1> to_homogeneous(
    const M& m) noexcept {
    return to_affine(m).dense();
}

/// The homogeneous matrix of an affine transform: linear part upper left, translation in the
/// bottom row (book §6.4.3, row vectors): (p, 1) * to_homogeneous(a) == (transform_point(p, a), 1).
template <scalar T, std::size_t N>
[[nodiscard]] constexpr mat<T, N + 1, N + 1> to_homogeneous(const affine<T, N>& a) noexcept {
    return a.dense();
}

/// The homogeneous form of a point: (p, 1). Translations move it (book §6.4.1).
template <scalar T, std::size_t N>
[[nodiscard]] constexpr vec<T, N + 1> homogeneous_point(const vec<T, N>& p) noexcept {
    vec<T, N + 1> r{};
    for (std::size_t i = 0; i < N; ++i) r.elems[i] = p.elems[i];
    r.elems[N] = T(1);
    return r;
}

/// The homogeneous form of a direction (displacement): (d, 0). Translations leave it unchanged;
/// a perspective matrix sends it to a point at infinity's image.
template <scalar T, std::size_t N>
[[nodiscard]] constexpr vec<T, N + 1> homogeneous_direction(const vec<T, N>& d) noexcept {
    vec<T, N + 1> r{};
    for (std::size_t i = 0; i < N; ++i) r.elems[i] = d.elems[i];
    r.elems[N] = T(0);
    return r;
}

/// The N-D point of a homogeneous (N+1)-vector: (x/w, y/w, z/w) (book §6.4.1, the projection
/// back onto the w = 1 hyperplane). Exact when w == 1. Precondition: w non-zero and finite
/// (`homogeneous_w_must_be_nonzero`); untrusted input: try_from_homogeneous.
template <field_scalar T, std::size_t N1>
    requires(N1 >= 2)
[[nodiscard]] constexpr vec<T, N1 - 1> from_homogeneous(const vec<T, N1>& h) noexcept {
    const T w = h.elems[N1 - 1];
    CXFORM_EXPECTS((w < T(0) || w > T(0)) && is_finite(w), homogeneous_w_must_be_nonzero);
    vec<T, N1 - 1> r{};
    const bool one = w <= T(1) && w >= T(1);  // keep the bits when w is exactly 1
    for (std::size_t i = 0; i + 1 < N1; ++i) r.elems[i] = one ? h.elems[i] : h.elems[i] / w;
    return r;
}

/// from_homogeneous(h), or nullopt when w is zero or not finite.
template <field_scalar T, std::size_t N1>
    requires(N1 >= 2)
[[nodiscard]] constexpr std::optional<vec<T, N1 - 1>> try_from_homogeneous(const vec<T, N1>& h) noexcept {
    const T w = h.elems[N1 - 1];
    if (!((w < T(0) || w > T(0)) && is_finite(w))) return std::nullopt;
    return from_homogeneous(h);
}

/// The image of the point p under a homogeneous (N+1)×(N+1) matrix (affine or projective):
/// from_homogeneous((p, 1) * m). For an affine m (last column (0, ..., 0, 1)) this is
/// transform_point(p, affine) bit for bit. Precondition: the image's w is non-zero
/// (`homogeneous_w_must_be_nonzero`: p lies on the camera plane of a perspective m).
template <field_scalar T, std::size_t N, matrix_like M>
    requires(M::row_count == N + 1 && M::col_count == N + 1 && std::same_as<typename M::value_type, T>)
[[nodiscard]] constexpr vec<T, N> transform_point(const vec<T, N>& p, const M& m) noexcept {
    return from_homogeneous(homogeneous_point(p) * m);
}

/// The image of the direction d under a homogeneous matrix: the first N components of
/// (d, 0) * m (translation does not act on directions). For a projective m the result is the
/// direction's homogeneous image without the w it acquires; use homogeneous_direction(d) * m
/// for the full 4-vector.
template <scalar T, std::size_t N, matrix_like M>
    requires(M::row_count == N + 1 && M::col_count == N + 1 && std::same_as<typename M::value_type, T>)
[[nodiscard]] constexpr vec<T, N> transform_direction(const vec<T, N>& d, const M& m) noexcept {
    const vec<T, N + 1> h = homogeneous_direction(d) * m;
    vec<T, N> r{};
    for (std::size_t i = 0; i < N; ++i) r.elems[i] = h.elems[i];
    return r;
}

}  // namespace cxform

CXFORM_FP_END
