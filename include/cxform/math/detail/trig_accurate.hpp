// cxform — the accurate path of double's correctly rounded sin, cos and tan: exact Payne–Hanek
// reduction and Taylor series in 192-bit arithmetic (wide_float.hpp), taken only when the fast
// path's rounding test cannot decide (about one call in 10^4).
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <cstdint>

#include "constants.hpp"
#include "fp.hpp"
#include "reduce.hpp"
#include "wide_float.hpp"

CXFORM_FP_BEGIN

namespace cxform::detail {

/// |x| = q pi/2 + r, |r| <= pi/4, for finite |x| > pi/4: a 320-bit window of 2/pi (fraction
/// error below 2^(53 + 2 - 320) = 2^-265 absolute, against |x mod pi/2| >= 2^-62 over all
/// doubles, so 2^-203 relative), the fraction's top 192 bits times floor(pi/2 2^191): r to
/// 2^-189 relative.
struct wide_reduced {
    wide_float r;
    int q;
};
[[nodiscard]] constexpr wide_reduced reduce_wide(double ax) noexcept {
    const int_decomposition d = decompose(ax);
    const std::uint64_t m[2] = {d.m & 0xffffffffu, d.m >> 32};
    const pi_fraction<6> f = pi_fraction_of<10>(m, d.e, pio2_bits192);
    if (f.zero) return {wide_zero, f.q};
    // |r| = P 2^(-383 - lz); its top 256 bits P[11..4] are P 2^-128.
    const auto limb = [&f](int i) { return (std::uint64_t(f.P[i]) << 32) | f.P[i - 1]; };
    return {make_wide(limb(11), limb(9), limb(7), limb(5), -f.lz, f.neg), f.q};
}

/// sin r (or cos r, when `cosine`) for |r| <= pi/4 by its Taylor series, summed until a term
/// falls below 2^-200 of the sum (at most 22 terms): the terms' and sums' truncations give a
/// relative error below 2^-183 (the sum never cancels: |sin r| >= 0.9 |r|, cos r >= 0.7).
[[nodiscard]] constexpr wide_float wide_sin_cos(const wide_float& r, bool cosine) noexcept {
    if (!cosine && is_zero(r)) return r;
    const wide_float r2 = r * r;
    wide_float term = cosine ? wide_one : r, sum = term;
    // term_k = term_(k-1) r^2 / (n (n + 1)), n = 2k - 1 (cos) or 2k (sin).
    for (std::uint32_t n = cosine ? 1 : 2; n < 64; n += 2) {
        term = -(term * r2 / (n * (n + 1)));
        if (is_zero(term) || term.e < sum.e - 200) break;
        sum = sum + term;
    }
    return sum;
}

/// The function an accurate path computes (cot: cos/sin, for tan in odd quadrants).
enum class trig_fn { sin, cos, tan, cot };

/// fn of r (|r| <= pi/4) in wide_float: the series, and for tan and cot their quotient.
[[nodiscard]] constexpr wide_float wide_trig(const wide_float& r, trig_fn fn) noexcept {
    return fn == trig_fn::sin ? wide_sin_cos(r, false)
         : fn == trig_fn::cos ? wide_sin_cos(r, true)
         : fn == trig_fn::tan ? wide_sin_cos(r, false) / wide_sin_cos(r, true)
                              : wide_sin_cos(r, true) / wide_sin_cos(r, false);
}

/// sin, cos or tan (not cot) of a finite double x in 192 bits, within 2^-182 relative: the
/// wide reduction to q pi/2 + r, then the function of r its quadrant maps to (sin <-> cos and
/// tan -> -cot for odd q; a sign for q & 2 and for sin, tan of x < 0).
[[nodiscard]] constexpr wide_float trig_wide(double x, trig_fn fn) noexcept {
    const double ax = x < 0.0 ? -x : x;
    const wide_reduced red = ax <= 0.78539816339744830961 ? wide_reduced{to_wide(ax), 0} : reduce_wide(ax);
    const int q = fn == trig_fn::cos ? red.q + 1 : red.q;
    const wide_float v = wide_trig(red.r, fn == trig_fn::tan ? ((q & 1) ? trig_fn::cot : trig_fn::tan)
                                                             : ((q & 1) ? trig_fn::cos : trig_fn::sin));
    const bool negate = ((fn == trig_fn::tan ? (q & 1) : (q & 2)) != 0) != (x < 0.0 && fn != trig_fn::cos);
    return negate ? -v : v;
}

/// sin, cos or tan of a finite double x with |x| >= 2^-27, correctly rounded: trig_wide rounded
/// once. That is the correctly rounded value unless f(x) lies within 2^-182 relative of a
/// rounding boundary; the hardest published inputs (../shared/data/worst-cases, Lefèvre's
/// searches) are about 2^-113 from one, and that none is closer than 2^-182 is the usual
/// probabilistic estimate, not a proof (docs/math.md).
[[nodiscard, gnu::noinline, gnu::cold]] constexpr double trig_accurate(double x, trig_fn fn) noexcept {
    return to_nearest<double>(trig_wide(x, fn));
}

/// sin, cos, tan or cot of r degrees (turns, when `turns`), r != 0 exact after the exact
/// reduction in its unit (|r| <= 45 or 1/8), correctly rounded as trig_accurate: r times pi/180
/// or 2 pi (192-bit constants, 2^-191) in wide_float, then wide_trig (within 2^-181); subnormal
/// results and overflow (cot of a tiny r) are rounded like any other.
[[nodiscard, gnu::noinline, gnu::cold]] constexpr double trig_accurate_in_unit(double r, bool turns,
                                                                             trig_fn fn) noexcept {
    const wide_float k = turns ? wide_float{{two_pi_bits192[0], two_pi_bits192[1], two_pi_bits192[2]},
                                            two_pi_exponent, false}
                               : wide_float{{pi_over_180_bits192[0], pi_over_180_bits192[1],
                                             pi_over_180_bits192[2]},
                                            pi_over_180_exponent, false};
    return to_nearest<double>(wide_trig(to_wide(r) * k, fn));
}

}  // namespace cxform::detail

CXFORM_FP_END
