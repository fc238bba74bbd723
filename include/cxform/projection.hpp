// cxform — orthographic projection (book §5.3): onto the cardinal axes and planes, and onto the
// line or plane perpendicular to an arbitrary unit normal.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <cstddef>
#include <optional>

#include "config.hpp"
#include "detail/preconditions.hpp"
#include "mat.hpp"
#include "scalar.hpp"
#include "scale.hpp"
#include "structure.hpp"
#include "vec.hpp"

CXFORM_FP_BEGIN

namespace cxform {

/// Structures of the cardinal projections: constant matrices, nothing stored.
inline constexpr pattern<2, 2> projection_x_pattern = pattern_from<2, 2>("10 00");
inline constexpr pattern<2, 2> projection_y_pattern = pattern_from<2, 2>("00 01");
inline constexpr pattern<3, 3> projection_xy_pattern = pattern_from<3, 3>("100 010 000");
inline constexpr pattern<3, 3> projection_xz_pattern = pattern_from<3, 3>("100 000 001");
inline constexpr pattern<3, 3> projection_yz_pattern = pattern_from<3, 3>("000 010 001");

/// The types of the cardinal projections (as rotation_z_mat, scale3_mat): constant structured_mats.
template <scalar T>
using projection_x_mat = structured_mat<T, 2, 2, projection_x_pattern>;
template <scalar T>
using projection_y_mat = structured_mat<T, 2, 2, projection_y_pattern>;
template <scalar T>
using projection_xy_mat = structured_mat<T, 3, 3, projection_xy_pattern>;
template <scalar T>
using projection_xz_mat = structured_mat<T, 3, 3, projection_xz_pattern>;
template <scalar T>
using projection_yz_mat = structured_mat<T, 3, 3, projection_yz_pattern>;

/// P_x, projection onto the x axis in 2D (book §5.3.1: S([0, 1], 0) = [[1, 0], [0, 0]]):
/// v' = v P_x = (x, 0). A structured_mat with no stored entry; any scalar.
template <scalar T = double>
[[nodiscard]] constexpr projection_x_mat<T> projection_x() noexcept {
    return {};
}
/// P_y, projection onto the y axis in 2D (book §5.3.1: S([1, 0], 0) = [[0, 0], [0, 1]]).
template <scalar T = double>
[[nodiscard]] constexpr projection_y_mat<T> projection_y() noexcept {
    return {};
}
/// P_xy, projection onto the xy plane in 3D (book §5.3.1: S([0, 0, 1], 0), drops z).
template <scalar T = double>
[[nodiscard]] constexpr projection_xy_mat<T> projection_xy() noexcept {
    return {};
}
/// P_xz, projection onto the xz plane in 3D (book §5.3.1: S([0, 1, 0], 0), drops y).
template <scalar T = double>
[[nodiscard]] constexpr projection_xz_mat<T> projection_xz() noexcept {
    return {};
}
/// P_yz, projection onto the yz plane in 3D (book §5.3.1: S([1, 0, 0], 0), drops x).
template <scalar T = double>
[[nodiscard]] constexpr projection_yz_mat<T> projection_yz() noexcept {
    return {};
}

/// Orthographic projection onto the line (2D) or plane (3D) through the origin perpendicular to
/// the unit `normal` (book §5.3.2): P(n) = S(n, 0) = I − n nᵀ. Idempotent (P P = P)
/// and singular (det 0). Dense and symmetric. Precondition: |n|² within unit_length_tolerance<T>
/// (4 ε) of 1; in a constant expression a violation is the compile error
/// `normal_must_be_unit_length`, at run time a checked precondition. Untrusted normals:
/// try_projection. Accuracy: each entry within 2 ε (absolute) of the exact value for the given n.
template <scalar T, std::size_t N>
    requires((N == 2 || N == 3) && std::totally_ordered<T>)
[[nodiscard]] constexpr mat<T, N, N> projection(const vec<T, N>& normal) noexcept {
    CXFORM_EXPECTS(is_unit_length(normal), normal_must_be_unit_length);
    return detail::scale_along(normal, T(0));
}

/// projection(normalize(normal)) for an untrusted normal, or nullopt when it is zero or not
/// finite (a huge or tiny but finite normal is scaled by a power of two first, and works).
/// Never traps.
template <field_scalar T, std::size_t N>
    requires((N == 2 || N == 3) && std::totally_ordered<T>)
[[nodiscard]] constexpr std::optional<mat<T, N, N>> try_projection(const vec<T, N>& normal) noexcept {
    const auto n = try_normalize(normal);
    if (!n) return std::nullopt;
    return detail::scale_along(*n, T(0));
}

}  // namespace cxform

CXFORM_FP_END
