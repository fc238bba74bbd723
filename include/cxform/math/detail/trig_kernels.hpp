// cxform — sine, cosine and tangent kernels on |x + y| <= pi/4 (1 + 2^-20), y a tail below
// ulp(x). Each is one polynomial in one expression (few Clang constexpr steps); the result is an
// unevaluated sum hi + lo so that tan, the angle functions and the callers round once.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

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

#undef CXFORM_SIN_TAIL_53
#undef CXFORM_SIN_TAIL_64
#undef CXFORM_COS_TAIL_53
#undef CXFORM_COS_TAIL_64
#undef CXFORM_SIN_TAIL_113
#undef CXFORM_COS_TAIL_113

}  // namespace cxform::detail

CXFORM_FP_END
