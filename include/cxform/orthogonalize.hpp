// cxform — orthogonalizing a matrix (book §6.3.3): Gram–Schmidt, and the book's biased
// iterative variant that spreads the correction over all rows.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <concepts>
#include <cstddef>
#include <optional>

#include "config.hpp"
#include "detail/preconditions.hpp"
#include "mat.hpp"
#include "math/sqrt.hpp"
#include "scalar.hpp"
#include "vec.hpp"

CXFORM_FP_BEGIN

namespace cxform {

namespace detail {
// Classical Gram–Schmidt on the rows in order, each normalised; nullopt when a row vanishes
// (relative to its original length, below 2^-(p/2)) or an entry is not finite.
template <class T, std::size_t N>
constexpr std::optional<mat<T, N, N>> gram_schmidt_rows(mat<T, N, N> m) noexcept {
    for (const auto& row : m.rows)
        if (!is_finite(row)) return std::nullopt;
    constexpr T rel = T(1) / T(1 << (std::numeric_limits<T>::digits / 4)) / T(1 << (std::numeric_limits<T>::digits / 4));
    for (std::size_t i = 0; i < N; ++i) {
        const T before = length(m.rows[i]);
        for (std::size_t j = 0; j < i; ++j) m.rows[i] -= dot(m.rows[i], m.rows[j]) * m.rows[j];
        const T after = length(m.rows[i]);
        if (!(after > rel * before) || !(after > T(0))) return std::nullopt;
        m.rows[i] = m.rows[i] / after;
    }
    return m;
}
}  // namespace detail

/// Gram–Schmidt orthonormalization of the rows (book §6.3.3): r₀ ← r₀/|r₀|, then each later row
/// minus its projections onto the earlier (already orthonormal) ones, normalised. Row 0 keeps its
/// direction exactly; the result is orthonormal to a few ε per entry; for a matrix with positive
/// determinant it is a rotation. The classical form is biased: the first row never moves
/// (see orthogonalize_iterative). Precondition: the rows are linearly independent (a row loses
/// more than all but 2^-(p/2) of its length to the projections is `matrix_is_singular`).
/// Untrusted: try_gram_schmidt.
template <square_matrix_like M>
    requires std::floating_point<typename M::value_type>
[[nodiscard]] constexpr mat<typename M::value_type, M::row_count, M::row_count> gram_schmidt(const M& m) noexcept {
    const auto r = detail::gram_schmidt_rows(dense(m));
    CXFORM_EXPECTS(r.has_value(), matrix_is_singular);
    return r ? *r : dense(m);
}

/// gram_schmidt(m), or nullopt for dependent rows or non-finite entries.
template <square_matrix_like M>
    requires std::floating_point<typename M::value_type>
[[nodiscard]] constexpr std::optional<mat<typename M::value_type, M::row_count, M::row_count>> try_gram_schmidt(
    const M& m) noexcept {
    return detail::gram_schmidt_rows(dense(m));
}

/// The book's unbiased iterative orthogonalization (§6.3.3): `iterations` rounds of
///     rᵢ ← rᵢ − k Σ_{j≠i} (rᵢ·rⱼ)/(rⱼ·rⱼ) rⱼ      (all rows from the previous round)
/// — each row takes a fraction k of its correction, so no row is privileged — then one
/// Gram–Schmidt pass, which makes the result exactly orthonormal to rounding while moving each row
/// only by what the iterations left over. k = 1/4 and a few iterations are the book's suggestion.
/// Precondition: independent rows (`matrix_is_singular`), 0 < k ≤ 1.
template <square_matrix_like M>
    requires std::floating_point<typename M::value_type>
[[nodiscard]] constexpr mat<typename M::value_type, M::row_count, M::row_count> orthogonalize_iterative(
    const M& m, int iterations = 4, typename M::value_type k = typename M::value_type(0.25)) noexcept {
    using T = typename M::value_type;
    constexpr std::size_t N = M::row_count;
    mat<T, N, N> r = dense(m);
    for (int it = 0; it < iterations; ++it) {
        mat<T, N, N> next = r;
        for (std::size_t i = 0; i < N; ++i)
            for (std::size_t j = 0; j < N; ++j)
                if (i != j) {
                    const T jj = dot(r.rows[j], r.rows[j]);
                    if (jj > T(0)) next.rows[i] -= (k * dot(r.rows[i], r.rows[j]) / jj) * r.rows[j];
                }
        r = next;
    }
    return gram_schmidt(r);
}

}  // namespace cxform

CXFORM_FP_END
