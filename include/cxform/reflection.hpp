// cxform — reflection (book §5.4): about the cardinal axes and planes, and about the line or plane
// perpendicular to an arbitrary unit normal.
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

namespace detail {
// −1 of T: T(−1) where T is constructible from int (exact even for Q15, whose 1 is not), else −T(1).
template <scalar T>
constexpr T minus_one() noexcept {
    if constexpr (std::is_constructible_v<T, int>) {
        return T(-1);
    } else {
        return -T(1);
    }
}
}  // namespace detail

/// Structures of the cardinal reflections: the −1 is stored (a pattern knows only 0, 1, general).
inline constexpr pattern<2, 2> reflection_x_pattern = pattern_from<2, 2>("10 0g");
inline constexpr pattern<2, 2> reflection_y_pattern = pattern_from<2, 2>("g0 01");
inline constexpr pattern<3, 3> reflection_xy_pattern = pattern_from<3, 3>("100 010 00g");
inline constexpr pattern<3, 3> reflection_xz_pattern = pattern_from<3, 3>("100 0g0 001");
inline constexpr pattern<3, 3> reflection_yz_pattern = pattern_from<3, 3>("g00 010 001");

/// The types of the cardinal reflections (as rotation_z_mat, scale3_mat): structured_mats storing −1.
template <scalar T>
using reflection_x_mat = structured_mat<T, 2, 2, reflection_x_pattern>;
template <scalar T>
using reflection_y_mat = structured_mat<T, 2, 2, reflection_y_pattern>;
template <scalar T>
using reflection_xy_mat = structured_mat<T, 3, 3, reflection_xy_pattern>;
template <scalar T>
using reflection_xz_mat = structured_mat<T, 3, 3, reflection_xz_pattern>;
template <scalar T>
using reflection_yz_mat = structured_mat<T, 3, 3, reflection_yz_pattern>;

/// Reflection about the x axis in 2D (book §5.4: S([0, 1], −1) = [[1, 0], [0, −1]]): negates y.
/// Any scalar (no arithmetic beyond −1). det −1.
template <scalar T = double>
[[nodiscard]] constexpr reflection_x_mat<T> reflection_x() noexcept {
    return {{detail::minus_one<T>()}};
}
/// Reflection about the y axis in 2D (S([1, 0], −1) = [[−1, 0], [0, 1]]): negates x.
template <scalar T = double>
[[nodiscard]] constexpr reflection_y_mat<T> reflection_y() noexcept {
    return {{detail::minus_one<T>()}};
}
/// Reflection about the xy plane in 3D (S([0, 0, 1], −1)): negates z.
template <scalar T = double>
[[nodiscard]] constexpr reflection_xy_mat<T> reflection_xy() noexcept {
    return {{detail::minus_one<T>()}};
}
/// Reflection about the xz plane in 3D (S([0, 1, 0], −1)): negates y.
template <scalar T = double>
[[nodiscard]] constexpr reflection_xz_mat<T> reflection_xz() noexcept {
    return {{detail::minus_one<T>()}};
}
/// Reflection about the yz plane in 3D (S([1, 0, 0], −1)): negates x.
template <scalar T = double>
[[nodiscard]] constexpr reflection_yz_mat<T> reflection_yz() noexcept {
    return {{detail::minus_one<T>()}};
}

/// Reflection about the line (2D) or plane (3D) through the origin perpendicular to the unit
/// `normal` (book §5.4): S(n, −1) = I − 2 n nᵀ. Involutive (M M = I), orthogonal,
/// det −1. Dense and symmetric. Precondition: |n|² within unit_length_tolerance<T> (4 ε) of 1; in
/// a constant expression a violation is the compile error `normal_must_be_unit_length`, at run
/// time a checked precondition. Untrusted normals: try_reflection. Accuracy: each entry within
/// 4 ε (absolute) of the exact value for the given n.
template <scalar T, std::size_t N>
    requires((N == 2 || N == 3) && std::totally_ordered<T>)
[[nodiscard]] constexpr mat<T, N, N> reflection(const vec<T, N>& normal) noexcept {
    CXFORM_EXPECTS(is_unit_length(normal), normal_must_be_unit_length);
    return detail::scale_along(normal, -T(1));
}

/// reflection(normalize(normal)) for an untrusted normal, or nullopt when it is zero or not
/// finite (a huge or tiny but finite normal is scaled by a power of two first, and works).
/// Never traps.
template <field_scalar T, std::size_t N>
    requires((N == 2 || N == 3) && std::totally_ordered<T>)
[[nodiscard]] constexpr std::optional<mat<T, N, N>> try_reflection(const vec<T, N>& normal) noexcept {
    const auto n = try_normalize(normal);
    if (!n) return std::nullopt;
    return detail::scale_along(*n, -T(1));
}

}  // namespace cxform

CXFORM_FP_END
