// cxform — kind_of(m): what a transform is (identity, rotation, reflection, projection, scale,
// shear, translation, general), judged from its values in the book's chapter-5 vocabulary. No
// Boost.Hana: pipeline.hpp's kinds(p) builds on it.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <concepts>
#include <cstddef>

#include "affine.hpp"
#include "approx.hpp"
#include "classify.hpp"
#include "config.hpp"
#include "mat.hpp"
#include "scalar.hpp"
#include "vec.hpp"

CXFORM_FP_BEGIN

namespace cxform {

/// What a square transform is, judged from its values (book ch. 5 vocabulary).
enum class transform_kind : unsigned char {
    identity,    ///< exactly I
    rotation,    ///< orthogonal, det +1 (within orthogonal_tolerance)
    reflection,  ///< orthogonal, det −1: a reflection, possibly with a rotation
    projection,  ///< idempotent (P P = P within tolerance) and singular: an orthographic projection
    scale,       ///< diagonal, none of the above: scale along the cardinal axes
    shear,       ///< unit diagonal, off-diagonal non-zeros in one row only (book §5.5, row vectors)
    translation, ///< an affine transform with identity linear part and a non-zero translation
    general      ///< none of the above (e.g. a composition of several)
};

/// The kind of the square matrix_like m, judged from its values with the tolerances of
/// classify.hpp (orthogonal_tolerance<T, N>): the first of identity, rotation, reflection,
/// projection, scale, shear, general that fits. Constant-expression friendly.
template <square_matrix_like M>
    requires std::totally_ordered<typename M::value_type>
[[nodiscard]] constexpr transform_kind kind_of(const M& m) noexcept {
    using T = typename M::value_type;
    constexpr std::size_t n = M::row_count;
    const auto d = dense(m);
    if (d == identity<T, n>()) return transform_kind::identity;
    if (is_orthogonal(d)) return is_rotation(d) ? transform_kind::rotation : transform_kind::reflection;
    bool diagonal = true, unit_diagonal = true, one_row = true;
    std::size_t off_row = n;  // the row holding off-diagonal non-zeros, n for none yet
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) {
            const T& x = d.rows[i].elems[j];
            if (i == j) {
                unit_diagonal = unit_diagonal && detail::exactly_equal(x, T(1));
            } else if (!detail::exactly_equal(x, T(0))) {
                diagonal = false;
                one_row = one_row && (off_row == n || off_row == i);
                off_row = i;
            }
        }
    // Before scale: the cardinal projections are diagonal too (the book's S(n, 0)).
    const T tol = orthogonal_tolerance<T, n>;
    if (within_abs(d * d, d, tol) && within_abs(determinant(d), T(0), tol))
        return transform_kind::projection;
    if (diagonal) return transform_kind::scale;
    if (unit_diagonal && one_row) return transform_kind::shear;
    return transform_kind::general;
}

/// The kind of an affine transform: identity, translation (identity linear part), the kind of
/// its linear part when it does not translate, general when it does both.
template <scalar T, std::size_t N>
    requires std::totally_ordered<T>
[[nodiscard]] constexpr transform_kind kind_of(const affine<T, N>& a) noexcept {
    const bool moves = !(a.translation == zero_vec<T, N>());
    const transform_kind linear = kind_of(a.linear);
    if (!moves) return linear;
    return linear == transform_kind::identity ? transform_kind::translation : transform_kind::general;
}

}  // namespace cxform

CXFORM_FP_END
