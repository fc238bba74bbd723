// cxform — the accurate path of double's correctly rounded atan, atan2, asin and acos: the same
// reduction as the fast path in 192-bit arithmetic (wide_float.hpp) and a Taylor series, taken
// only when the fast path's rounding test cannot decide (about one call in 30,000).
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <cstdint>

#include "constants.hpp"
#include "fp.hpp"
#include "wide_float.hpp"

CXFORM_FP_BEGIN

namespace cxform::detail {

/// pi/2 truncated to 192 bits (within 2^-191 relative).
inline constexpr wide_float wide_pio2{{(std::uint64_t(pio2_bits192[0]) << 32) | pio2_bits192[1],
                                       (std::uint64_t(pio2_bits192[2]) << 32) | pio2_bits192[3],
                                       (std::uint64_t(pio2_bits192[4]) << 32) | pio2_bits192[5]},
                                      0, false};

/// a / 2, exactly.
[[nodiscard]] constexpr wide_float half(wide_float a) noexcept {
    if (!is_zero(a)) --a.e;
    return a;
}

/// sqrt(w) for w > 0, given y0 within 2^-50 of 1/sqrt(w): two Newton steps for the reciprocal
/// square root, y += y (1 - w y^2)/2 (relative error 2^-50 -> 2^-99 -> the truncations' ~2^-188),
/// then w y: within 2^-186.
[[nodiscard]] constexpr wide_float wide_sqrt(const wide_float& w, double y0) noexcept {
    wide_float y = to_wide(y0);
    for (int i = 0; i < 2; ++i) y = y + y * half(wide_one - w * (y * y));
    return w * y;
}

/// atan(n / d) for 0 <= n <= d (1 + 2^-50), d > 0: with c = k/8 near n/d (from the top 16
/// bits of each, 32-bit integer arithmetic: |n/d - c| <= 1/16 (1 + 2^-12)) and atan c from
/// atan_eighths_bits192 (2^-191), t = (n - c d) / (d + c n) (|t| <= 1/16 (1 + 2^-12); the
/// products and the quotient within 2^-185 of the result) and atan t by its Taylor series,
/// summed until a term falls below 2^-200 of the sum (at most 26 terms; each term's truncations
/// 2^-190): within 2^-183 relative (atan c + atan t never cancels: t > -1/15 and atan c >=
/// 0.124). Integers only.
[[nodiscard]] constexpr wide_float wide_atan(const wide_float& n, const wide_float& d) noexcept {
    if (is_zero(n)) return n;
    // 8 n/d = 8 (a/b) 2^-sh, a and b the top 16 bits (sh >= -1: n <= d (1 + 2^-50)).
    const int sh = d.e - n.e;
    const std::uint32_t a = static_cast<std::uint32_t>(n.m[0] >> 48), b = static_cast<std::uint32_t>(d.m[0] >> 48);
    const int k = sh > 4 ? 0 : static_cast<int>((((a << 4) >> (sh + 1)) + (b >> 1)) / b);
    const wide_float c = make_wide(static_cast<std::uint64_t>(k), 0, 0, 0, 60, false);  // k/8
    const wide_float t = k == 0 ? n / d : (n - c * d) / (d + c * n),
                     atan_c = k == 0 ? c  // 0
                                     : wide_float{{atan_eighths_bits192[k - 1][0], atan_eighths_bits192[k - 1][1],
                                                   atan_eighths_bits192[k - 1][2]},
                                                  atan_eighths_exponent[k - 1], false},
                     t2 = t * t;
    wide_float power = t, sum = t;
    for (std::uint32_t j = 3; j < 64 && !is_zero(power); j += 2) {
        power = -(power * t2);
        const wide_float term = power / j;
        if (term.e < sum.e - 200) break;
        sum = sum + term;
    }
    return sum + atan_c;
}

/// m pi/2 + atan(n / d) (or m pi/2 - atan(n / d), when `minus`), m = 0, 1, 2, 0 <= n <= d, in
/// wide_float: wide_atan and wide_pio2, within 2^-182 relative.
[[nodiscard]] constexpr wide_float inverse_trig_wide(const wide_float& n, const wide_float& d, int m,
                                                     bool minus) noexcept {
    const wide_float a = wide_atan(n, d);
    if (m == 0) return minus ? -a : a;
    wide_float base = wide_pio2;
    if (m == 2) ++base.e;
    return base + (minus ? -a : a);
}

/// inverse_trig_wide correctly rounded to double: rounded once. That is the correctly rounded
/// value unless the angle lies within 2^-182 relative of a rounding boundary; the hardest
/// published inputs (../shared/data/worst-cases) are about 2^-120 from one, and that none is
/// closer than 2^-182 is the usual probabilistic estimate, not a proof (docs/math.md).
[[nodiscard, gnu::noinline, gnu::cold]] constexpr double inverse_trig_accurate(const wide_float& n,
                                                                             const wide_float& d,
                                                                             int m,
                                                                             bool minus) noexcept {
    return to_nearest<double>(inverse_trig_wide(n, d, m, minus));
}

/// sqrt(1 - x^2) for 0 <= x < 1 in wide_float (1 - x^2 exact but below 2^-191; wide_sqrt from
/// the fast path's double value s0), within 2^-185.
[[nodiscard, gnu::noinline, gnu::cold]] constexpr wide_float wide_sqrt_one_minus_square(double x, double s0) noexcept {
    const wide_float w = to_wide(x);
    return wide_sqrt(wide_one - w * w, 1.0 / s0);
}

}  // namespace cxform::detail

CXFORM_FP_END
