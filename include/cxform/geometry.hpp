// cxform — typed geometry: point<T, N>, direction<T, N>, normal<T, N>, each transformed the way
// its meaning requires (points by the whole affine transform, directions by its linear part,
// normals by the inverse transpose of the linear part, re-normalised).
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <concepts>
#include <cstddef>

#include "affine.hpp"
#include "config.hpp"
#include "detail/preconditions.hpp"
#include "mat.hpp"
#include "scalar.hpp"
#include "vec.hpp"

CXFORM_FP_BEGIN

namespace cxform {

namespace detail {
/// The storage and access shared by point, direction and normal (a distinct type each, so that
/// a transform cannot treat one as another).
template <class Derived, scalar T, std::size_t N>
struct geometric_vector {
    using value_type = T;
    static constexpr std::size_t size_v = N;

    vec<T, N> coords{};  ///< the coordinates (row vector)

    [[nodiscard]] constexpr T& operator[](std::size_t i) noexcept { return coords[i]; }
    [[nodiscard]] constexpr const T& operator[](std::size_t i) const noexcept { return coords[i]; }
    [[nodiscard]] static constexpr std::size_t size() noexcept { return N; }

    friend constexpr bool operator==(const geometric_vector&, const geometric_vector&) noexcept = default;
};

/// Coordinates accepted by the N-argument constructors: T itself, or an integer (exact for the
/// small integers of hand-written data; wider ones convert as static_cast<T> does).
template <class U, class T>
concept coordinate_argument = std::same_as<U, T> || std::integral<U>;
}  // namespace detail

/// A location in N-dimensional space. Transformed by the whole affine transform (translation
/// included): `p * A` is transform_point(p, A). Structural: usable as a template argument where
/// T is.
template <scalar T, std::size_t N>
struct point : detail::geometric_vector<point<T, N>, T, N> {
    constexpr point() noexcept = default;
    constexpr explicit point(const vec<T, N>& v) noexcept
        : detail::geometric_vector<point<T, N>, T, N>{v} {}
    template <detail::coordinate_argument<T>... U>
        requires(sizeof...(U) == N)
    constexpr point(const U&... xs) noexcept
        : detail::geometric_vector<point<T, N>, T, N>{{static_cast<T>(xs)...}} {}
    friend constexpr bool operator==(const point&, const point&) noexcept = default;
};

/// A displacement or tangent: transformed by the linear part only (translation ignored).
template <scalar T, std::size_t N>
struct direction : detail::geometric_vector<direction<T, N>, T, N> {
    constexpr direction() noexcept = default;
    constexpr explicit direction(const vec<T, N>& v) noexcept
        : detail::geometric_vector<direction<T, N>, T, N>{v} {}
    template <detail::coordinate_argument<T>... U>
        requires(sizeof...(U) == N)
    constexpr direction(const U&... xs) noexcept
        : detail::geometric_vector<direction<T, N>, T, N>{{static_cast<T>(xs)...}} {}
    friend constexpr bool operator==(const direction&, const direction&) noexcept = default;
};

/// A surface normal (unit length expected, not enforced on construction). Transformed by the
/// inverse transpose of the linear part and re-normalised, so it stays perpendicular to the
/// transformed surface under non-uniform scale and shear, and keeps pointing to the same side
/// (outward stays outward, also for reflections).
template <scalar T, std::size_t N>
struct normal : detail::geometric_vector<normal<T, N>, T, N> {
    constexpr normal() noexcept = default;
    constexpr explicit normal(const vec<T, N>& v) noexcept
        : detail::geometric_vector<normal<T, N>, T, N>{v} {}
    template <detail::coordinate_argument<T>... U>
        requires(sizeof...(U) == N)
    constexpr normal(const U&... xs) noexcept
        : detail::geometric_vector<normal<T, N>, T, N>{{static_cast<T>(xs)...}} {}
    friend constexpr bool operator==(const normal&, const normal&) noexcept = default;
};

template <class T, class... U>
point(T, U...) -> point<T, 1 + sizeof...(U)>;
template <class T, class... U>
direction(T, U...) -> direction<T, 1 + sizeof...(U)>;
template <class T, class... U>
normal(T, U...) -> normal<T, 1 + sizeof...(U)>;

using point2f = point<float, 2>;
using point3f = point<float, 3>;
using point2d = point<double, 2>;
using point3d = point<double, 3>;
using direction2f = direction<float, 2>;
using direction3f = direction<float, 3>;
using direction2d = direction<double, 2>;
using direction3d = direction<double, 3>;
using normal2f = normal<float, 2>;
using normal3f = normal<float, 3>;
using normal2d = normal<double, 2>;
using normal3d = normal<double, 3>;

/// The matrix that maps normals under a transform with linear part L: the inverse transpose
/// (L⁻¹)ᵀ up to a positive factor. Computed as the cofactor matrix of L times sign(det L) — no
/// division, since the transformed normal is re-normalised anyway. Precondition: L is not
/// singular (`matrix_is_singular`: a projection has no normal transform).
template <scalar T, std::size_t N>
[[nodiscard]] constexpr mat<T, N, N> normal_matrix(const mat<T, N, N>& l) noexcept {
    const T det = determinant(l);
    CXFORM_EXPECTS(!detail::exactly_equal(det, T(0)), matrix_is_singular);
    mat<T, N, N> c = transpose(detail::adjugate(l));  // cofactors: det · (L⁻¹)ᵀ
    if (det < T(0)) c = -c;
    return c;
}

/// normal_matrix of an affine transform's linear part (the translation does not affect normals).
template <scalar T, std::size_t N>
[[nodiscard]] constexpr mat<T, N, N> normal_matrix(const affine<T, N>& a) noexcept {
    return normal_matrix(a.linear);
}

/// Transforms a point: p * linear + translation.
template <scalar T, std::size_t N>
[[nodiscard]] constexpr point<T, N> transform_point(const point<T, N>& p, const affine<T, N>& a) noexcept {
    return point<T, N>(transform_point(p.coords, a));
}

/// Transforms a direction: d * linear.
template <scalar T, std::size_t N>
[[nodiscard]] constexpr direction<T, N> transform_direction(const direction<T, N>& d,
                                                            const affine<T, N>& a) noexcept {
    return direction<T, N>(d.coords * a.linear);
}

/// Applies a normal matrix (see normal_matrix) to n and re-normalises. Precondition: the image is
/// non-zero (`vector_must_be_nonzero`). Use this form to transform many normals by one transform.
template <field_scalar T, std::size_t N>
[[nodiscard]] constexpr normal<T, N> apply_normal_matrix(const normal<T, N>& n,
                                                         const mat<T, N, N>& nm) noexcept {
    return normal<T, N>(normalize(n.coords * nm));
}

/// Transforms a normal: n (L⁻¹)ᵀ, re-normalised to unit length. Preconditions: L not singular,
/// n non-zero.
template <field_scalar T, std::size_t N>
[[nodiscard]] constexpr normal<T, N> transform_normal(const normal<T, N>& n, const affine<T, N>& a) noexcept {
    return apply_normal_matrix(n, normal_matrix(a));
}

/// `p * A`: the point transformed by A (translation included); `p * A * B` applies A first.
template <scalar T, std::size_t N>
[[nodiscard]] constexpr point<T, N> operator*(const point<T, N>& p, const affine<T, N>& a) noexcept {
    return transform_point(p, a);
}
/// `d * A`: the direction transformed by A's linear part.
template <scalar T, std::size_t N>
[[nodiscard]] constexpr direction<T, N> operator*(const direction<T, N>& d,
                                                  const affine<T, N>& a) noexcept {
    return transform_direction(d, a);
}
/// `n * A`: the normal transformed by A's inverse transpose, re-normalised.
template <field_scalar T, std::size_t N>
[[nodiscard]] constexpr normal<T, N> operator*(const normal<T, N>& n, const affine<T, N>& a) noexcept {
    return transform_normal(n, a);
}

/// `p * M`, `d * M`, `n * M` for an N×N linear transform (any matrix_like: the chapter-5
/// transforms). A point and a direction both map by M; a normal by M's inverse transpose.
template <scalar T, std::size_t N, matrix_like M>
    requires(M::row_count == N && M::col_count == N && std::same_as<typename M::value_type, T>)
[[nodiscard]] constexpr point<T, N> operator*(const point<T, N>& p, const M& m) noexcept {
    return point<T, N>(p.coords * m);
}
template <scalar T, std::size_t N, matrix_like M>
    requires(M::row_count == N && M::col_count == N && std::same_as<typename M::value_type, T>)
[[nodiscard]] constexpr direction<T, N> operator*(const direction<T, N>& d, const M& m) noexcept {
    return direction<T, N>(d.coords * m);
}
template <field_scalar T, std::size_t N, matrix_like M>
    requires(M::row_count == N && M::col_count == N && std::same_as<typename M::value_type, T>)
[[nodiscard]] constexpr normal<T, N> operator*(const normal<T, N>& n, const M& m) noexcept {
    return apply_normal_matrix(n, normal_matrix(dense(m)));
}

/// Point − point is a direction; point ± direction is a point.
template <scalar T, std::size_t N>
[[nodiscard]] constexpr direction<T, N> operator-(const point<T, N>& a, const point<T, N>& b) noexcept {
    return direction<T, N>(a.coords - b.coords);
}
template <scalar T, std::size_t N>
[[nodiscard]] constexpr point<T, N> operator+(const point<T, N>& p, const direction<T, N>& d) noexcept {
    return point<T, N>(p.coords + d.coords);
}
template <scalar T, std::size_t N>
[[nodiscard]] constexpr point<T, N> operator-(const point<T, N>& p, const direction<T, N>& d) noexcept {
    return point<T, N>(p.coords - d.coords);
}

/// True for point, direction and normal respectively.
template <class X>
inline constexpr bool is_point_v = false;
template <class T, std::size_t N>
inline constexpr bool is_point_v<point<T, N>> = true;
template <class X>
inline constexpr bool is_direction_v = false;
template <class T, std::size_t N>
inline constexpr bool is_direction_v<direction<T, N>> = true;
template <class X>
inline constexpr bool is_normal_v = false;
template <class T, std::size_t N>
inline constexpr bool is_normal_v<normal<T, N>> = true;

}  // namespace cxform

CXFORM_FP_END
