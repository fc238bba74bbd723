// cxform — shearing (book §5.5): adding a multiple of one coordinate to the others.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include "config.hpp"
#include "mat.hpp"
#include "scalar.hpp"
#include "structure.hpp"

CXFORM_FP_BEGIN

namespace cxform {

/// Structures of the shears: the identity plus the stored factors.
inline constexpr pattern<2, 2> shear_x_pattern = pattern_from<2, 2>("10 g1");
inline constexpr pattern<2, 2> shear_y_pattern = pattern_from<2, 2>("1g 01");
inline constexpr pattern<3, 3> shear_xy_pattern = pattern_from<3, 3>("100 010 gg1");
inline constexpr pattern<3, 3> shear_xz_pattern = pattern_from<3, 3>("100 g1g 001");
inline constexpr pattern<3, 3> shear_yz_pattern = pattern_from<3, 3>("1gg 010 001");

/// The types of the shears (as rotation_z_mat, scale3_mat): structured_mats storing the factors.
template <scalar T>
using shear_x_mat = structured_mat<T, 2, 2, shear_x_pattern>;
template <scalar T>
using shear_y_mat = structured_mat<T, 2, 2, shear_y_pattern>;
template <scalar T>
using shear_xy_mat = structured_mat<T, 3, 3, shear_xy_pattern>;
template <scalar T>
using shear_xz_mat = structured_mat<T, 3, 3, shear_xz_pattern>;
template <scalar T>
using shear_yz_mat = structured_mat<T, 3, 3, shear_yz_pattern>;

/// The book's H_x(s), 2D: x' = x + s y, y' = y. For row vectors, H_x(s) = [[1, 0], [s, 1]].
/// det 1 (area preserved). Any scalar; exact (no arithmetic).
template <scalar T>
[[nodiscard]] constexpr shear_x_mat<T> shear_x(const T& s) noexcept {
    return {{s}};
}

/// The book's H_y(s), 2D: y' = y + s x, x' = x. H_y(s) = [[1, s], [0, 1]].
template <scalar T>
[[nodiscard]] constexpr shear_y_mat<T> shear_y(const T& s) noexcept {
    return {{s}};
}

/// The book's H_xy(s, t), 3D: x and y sheared by z: x' = x + s z, y' = y + t z, z' = z.
/// H_xy(s, t) = [[1, 0, 0], [0, 1, 0], [s, t, 1]]. det 1 (volume preserved).
template <scalar T>
[[nodiscard]] constexpr shear_xy_mat<T> shear_xy(
    const T& s, const std::type_identity_t<T>& t) noexcept {
    return {{s, t}};
}

/// The book's H_xz(s, t), 3D: x and z sheared by y: x' = x + s y, z' = z + t y.
/// H_xz(s, t) = [[1, 0, 0], [s, 1, t], [0, 0, 1]].
template <scalar T>
[[nodiscard]] constexpr shear_xz_mat<T> shear_xz(
    const T& s, const std::type_identity_t<T>& t) noexcept {
    return {{s, t}};
}

/// The book's H_yz(s, t), 3D: y and z sheared by x: y' = y + s x, z' = z + t x.
/// H_yz(s, t) = [[1, s, t], [0, 1, 0], [0, 0, 1]].
template <scalar T>
[[nodiscard]] constexpr shear_yz_mat<T> shear_yz(
    const T& s, const std::type_identity_t<T>& t) noexcept {
    return {{s, t}};
}

}  // namespace cxform

CXFORM_FP_END
