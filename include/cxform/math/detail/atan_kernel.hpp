// cxform — the fast path of double's correctly rounded atan, atan2, asin and acos: atan(n / d)
// for 0 <= n <= d as hi + lo within 2^-69.1, from a table of atan(k/256), one division and a
// short polynomial. One declaration, so that Clang counts few constexpr steps.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include "constants.hpp"
#include "fp.hpp"

CXFORM_FP_BEGIN

namespace cxform::detail {

// (atan t - t) / t^3 in z = t^2 for |t| <= 2^-9: -1/3 + z/5 - z^2/7, each coefficient rounded
// once (the first term left out, t^9/9, is below 2^-75.1 |t|).
#define CXFORM_ATAN_TABLE_TAIL(M, z) \
    (-0x1.5555555555555p-2 + M(z, 0x1.999999999999ap-3 - M(z, 0x1.2492492492492p-3)))

/// double only: atan(n / d) for 0 <= n <= d (n / d up to 1 + 2^-50 allowed), n = n.hi + n.lo and
/// d = d.hi + d.lo > 0 with |lo| <= 2^-53 |hi|, n.hi and d.hi in [2^-360, 2^360] or n = 0, as
/// hi + lo within 2^-69.1 |atan(n / d)| (the rounding test of the correctly rounded functions
/// relies on this bound).
///
/// With c = k/256 nearest n.hi / d.hi (within 2^-9 (1 + 2^-40)) and atan c from atan_table
/// (hi + lo, 2^-106), atan(n/d) = atan c + atan t, t = (n - c d) / (d + c n), |t| <= 2^-9: c d
/// and c n are exact (c has at most 9 bits, so c times each Veltkamp half of d.hi is exact; or
/// the fused multiply-add when `Fused`, CXFORM_DETAIL_PRODUCT_ERROR: the same value),
/// n.hi - c d.hi exactly (two_sum) plus the small terms, renormalised; t in double-double from
/// one division (the quotient's remainder formed exactly, Dekker), within 2^-100 of the result.
/// atan t = t + t^3 (-1/3 + z/5 - z^2/7) (z = t^2), the cubic part p evaluated at t.hi in double:
/// |p| <= 2^-19.58 |result| (k = 0: t^2/3; k >= 1: |t| <= 2^-9 < |result|), with 7.8 relative
/// roundings of 2^-53 (z, t z, the coefficient -1/3, the sum, the product, and t.lo left out,
/// 3 2^-53 of p): 2^-69.63. The low part's three sums (each below 2^-53 of 2^-19.6 |result|):
/// 2^-71.0; the truncation 2^-75.1; the table and t: 2^-100. Total below 2^-69.1. Measured
/// (math_accuracy --atan-fast-error): docs/math.md.
template <bool Fused = CXFORM_DETAIL_FUSED_DEFAULT>
constexpr dd<double> atan_table_kernel(dd<double> n, dd<double> d) noexcept {
    const double inv_d = 1.0 / d.hi,
        fk = static_cast<double>(static_cast<int>(CXFORM_MUL(n.hi, inv_d) * 256.0 + 0.5)),
        c = fk * 0x1p-8,
        td = CXFORM_MUL(134217729.0, d.hi), dh = td - (td - d.hi),
        tn = CXFORM_MUL(134217729.0, n.hi), nh = tn - (tn - n.hi),
        cd = CXFORM_MUL(c, d.hi),
        cd_lo = CXFORM_DETAIL_PRODUCT_ERROR(Fused, c, d.hi, cd, (CXFORM_MUL(c, dh) - cd) + CXFORM_MUL(c, d.hi - dh)),
        cn = CXFORM_MUL(c, n.hi),
        cn_lo = CXFORM_DETAIL_PRODUCT_ERROR(Fused, c, n.hi, cn, (CXFORM_MUL(c, nh) - cn) + CXFORM_MUL(c, n.hi - nh)),
        // a = n - c d: n.hi - cd exactly (two_sum), the small rest added and renormalised.
        u = n.hi - cd, ub = u - n.hi, u_lo = (n.hi - (u - ub)) + (-cd - ub),
        rest = u_lo + ((n.lo - cd_lo) - CXFORM_MUL(c, d.lo)),
        a = u + rest, ab = a - u, a_lo = (u - (a - ab)) + (rest - ab),
        // b = d + c n (c n <= d.hi: fast_two_sum).
        b = d.hi + cn, b_lo = (cn - (b - d.hi)) + ((d.lo + cn_lo) + CXFORM_MUL(c, n.lo)),
        // t = a / b: q = a / b.hi within 2^-52, the remainder a - q b with q b exact (Dekker).
        inv = 1.0 / b, q = CXFORM_MUL(a, inv),
        tq = CXFORM_MUL(134217729.0, q), qh = tq - (tq - q), ql = q - qh,
        tb = CXFORM_MUL(134217729.0, b), bh = tb - (tb - b), bl = b - bh,
        qb = CXFORM_MUL(q, b),
        qb_lo = CXFORM_DETAIL_PRODUCT_ERROR(Fused, q, b, qb, ((CXFORM_MUL(qh, bh) - qb) + CXFORM_MUL(qh, bl) +
                                                       CXFORM_MUL(ql, bh)) + CXFORM_MUL(ql, bl)),
        rq = CXFORM_MUL((((a - qb) - qb_lo) + a_lo) - CXFORM_MUL(q, b_lo), inv),
        t = q + rq, t_lo = rq - (t - q),
        z = CXFORM_MUL(t, t), p = CXFORM_MUL(CXFORM_MUL(t, z), CXFORM_POLY(CXFORM_ATAN_TABLE_TAIL, z)),
        // atan c + t exactly (two_sum; atan c = 0 for k = 0), then the low parts.
        ah = atan_table[static_cast<int>(fk)][0], s = ah + t, sb = s - ah,
        lo = ((ah - (s - sb)) + (t - sb)) + (atan_table[static_cast<int>(fk)][1] + (t_lo + p)),
        hi = s + lo;
    return {hi, lo - (hi - s)};
}

#undef CXFORM_ATAN_TABLE_TAIL

/// The octant of atan2 for |y| = ay > 0 and |x| = ax > 0 (x < 0 when xneg): atan2 = m pi/2 + a
/// (or - a, when `minus`), a = atan(n / d) with n <= d the smaller and the larger magnitude.
struct atan2_octant {
    double n, d;
    int m;
    bool minus;
};
constexpr atan2_octant octant_of(double ay, double ax, bool xneg) noexcept {
    const bool steep = ay > ax;  // above the diagonal: pi/2 -+ atan(x / y)
    return {steep ? ax : ay, steep ? ay : ax, steep ? 1 : xneg ? 2 : 0, steep != xneg};
}

/// double only: m pi/2 + a (or m pi/2 - a, when `minus`) for m = 0, 1, 2 and 0 <= a <= pi/4
/// (m = 0: any a), as hi + lo: pi/2 as hi + lo (2^-107), the sum exact but for 2^-105.
constexpr dd<double> octant_angle(dd<double> a, int m, bool minus) noexcept {
    const double bh = m * trig_constants<double>::pio2_hi, bl = m * trig_constants<double>::pio2_lo,
                 ah = minus ? -a.hi : a.hi, al = minus ? -a.lo : a.lo, s = bh + ah, sb = s - bh,
                 lo = ((bh - (s - sb)) + (ah - sb)) + (bl + al), hi = s + lo;
    return {hi, lo - (hi - s)};
}

}  // namespace cxform::detail

CXFORM_FP_END
