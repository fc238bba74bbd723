// cxform — sine, cosine and tangent kernels on |x + y| <= pi/4 (1 + 2^-20), y a tail below
// ulp(x). Each is one polynomial in one expression (few Clang constexpr steps); the result is an
// unevaluated sum hi + lo so that tan, the angle functions and the callers round once.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include "constants.hpp"
#include "fp.hpp"

CXFORM_FP_BEGIN

namespace cxform::detail {

/// (-1)^k / n!, rounded once (n! is exact in T for the n used here).
template <class T>
constexpr T inv_factorial(int n, bool negative) noexcept {
    T f = T(1);
    for (int i = 2; i <= n; ++i) f = f * T(i);
    return (negative ? T(-1) : T(1)) / f;
}

/// Taylor coefficients (truncation error below 2^-(p+10) relative on |x| <= pi/4:
/// x^19/19! for double, x^23/23! for x87 long double, x^33/33! (2^-134) and x^32/32!
/// (2^-129) for binary128). n! is exact in T for every n used with T.
template <class T>
struct trig_coefficients {
    static constexpr T s3 = inv_factorial<T>(3, true), s5 = inv_factorial<T>(5, false),
                       s7 = inv_factorial<T>(7, true), s9 = inv_factorial<T>(9, false),
                       s11 = inv_factorial<T>(11, true), s13 = inv_factorial<T>(13, false),
                       s15 = inv_factorial<T>(15, true), s17 = inv_factorial<T>(17, false),
                       s19 = inv_factorial<T>(19, true), s21 = inv_factorial<T>(21, false);
    static constexpr T c4 = inv_factorial<T>(4, false), c6 = inv_factorial<T>(6, true),
                       c8 = inv_factorial<T>(8, false), c10 = inv_factorial<T>(10, true),
                       c12 = inv_factorial<T>(12, false), c14 = inv_factorial<T>(14, true),
                       c16 = inv_factorial<T>(16, false), c18 = inv_factorial<T>(18, true),
                       c20 = inv_factorial<T>(20, false), c22 = inv_factorial<T>(22, true);
    // binary128 only.
    static constexpr T s23 = inv_factorial<T>(23, true), s25 = inv_factorial<T>(25, false),
                       s27 = inv_factorial<T>(27, true), s29 = inv_factorial<T>(29, false),
                       s31 = inv_factorial<T>(31, true);
    static constexpr T c24 = inv_factorial<T>(24, false), c26 = inv_factorial<T>(26, true),
                       c28 = inv_factorial<T>(28, false), c30 = inv_factorial<T>(30, true);
};

// Horner tails, z = x^2, with M the product (CXFORM_POLY):
// sin(x) = x + x^3 (s3 + z SIN_TAIL), cos(x) = 1 - z/2 + z^2 COS_TAIL.
#define CXFORM_SIN_TAIL_53(M, K, z)                                                                \
    (K::s5 + M(z, K::s7 + M(z, K::s9 + M(z, K::s11 +                                               \
        M(z, K::s13 + M(z, K::s15 + M(z, K::s17)))))))
#define CXFORM_SIN_TAIL_64(M, K, z)                                                                \
    (K::s5 + M(z, K::s7 + M(z, K::s9 + M(z, K::s11 +                                               \
        M(z, K::s13 + M(z, K::s15 + M(z, K::s17 +                                                  \
        M(z, K::s19 + M(z, K::s21)))))))))
#define CXFORM_SIN_TAIL_113(M, K, z)                                                               \
    (K::s5 + M(z, K::s7 + M(z, K::s9 + M(z, K::s11 +                                               \
        M(z, K::s13 + M(z, K::s15 + M(z, K::s17 +                                                  \
        M(z, K::s19 + M(z, K::s21 + M(z, K::s23 +                                                  \
        M(z, K::s25 + M(z, K::s27 + M(z, K::s29 +                                                  \
        M(z, K::s31))))))))))))))
#define CXFORM_COS_TAIL_53(M, K, z)                                                                \
    (K::c4 + M(z, K::c6 + M(z, K::c8 + M(z, K::c10 +                                               \
        M(z, K::c12 + M(z, K::c14 + M(z, K::c16 +                                                  \
        M(z, K::c18))))))))
#define CXFORM_COS_TAIL_64(M, K, z)                                                                \
    (K::c4 + M(z, K::c6 + M(z, K::c8 + M(z, K::c10 +                                               \
        M(z, K::c12 + M(z, K::c14 + M(z, K::c16 +                                                  \
        M(z, K::c18 + M(z, K::c20 + M(z, K::c22))))))))))
#define CXFORM_COS_TAIL_113(M, K, z)                                                               \
    (K::c4 + M(z, K::c6 + M(z, K::c8 + M(z, K::c10 +                                               \
        M(z, K::c12 + M(z, K::c14 + M(z, K::c16 +                                                  \
        M(z, K::c18 + M(z, K::c20 + M(z, K::c22 +                                                  \
        M(z, K::c24 + M(z, K::c26 + M(z, K::c28 +                                                  \
        M(z, K::c30))))))))))))))

/// -1/6 = s3 + s3_lo (s3_lo exact to 2^-2p), and s3 split in halves for exact products.
template <class T>
struct sin_leading {
    static constexpr T s3 = trig_coefficients<T>::s3;
    static constexpr T s3_lo = [] {
        const dd<T> six_s3 = two_prod(T(6), s3);  // -1 - 6 s3 = -(1 + six_s3)
        return (-(T(1) + six_s3.hi) - six_s3.lo) / T(6);
    }();
    static constexpr T splitter = T((std::uint64_t(1) << ((digits<T> + 1) / 2)) + 1);
    static constexpr T s3_h = splitter * s3 - (splitter * s3 - s3);
    static constexpr T s3_l = s3 - s3_h;
};

/// sin(x + y) = hi + lo with |error| ~ 2^-(p+5) |sin|: x^3 is formed in double-T (Dekker
/// squares and products) and x^3 s3 exactly, so hi = fl(x + x^3 s3) with its exact error in lo
/// and only higher-order terms carry rounding errors (the error of hi + lo is measured in
/// docs/math.md through sin and cos). Declarations are grouped so that Clang counts few constexpr steps.
template <class T>
constexpr dd<T> sin_kernel(T x, T y) noexcept {
    using K = trig_coefficients<T>;
    using L = sin_leading<T>;
    const T tx = CXFORM_MUL(L::splitter, x), z = CXFORM_MUL(x, x);
    const T xh = tx - (tx - x), tz = CXFORM_MUL(L::splitter, z);
    const T xl = x - xh, zh = tz - (tz - z);
    const T zl = ((CXFORM_MUL(xh, xh) - z) + CXFORM_MUL(T(2) * xh, xl)) + CXFORM_MUL(xl, xl),
            zlo = z - zh, v = CXFORM_MUL(z, x);
    const T vl = ((((CXFORM_MUL(zh, xh) - v) + CXFORM_MUL(zh, xl)) + CXFORM_MUL(zlo, xh)) +
                  CXFORM_MUL(zlo, xl)) + CXFORM_MUL(zl, x),
            tv = CXFORM_MUL(L::splitter, v), p = CXFORM_MUL(v, L::s3);
    const T vh = tv - (tv - v), tail = digits<T> <= 53 ? CXFORM_POLY(CXFORM_SIN_TAIL_53, K, z)
                                     : digits<T> <= 64 ? CXFORM_POLY(CXFORM_SIN_TAIL_64, K, z)
                                                       : CXFORM_POLY(CXFORM_SIN_TAIL_113, K, z);
    const T vlo = v - vh, s = x + p;
    const T pl = (((CXFORM_MUL(vh, L::s3_h) - p) + CXFORM_MUL(vh, L::s3_l)) +
                  CXFORM_MUL(vlo, L::s3_h)) + CXFORM_MUL(vlo, L::s3_l);
    return {s, (p - (s - x)) + ((pl + (CXFORM_MUL(v, L::s3_lo) + CXFORM_MUL(vl, L::s3))) +
                                (CXFORM_MUL(z, CXFORM_MUL(v, tail) - CXFORM_MUL(T(0.5), y)) + y))};
}

/// cos(x + y) = hi + lo, with x^2 formed exactly (Dekker) so that 1 - x^2/2 carries no error
/// but the final rounding: w = 1 - x^2/2 rounded, lo = its exact error + the rest.
template <class T>
constexpr dd<T> cos_kernel(T x, T y) noexcept {
    using K = trig_coefficients<T>;
    constexpr T splitter = T((std::uint64_t(1) << ((digits<T> + 1) / 2)) + 1);
    const T t = CXFORM_MUL(splitter, x), z = CXFORM_MUL(x, x);
    const T xh = t - (t - x), hz = T(0.5) * z;
    const T xl = x - xh, w = T(1) - hz,
            tail = digits<T> <= 53 ? CXFORM_POLY(CXFORM_COS_TAIL_53, K, z)
                 : digits<T> <= 64 ? CXFORM_POLY(CXFORM_COS_TAIL_64, K, z)
                                   : CXFORM_POLY(CXFORM_COS_TAIL_113, K, z);
    const T zl = ((CXFORM_MUL(xh, xh) - z) + CXFORM_MUL(T(2) * xh, xl)) + CXFORM_MUL(xl, xl);
    return {w, (((T(1) - w) - hz) - T(0.5) * zl) +
                   (CXFORM_MUL(CXFORM_MUL(z, z), tail) - CXFORM_MUL(x, y))};
}

// (cos h - 1 + h^2/2) / h^4 and (sin h - h) / h^3 in p = h^2 for |h| <= 2^-9: 1/24 - p/720 and
// -1/6 + p/120 - p^2/5040, each coefficient rounded once (the first terms left out, h^8/8! and
// h^9/9!, are below 2^-87 and 2^-90 of the result).
#define CXFORM_COSH_TAIL(M, p) (0x1.5555555555555p-5 - M(p, 0x1.6c16c16c16c17p-10))
#define CXFORM_SINH_TAIL(M, p) \
    (-0x1.5555555555555p-3 + M(p, 0x1.1111111111111p-7 - M(p, 0x1.a01a01a01a01ap-13)))

/// double only: sin (q even) or cos (q odd) of x + y, negated when q & 2 (the function of
/// q pi/2 + x + y), for |x + y| <= pi/4 (1 + 2^-20), |y| <= 2^-52 |x|, as hi + lo within
/// 2^-69.4 |result| (the rounding test of the correctly rounded functions relies on this
/// bound). With a = i/256 nearest |x| (sin_cos_table), h = |x| - a (exact: Sterbenz),
/// |h| <= 2^-9, and (A, B) = (sin a, cos a) or (cos a, -sin a), each with the result's sign:
///     f(a + h + y') = A + B (h + y') + A (cos h - 1 - y' h) + B (sin h - h - y' h^2/2),
/// y' = y with the sign of x. B h is formed exactly as B27 h26 (a 27-bit head of B from the
/// table, h's 26-bit head) plus the small rest; h^2 = h26^2 (exact) + h_tail (h26 + h). (A
/// split of h at a fixed bit, cheaper, would leave h_tail large against a tiny h at i = 0.) Of
/// note are only the rounding of the product A (-h26^2/2) (2^-53 |A| h^2/2 <= 2^-72 |A|) and of
/// the final sum of the low part (the same), and sin h - h, ~h^3/6, formed with ~5 roundings
/// (5 2^-53 h^2/6 <= 2^-71.3 relative to the result). With |A| <= 2 |result| (sin at i = 1)
/// that is 2^-70 + 2^-71.3 + 2^-72 plus the table's 2^-80 and the series' 2^-87: below 2^-69.4.
/// Measured (with the reduction) by `math_accuracy --trig-fast-error`: docs/math.md. One
/// declaration, so Clang counts two constexpr steps.
constexpr dd<double> sin_cos_table_kernel(double x, double y, int q) noexcept {
    const double ax = x < 0.0 ? -x : x, yy = x < 0.0 ? -y : y,
        fi = CXFORM_DETAIL_NEAREST_INTEGER(double, ax * 256.0),  // nearest integer to 256 ax
        h = ax - fi * 0x1p-8,
        as = (x < 0.0 && (q & 1) == 0) != ((q & 2) != 0) ? -1.0 : 1.0, bs = (q & 1) ? -as : as,
        a_hi = as * sin_cos_table[static_cast<int>(fi)][2 * (q & 1)],
        a_lo = as * sin_cos_table[static_cast<int>(fi)][1 + 2 * (q & 1)],
        b27 = bs * sin_cos_table[static_cast<int>(fi)][6 - 2 * (q & 1)],
        b_rest = bs * sin_cos_table[static_cast<int>(fi)][7 - 2 * (q & 1)], b = b27 + b_rest,
        // h = h26 + h_tail (Veltkamp): h26 has 26 bits, |h_tail| <= 2^-27 |h|.
        th = CXFORM_MUL(134217729.0, h), hh = th - (th - h), hl = h - hh,
        m = CXFORM_MUL(b27, hh),  // exact: 27 + 26 bits
        me = CXFORM_MUL(b27, hl) + CXFORM_MUL(b_rest, h),
        p26 = CXFORM_MUL(hh, hh), p_rest = CXFORM_MUL(hl, hh + h), p = CXFORM_MUL(h, h),
        pp = CXFORM_MUL(p, p), hp = CXFORM_MUL(h, p),
        cpoly = CXFORM_POLY(CXFORM_COSH_TAIL, p), spoly = CXFORM_POLY(CXFORM_SINH_TAIL, p),
        // cos h - 1 + h26^2/2 - y' h, and sin h - h - y' h^2/2.
        ch = (-0.5 * p_rest - CXFORM_MUL(h, yy)) + CXFORM_MUL(pp, cpoly),
        sh = CXFORM_MUL(hp, spoly) - CXFORM_MUL(0.5 * p, yy),
        s = a_hi + m,  // exact sum s + (m - (s - a_hi)): |m| <= 2^-9 < |a_hi| or a_hi = 0
        // The small terms as a balanced sum, then the largest, A (-h26^2/2), rounded once.
        lo = ((((m - (s - a_hi)) + a_lo) + (me + CXFORM_MUL(b, yy))) +
              ((CXFORM_MUL(a_hi, ch) + CXFORM_MUL(a_lo, -0.5 * p26)) + CXFORM_MUL(b, sh))) +
             CXFORM_MUL(a_hi, -0.5 * p26),
        hi = s + lo;
    return {hi, lo - (hi - s)};
}

/// Both functions of sin_cos_table_kernel at once (double only): sin and cos of x + y, each
/// within 2^-69.4, sharing h and the series (for tan and sincos).
struct sin_cos_dd {
    dd<double> sin;
    dd<double> cos;
};
constexpr sin_cos_dd sin_cos_table_pair(double x, double y) noexcept {
    const double ax = x < 0.0 ? -x : x, yy = x < 0.0 ? -y : y,
        fi = CXFORM_DETAIL_NEAREST_INTEGER(double, ax * 256.0), h = ax - fi * 0x1p-8,
        sg = x < 0.0 ? -1.0 : 1.0,
        s_hi = sin_cos_table[static_cast<int>(fi)][0], s_lo = sin_cos_table[static_cast<int>(fi)][1],
        c_hi = sin_cos_table[static_cast<int>(fi)][2], c_lo = sin_cos_table[static_cast<int>(fi)][3],
        s27 = sin_cos_table[static_cast<int>(fi)][4], s_rest = sin_cos_table[static_cast<int>(fi)][5],
        c27 = sin_cos_table[static_cast<int>(fi)][6], c_rest = sin_cos_table[static_cast<int>(fi)][7],
        sb = s27 + s_rest, cb = c27 + c_rest,
        th = CXFORM_MUL(134217729.0, h), hh = th - (th - h), hl = h - hh,
        p26 = CXFORM_MUL(hh, hh), p_rest = CXFORM_MUL(hl, hh + h), p = CXFORM_MUL(h, h),
        pp = CXFORM_MUL(p, p), hp = CXFORM_MUL(h, p),
        cpoly = CXFORM_POLY(CXFORM_COSH_TAIL, p), spoly = CXFORM_POLY(CXFORM_SINH_TAIL, p),
        ch = (-0.5 * p_rest - CXFORM_MUL(h, yy)) + CXFORM_MUL(pp, cpoly),
        sh = CXFORM_MUL(hp, spoly) - CXFORM_MUL(0.5 * p, yy),
        // sin: A = S, B = C; cos: A = C, B = -S (as in sin_cos_table_kernel).
        ms = CXFORM_MUL(c27, hh), mes = CXFORM_MUL(c27, hl) + CXFORM_MUL(c_rest, h),
        mc = -CXFORM_MUL(s27, hh), mec = -(CXFORM_MUL(s27, hl) + CXFORM_MUL(s_rest, h)),
        ss = s_hi + ms, sc = c_hi + mc,
        los = ((((ms - (ss - s_hi)) + s_lo) + (mes + CXFORM_MUL(cb, yy))) +
               ((CXFORM_MUL(s_hi, ch) + CXFORM_MUL(s_lo, -0.5 * p26)) + CXFORM_MUL(cb, sh))) +
              CXFORM_MUL(s_hi, -0.5 * p26),
        loc = ((((mc - (sc - c_hi)) + c_lo) + (mec - CXFORM_MUL(sb, yy))) +
               ((CXFORM_MUL(c_hi, ch) + CXFORM_MUL(c_lo, -0.5 * p26)) - CXFORM_MUL(sb, sh))) +
              CXFORM_MUL(c_hi, -0.5 * p26),
        his = ss + los, hic = sc + loc;
    return {{sg * his, sg * (los - (his - ss))}, {hic, loc - (hic - sc)}};
}

#undef CXFORM_COSH_TAIL
#undef CXFORM_SINH_TAIL
#undef CXFORM_SIN_TAIL_53
#undef CXFORM_SIN_TAIL_64
#undef CXFORM_COS_TAIL_53
#undef CXFORM_COS_TAIL_64
#undef CXFORM_SIN_TAIL_113
#undef CXFORM_COS_TAIL_113

}  // namespace cxform::detail

CXFORM_FP_END
