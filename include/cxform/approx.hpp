// cxform — approximate comparison, in units in the last place (ulps) and in absolute tolerance.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <bit>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "config.hpp"
#include "mat.hpp"
#include "math/bits.hpp"
#include "vec.hpp"

CXFORM_FP_BEGIN

namespace cxform {

namespace detail {
// Maps an IEEE value to an integer such that adjacent representable values differ by 1 and
// -0 and +0 coincide.
template <class T>
constexpr std::int64_t ordered_bits(T x) noexcept {
    if constexpr (sizeof(T) == 4) {
        const auto b = std::bit_cast<std::int32_t>(x);
        return b < 0 ? std::int64_t((std::numeric_limits<std::int32_t>::min)()) - b : b;
    } else {
        const auto b = std::bit_cast<std::int64_t>(x);
        return b < 0 ? (std::numeric_limits<std::int64_t>::min)() - b : b;
    }
}

// The spacing of T's representable values at |x| (the ulp), for any radix-2 floating type,
// computed with arithmetic only (long double cannot be bit_cast in Clang's constant evaluator).
template <class T>
constexpr T ulp_of(T x) noexcept {
    x = cxform::abs(x);
    constexpr T min_normal = (std::numeric_limits<T>::min)();
    constexpr T eps = std::numeric_limits<T>::epsilon();
    if (x < min_normal) return std::numeric_limits<T>::denorm_min();
    T p = T(1);  // largest power of two <= x
    while (p > x) p = p / T(2);
    while (p <= (std::numeric_limits<T>::max)() / T(2) && p * T(2) <= x) p = p * T(2);
    return p * eps;
}
}  // namespace detail

/// Number of representable values between a and b (0 when equal; +0 and -0 are equal). NaN or
/// a different-signed infinity gives the maximum. float and double by bit pattern; long double
/// by measuring the gap in ulps of the larger magnitude (exact for |a−b| of a few ulps).
template <ieee_floating T>
[[nodiscard]] constexpr std::uint64_t ulp_distance(T a, T b) noexcept {
    if (is_nan(a) || is_nan(b)) return (std::numeric_limits<std::uint64_t>::max)();
    if (detail::exactly_equal(a, b)) return 0;
    if constexpr (sizeof(T) == 4 || sizeof(T) == 8) {
        // The difference of two ordered encodings can exceed INT64_MAX (opposite signs, both
        // large): subtract in uint64, where it is exact (at most 2^64 - 2^53).
        const std::int64_t ia = detail::ordered_bits(a), ib = detail::ordered_bits(b);
        const auto ua = static_cast<std::uint64_t>(ia), ub = static_cast<std::uint64_t>(ib);
        return ia > ib ? ua - ub : ub - ua;
    } else {
        constexpr T inf = std::numeric_limits<T>::infinity();
        if (detail::exactly_equal(a, inf) || detail::exactly_equal(a, -inf) ||
            detail::exactly_equal(b, inf) || detail::exactly_equal(b, -inf))
            return (std::numeric_limits<std::uint64_t>::max)();
        const T big = cxform::abs(a) > cxform::abs(b) ? cxform::abs(a) : cxform::abs(b);
        const T gap = cxform::abs(a - b) / detail::ulp_of(big);
        if (!(gap < T(1e18))) return (std::numeric_limits<std::uint64_t>::max)();
        return static_cast<std::uint64_t>(gap + T(0.5));
    }
}

/// |a − b| <= max_ulps ulps (scalars), or that for every component (vectors, matrices).
template <ieee_floating T>
[[nodiscard]] constexpr bool within_ulps(T a, T b, std::uint64_t max_ulps) noexcept {
    return ulp_distance(a, b) <= max_ulps;
}
template <ieee_floating T, std::size_t N>
[[nodiscard]] constexpr bool within_ulps(const vec<T, N>& a, const vec<T, N>& b,
                                         std::uint64_t max_ulps) noexcept {
    for (std::size_t i = 0; i < N; ++i)
        if (!within_ulps(a.elems[i], b.elems[i], max_ulps)) return false;
    return true;
}
template <matrix_like A, matrix_like B>
    requires(ieee_floating<typename A::value_type> &&
             std::same_as<typename A::value_type, typename B::value_type> &&
             A::row_count == B::row_count && A::col_count == B::col_count)
[[nodiscard]] constexpr bool within_ulps(const A& a, const B& b, std::uint64_t max_ulps) noexcept {
    const auto da = dense(a);
    const auto db = dense(b);
    for (std::size_t i = 0; i < A::row_count; ++i)
        if (!within_ulps(da.rows[i], db.rows[i], max_ulps)) return false;
    return true;
}

/// |a − b| <= tolerance (scalars), or that for every component. NaN is never within.
template <scalar T>
[[nodiscard]] constexpr bool within_abs(const T& a, const T& b,
                                        const std::type_identity_t<T>& tolerance) noexcept {
    if (detail::exactly_equal(a, b)) return true;  // also equal infinities, whose difference would be NaN
    if (!is_finite(a) || !is_finite(b)) return false;
    const T d = a < b ? b - a : a - b;
    return d <= tolerance;
}
template <scalar T, std::size_t N>
[[nodiscard]] constexpr bool within_abs(const vec<T, N>& a, const vec<T, N>& b,
                                        const std::type_identity_t<T>& tolerance) noexcept {
    for (std::size_t i = 0; i < N; ++i)
        if (!within_abs(a.elems[i], b.elems[i], tolerance)) return false;
    return true;
}
template <matrix_like A, matrix_like B>
    requires(std::same_as<typename A::value_type, typename B::value_type> &&
             A::row_count == B::row_count && A::col_count == B::col_count)
[[nodiscard]] constexpr bool within_abs(const A& a, const B& b,
                                        const typename A::value_type& tolerance) noexcept {
    const auto da = dense(a);
    const auto db = dense(b);
    for (std::size_t i = 0; i < A::row_count; ++i)
        if (!within_abs(da.rows[i], db.rows[i], tolerance)) return false;
    return true;
}

}  // namespace cxform

CXFORM_FP_END
