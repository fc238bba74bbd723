// cxform — scale: along the cardinal axes (book §5.2.1) and along an arbitrary axis (§5.2.2).
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <cstddef>
#include <optional>

#include "classify.hpp"
#include "config.hpp"
#include "detail/preconditions.hpp"
#include "mat.hpp"
#include "scalar.hpp"
#include "structure.hpp"
#include "vec.hpp"

CXFORM_FP_BEGIN

namespace cxform {

/// Structure of a 2D cardinal scale: diagonal.
inline constexpr pattern<2, 2> scale2_pattern = pattern_from<2, 2>("g0 0g");
/// Structure of a 3D cardinal scale: diagonal.
inline constexpr pattern<3, 3> scale3_pattern = pattern_from<3, 3>("g00 0g0 00g");

/// The type of a 2D / 3D cardinal scale: a diagonal structured_mat storing only kx, ky (, kz).
template <scalar T>
using scale2_mat = structured_mat<T, 2, 2, scale2_pattern>;
template <scalar T>
using scale3_mat = structured_mat<T, 3, 3, scale3_pattern>;

/// Scale along the cardinal axes, 2D (book §5.2.1: S(kx, ky) = [[kx, 0], [0, ky]]); row vectors,
/// v' = v S = (kx x, ky y). Exact for any scalar (no arithmetic). Negative factors reflect.
template <scalar T>
[[nodiscard]] constexpr scale2_mat<T> scale(const T& kx, const std::type_identity_t<T>& ky) noexcept {
    return scale2_mat<T>{{kx, ky}};
}

/// Scale along the cardinal axes, 3D (book §5.2.1: S(kx, ky, kz) = diag(kx, ky, kz)).
template <scalar T>
[[nodiscard]] constexpr scale3_mat<T> scale(const T& kx, const std::type_identity_t<T>& ky,
                                            const std::type_identity_t<T>& kz) noexcept {
    return scale3_mat<T>{{kx, ky, kz}};
}

/// Uniform scale by k in N = 2 or 3 dimensions (book §5.2.1: every axis by the same k):
/// `uniform_scale<3>(2.0)` == scale(2.0, 2.0, 2.0).
template <std::size_t N, scalar T>
    requires(N == 2 || N == 3)
[[nodiscard]] constexpr auto uniform_scale(const T& k) noexcept {
    if constexpr (N == 2) {
        return scale(k, k);
    } else {
        return scale(k, k, k);
    }
}


namespace detail {
// S(n, k) = I + (k − 1) n nᵀ (book §5.2.2), without the unit-length check, as one expression per
// entry. The diagonal is evaluated as k n_i² + (1 − n_i²), which is exactly 1 for n_i = 0 and
// exactly k for n_i = ±1 (1 + (k − 1) n_i² is not: 1 + (k − 1) rounds), so the cardinal axes
// give the cardinal scales bit for bit; the off-diagonal (k − 1) n_i n_j is 0 when n_i or n_j is.
template <scalar T>
constexpr mat<T, 2, 2> scale_along(const vec<T, 2>& n, const T& k) noexcept {
    const T x = n.elems[0], y = n.elems[1], a = k - T(1), xx = CXFORM_MUL(x, x),
            yy = CXFORM_MUL(y, y), axy = CXFORM_MUL(CXFORM_MUL(a, x), y);
    return {{{CXFORM_MUL(k, xx) + (T(1) - xx), axy},
             {axy, CXFORM_MUL(k, yy) + (T(1) - yy)}}};
}
template <scalar T>
constexpr mat<T, 3, 3> scale_along(const vec<T, 3>& n, const T& k) noexcept {
    const T x = n.elems[0], y = n.elems[1], z = n.elems[2], a = k - T(1),
            xx = CXFORM_MUL(x, x), yy = CXFORM_MUL(y, y),
            zz = CXFORM_MUL(z, z), ax = CXFORM_MUL(a, x),
            axy = CXFORM_MUL(ax, y), axz = CXFORM_MUL(ax, z),
            ayz = CXFORM_MUL(CXFORM_MUL(a, y), z);
    return {{{CXFORM_MUL(k, xx) + (T(1) - xx), axy, axz},
             {axy, CXFORM_MUL(k, yy) + (T(1) - yy), ayz},
             {axz, ayz, CXFORM_MUL(k, zz) + (T(1) - zz)}}};
}
}  // namespace detail


/// Scale by k along the unit axis n (book §5.2.2, 2D and 3D):
/// S(n, k) = I + (k − 1) n nᵀ, so n ↦ k n and vectors perpendicular to n are unchanged; det = k.
/// Symmetric, so the row- and column-vector conventions give the same matrix. Dense.
/// Precondition: |n|² within unit_length_tolerance<T> (4 ε) of 1; in a constant expression a
/// violation is the compile error `axis_must_be_unit_length`, at run time a checked precondition.
/// Untrusted axes: try_scale. Accuracy: each entry within (|k| + 1) · 2 ε (absolute) of the exact
/// value for the given n (for |n| ≤ 1).
template <scalar T, std::size_t N>
    requires((N == 2 || N == 3) && std::totally_ordered<T>)
[[nodiscard]] constexpr mat<T, N, N> scale(const vec<T, N>& n,
                                           const std::type_identity_t<T>& k) noexcept {
    CXFORM_EXPECTS(is_unit_length(n), axis_must_be_unit_length);
    return detail::scale_along(n, k);
}

/// S(normalize(axis), k) for an untrusted axis, or nullopt when the axis is zero or not finite
/// (a huge or tiny but finite axis is scaled by a power of two first, and works). Never traps.
template <field_scalar T, std::size_t N>
    requires((N == 2 || N == 3) && std::totally_ordered<T>)
[[nodiscard]] constexpr std::optional<mat<T, N, N>> try_scale(
    const vec<T, N>& axis, const std::type_identity_t<T>& k) noexcept {
    const auto n = try_normalize(axis);
    if (!n) return std::nullopt;
    return detail::scale_along(*n, k);
}

}  // namespace cxform

CXFORM_FP_END
