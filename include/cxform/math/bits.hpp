// cxform — constexpr floating-point bit tools: abs, copysign, signbit, floor/ceil/trunc/round,
// fmod/remainder, frexp/ldexp. Exact (no rounding error) for float, double and long double.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <cstdint>
#include <limits>

#include "../scalar.hpp"
#include "detail/fp.hpp"
#include "detail/overloads.hpp"

CXFORM_FP_BEGIN

namespace cxform {

/// True when the sign bit of x is set (also for -0.0 and negative NaNs).
template <ieee_floating T>
[[nodiscard]] constexpr bool signbit(T x) noexcept {
    if constexpr (sizeof(T) == 4) {
        return (std::bit_cast<std::uint32_t>(x) >> 31) != 0;
    } else if constexpr (sizeof(T) == 8) {
        return (std::bit_cast<std::uint64_t>(x) >> 63) != 0;
    } else {
        // No bit_cast of x87 long double in Clang's evaluator; this builtin folds in both
        // compilers and is one instruction at run time.
        return __builtin_copysignl(1.0L, x) < 0.0L;
    }
}

/// |x|, exact; abs(-0.0) = +0.0, abs(NaN) = NaN.
template <ieee_floating T>
[[nodiscard]] constexpr T abs(T x) noexcept {
    if (is_nan(x)) return std::numeric_limits<T>::quiet_NaN();
    return signbit(x) ? -x : x;
}

/// |x| with the sign of s, exact (IEEE copysign; the sign of a NaN `s` is read as for signbit).
template <ieee_floating T>
[[nodiscard]] constexpr T copysign(T x, T s) noexcept {
    const T a = abs(x);
    return signbit(s) ? -a : a;
}

/// x * 2^e, like std::ldexp: exact unless the result is subnormal or beyond the range.
template <ieee_floating T>
[[nodiscard]] constexpr T ldexp(T x, int e) noexcept {
    if (detail::exactly_equal(x, T(0)) || !is_finite(x)) return x;
    using L = std::numeric_limits<T>;
    constexpr int cap = 2 * (L::max_exponent - L::min_exponent + L::digits);
    if (e > cap) e = cap;  // beyond any finite result: keeps the loop in scale_by_pow2 short
    if (e < -cap) e = -cap;
    const T ax = x < T(0) ? -x : x;
    // Overflow would be an error in a constant expression: produce the infinity directly.
    if (e > 0 && detail::exponent_of(ax) + e > std::numeric_limits<T>::max_exponent - 1)
        return x < T(0) ? -std::numeric_limits<T>::infinity() : std::numeric_limits<T>::infinity();
    return detail::scale_by_pow2(x, e);
}

/// The result of frexp: x = mantissa * 2^exponent with 0.5 <= |mantissa| < 1.
template <class T>
struct frexp_result {
    T mantissa;
    int exponent;
};

/// Splits x into mantissa in [0.5, 1) (with x's sign) and exponent, exactly, like std::frexp;
/// zero, infinities and NaN give {x, 0}.
template <ieee_floating T>
[[nodiscard]] constexpr frexp_result<T> frexp(T x) noexcept {
    if (detail::exactly_equal(x, T(0)) || !is_finite(x)) return {x, 0};
    const int e = detail::exponent_of(x) + 1;
    return {detail::scale_by_pow2(x, -e), e};
}

/// Rounds toward zero, exact; trunc(-0.5) = -0.0; infinities and NaN are returned as they are.
template <ieee_floating T>
    requires(std::numeric_limits<T>::digits <= 64)
[[nodiscard]] constexpr T trunc(T x) noexcept {
    constexpr T big = detail::pow2<T>(std::numeric_limits<T>::digits - 1);
    if (!(x < big && x > -big)) return x;  // already integral, or inf/NaN
    const T t = static_cast<T>(static_cast<std::int64_t>(x));
    return detail::exactly_equal(t, T(0)) ? copysign(T(0), x) : t;
}
/// binary128: below 2^63 through int64 as above; from 2^63 to 2^112 by adding and subtracting
/// 2^112 (where the spacing is 1, so the sum rounds to an integer), one down if it rounded up.
template <ieee_floating T>
    requires(std::numeric_limits<T>::digits > 64)
[[nodiscard]] constexpr T trunc(T x) noexcept {
    constexpr T big = detail::pow2<T>(std::numeric_limits<T>::digits - 1);
    if (!(x < big && x > -big)) return x;  // already integral, or inf/NaN
    const T ax = x < T(0) ? -x : x;
    T t = ax < T(0x1p63L) ? static_cast<T>(static_cast<std::int64_t>(ax)) : (ax + big) - big;
    if (t > ax) t = t - T(1);
    if (x < T(0)) t = -t;
    return detail::exactly_equal(t, T(0)) ? copysign(T(0), x) : t;
}

/// Largest integer <= x, exact; floor(-0.0) = -0.0.
template <ieee_floating T>
[[nodiscard]] constexpr T floor(T x) noexcept {
    const T t = trunc(x);
    return t > x ? t - T(1) : t;
}

/// Smallest integer >= x, exact; ceil(-0.5) = -0.0.
template <ieee_floating T>
[[nodiscard]] constexpr T ceil(T x) noexcept {
    const T t = trunc(x);
    return t < x ? (detail::exactly_equal(t + T(1), T(0)) ? copysign(T(0), x) : t + T(1)) : t;
}

/// Nearest integer, halfway cases away from zero (like std::round), exact.
template <ieee_floating T>
[[nodiscard]] constexpr T round(T x) noexcept {
    const T t = trunc(x);
    const T d = x - t;  // exact
    if (d >= T(0.5)) return t + T(1);
    if (d <= T(-0.5)) return t - T(1);
    return t;
}

namespace detail {
// x = q * y + r exactly with |r| < |y|, r with the sign of x; `odd` is the parity of |q|.
// Finite x, finite nonzero y. One exact subtraction per bit of the quotient (Sterbenz).
template <class T>
struct fmod_parts {
    T r;
    bool odd;
};
template <class T>
constexpr fmod_parts<T> fmod_core(T x, T y) noexcept {
    T ax = x < T(0) ? -x : x;
    const T ay = y < T(0) ? -y : y;
    bool odd = false;
    if (ax >= ay) {
        const int k = exponent_of(ax) - exponent_of(ay);
        T s = scale_by_pow2(ay, k);  // exact, and finite: its exponent is that of ax
        for (int j = k; j >= 0; --j, s = s * T(0.5)) {  // halving ay * 2^j is exact
            if (ax >= s) {
                ax = ax - s;  // exact: s <= ax < 2s
                if (j == 0) odd = true;
            }
        }
    }
    return {x < T(0) ? -ax : ax, odd};
}
}  // namespace detail

/// x - n*y with n = trunc(x/y), exact (C's fmod). fmod(x, 0), fmod(±inf, y) and NaN give NaN;
/// fmod(x, ±inf) = x; the result has x's sign (fmod(-0.0, y) = -0.0).
template <ieee_floating T>
[[nodiscard]] constexpr T fmod(T x, T y) noexcept {
    if (is_nan(x) || is_nan(y) || detail::exactly_equal(y, T(0)) || !is_finite(x))
        return std::numeric_limits<T>::quiet_NaN();
    if (!is_finite(y) || detail::exactly_equal(x, T(0))) return x;
    const T r = detail::fmod_core(x, y).r;
    return detail::exactly_equal(r, T(0)) ? copysign(T(0), x) : r;
}

/// x - n*y with n = x/y rounded to nearest, ties to even, exact (IEEE remainder):
/// |result| <= |y|/2. Same special values as fmod.
template <ieee_floating T>
[[nodiscard]] constexpr T remainder(T x, T y) noexcept {
    if (is_nan(x) || is_nan(y) || detail::exactly_equal(y, T(0)) || !is_finite(x))
        return std::numeric_limits<T>::quiet_NaN();
    if (!is_finite(y) || detail::exactly_equal(x, T(0))) return x;
    const auto p = detail::fmod_core(x, y);
    const T ar = p.r < T(0) ? -p.r : p.r;
    const T ay = y < T(0) ? -y : y;
    // Compare 2|r| with |y| without overflow: |r| - (|y| - |r|) is exact enough in sign.
    const T d = ar - (ay - ar);
    T res = p.r;
    if (d > T(0) || (detail::exactly_equal(d, T(0)) && p.odd)) res = p.r < T(0) ? p.r + ay : p.r - ay;
    return detail::exactly_equal(res, T(0)) ? copysign(T(0), x) : res;
}

// Plain overloads, so that `using namespace cxform;` next to <cmath> never silently calls the C
// library's function instead (math/detail/overloads.hpp says why and what happens).
CXFORM_DETAIL_BITS_OVERLOADS(1, signbit)
CXFORM_DETAIL_BITS_OVERLOADS(1, abs)
CXFORM_DETAIL_BITS_OVERLOADS(2, copysign)
CXFORM_DETAIL_BITS_OVERLOADS(1i, ldexp)
CXFORM_DETAIL_BITS_OVERLOADS(1, trunc)
CXFORM_DETAIL_BITS_OVERLOADS(1, floor)
CXFORM_DETAIL_BITS_OVERLOADS(1, ceil)
CXFORM_DETAIL_BITS_OVERLOADS(1, round)
CXFORM_DETAIL_BITS_OVERLOADS(2, fmod)
CXFORM_DETAIL_BITS_OVERLOADS(2, remainder)

}  // namespace cxform

CXFORM_FP_END
