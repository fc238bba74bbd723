// cxform — constexpr atan, atan2, asin, acos (float, double, x87 and binary128 long double),
// results in radians; float and double correctly rounded.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <array>
#include <limits>
#include <type_traits>

#include "../scalar.hpp"
#include "bits.hpp"
#include "detail/atan_kernel.hpp"
#include "detail/constants.hpp"
#include "detail/correct_rounding.hpp"
#include "detail/float_rounding.hpp"
#include "detail/float_trig_int.hpp"
#include "detail/fp.hpp"
#include "detail/inverse_trig_accurate.hpp"
#include "detail/overloads.hpp"
#include "detail/wide_float.hpp"
#include "sqrt.hpp"

CXFORM_FP_BEGIN

namespace cxform {

namespace detail {

/// (-1)^k / (2k + 1), rounded once.
template <class T>
struct atan_coefficients {
    static constexpr T a3 = T(-1) / T(3), a5 = T(1) / T(5), a7 = T(-1) / T(7),
                       a9 = T(1) / T(9), a11 = T(-1) / T(11), a13 = T(1) / T(13),
                       a15 = T(-1) / T(15), a17 = T(1) / T(17);
    // binary128 only.
    static constexpr T a19 = T(-1) / T(19), a21 = T(1) / T(21), a23 = T(-1) / T(23),
                       a25 = T(1) / T(25), a27 = T(-1) / T(27), a29 = T(1) / T(29),
                       a31 = T(-1) / T(31);
};

// atan t - t = t^3 (a3 + z (a5 + ...)), z = t^2, x = t, with M the product (CXFORM_POLY).
#define CXFORM_ATAN_ODD_53(M, K, z, x)                                                          \
    M(M(x, z), K::a3 + M(z, K::a5 + M(z, K::a7 + M(z, K::a9 + M(z, K::a11 + M(z, K::a13 +      \
        M(z, K::a15)))))))
#define CXFORM_ATAN_ODD_64(M, K, z, x)                                                          \
    M(M(x, z), K::a3 + M(z, K::a5 + M(z, K::a7 + M(z, K::a9 + M(z, K::a11 + M(z, K::a13 +      \
        M(z, K::a15 + M(z, K::a17))))))))
#define CXFORM_ATAN_ODD_113(M, K, z, x)                                                         \
    M(M(x, z), K::a3 + M(z, K::a5 + M(z, K::a7 + M(z, K::a9 + M(z, K::a11 + M(z, K::a13 +      \
        M(z, K::a15 + M(z, K::a17 + M(z, K::a19 + M(z, K::a21 + M(z, K::a23 + M(z, K::a25 +    \
        M(z, K::a27 + M(z, K::a29 + M(z, K::a31)))))))))))))))

/// atan(v) for v = v.hi + v.lo in [0, 1 + 2^-50], as hi + lo with error ~2^-(p+10) relative.
/// atan v = atan c + atan t, c = k/8 nearest v, t = (v - c)/(1 + v c) in double-T, |t| <= 1/16;
/// atan t by its Taylor series to t^15 (double) / t^17 (x87 long double) / t^31 (binary128):
/// truncation < 2^-(p+12).
template <class T>
constexpr dd<T> atan_core(dd<T> v) noexcept {
    using C = trig_constants<T>;
    using K = atan_coefficients<T>;
    const int k = static_cast<int>(v.hi * T(8) + T(0.5));
    dd<T> t = v;
    if (k != 0) {
        const T c = T(k) * T(0.125);
        const dd<T> num = fast_two_sum(v.hi - c, v.lo);  // v.hi - c exact (Sterbenz)
        const dd<T> vc = two_prod(v.hi, c);
        const dd<T> den = fast_two_sum(T(1), vc.hi);
        t = dd_div(num, dd<T>{den.hi, den.lo + (vc.lo + CXFORM_MUL(v.lo, c))});
    }
    const T z = CXFORM_MUL(t.hi, t.hi);
    T p;
    if constexpr (digits<T> <= 53) {
        p = CXFORM_POLY(CXFORM_ATAN_ODD_53, K, z, t.hi);
    } else if constexpr (digits<T> <= 64) {
        p = CXFORM_POLY(CXFORM_ATAN_ODD_64, K, z, t.hi);
    } else {
        p = CXFORM_POLY(CXFORM_ATAN_ODD_113, K, z, t.hi);
    }
    const dd<T> s = two_sum(C::atan_hi[k], t.hi);
    return fast_two_sum(s.hi, s.lo + (C::atan_lo[k] + (t.lo + p)));
}

#undef CXFORM_ATAN_ODD_53
#undef CXFORM_ATAN_ODD_64
#undef CXFORM_ATAN_ODD_113

/// atan(n / d) in [0, pi/2] for n >= 0, d > 0 given as hi + lo, within range for two_prod.
template <class T>
constexpr dd<T> atan_ratio(dd<T> n, dd<T> d) noexcept {
    using C = trig_constants<T>;
    if (n.hi <= d.hi) return atan_core(dd_div(n, d));
    const dd<T> a = atan_core(dd_div(d, n));
    const dd<T> s = two_sum(C::pio2_hi, -a.hi);
    return fast_two_sum(s.hi, s.lo + (C::pio2_lo - a.lo));
}

/// pi - (a.hi + a.lo), as hi + lo.
template <class T>
constexpr dd<T> pi_minus(dd<T> a) noexcept {
    using C = trig_constants<T>;
    const dd<T> s = two_sum(C::pi_hi, -a.hi);
    return fast_two_sum(s.hi, s.lo + (C::pi_lo - a.lo));
}

/// sqrt(1 - x^2) for 0 <= x < 1, as hi + lo (1 - x^2 formed exactly).
template <class T, bool Fused = CXFORM_DETAIL_FUSED_DEFAULT>
constexpr dd<T> sqrt_one_minus_square(T x) noexcept {
    const dd<T> x2 = two_prod<T, Fused>(x, x);
    const dd<T> w0 = two_sum(T(1), -x2.hi);
    const dd<T> w = fast_two_sum(w0.hi, w0.lo - x2.lo);
    const T s = cxform::sqrt(w.hi);
    const dd<T> s2 = two_prod<T, Fused>(s, s);
    return fast_two_sum(s, (((w.hi - s2.hi) - s2.lo) + w.lo) / (T(2) * s));
}

template <class T>
inline constexpr T atan_tiny = digits<T> == 53 ? T(0x1p-27) : digits<T> == 64 ? T(0x1p-33L) : T(0x1p-58L);

template <class T>
    requires(!std::is_same_v<T, double>)
constexpr T atan_impl(T x) noexcept {
    using C = trig_constants<T>;
    if (is_nan(x)) return std::numeric_limits<T>::quiet_NaN();
    const T ax = x < T(0) ? -x : x;
    if (ax < atan_tiny<T>) return x;  // atan x = x - x^3/3 rounds to x
    T r;
    if (ax > pow2<T>(digits<T> + 3)) {
        r = C::pio2_hi;  // pi/2 - 1/x, 1/x < 2^-(p+3): rounds to pi/2 (also for x = inf)
    } else if (ax <= T(1)) {
        const dd<T> a = atan_core(dd<T>{ax, T(0)});
        r = a.hi + a.lo;
    } else {
        const dd<T> a = atan_ratio(dd<T>{ax, T(0)}, dd<T>{T(1), T(0)});
        r = a.hi + a.lo;
    }
    return x < T(0) ? -r : r;
}

/// atan2 where y or x is zero, infinite or NaN (Annex F), exact or a constant rounded once.
template <class T>
constexpr T atan2_special(T y, T x) noexcept {
    using C = trig_constants<T>;
    constexpr T inf = std::numeric_limits<T>::infinity();
    if (is_nan(x) || is_nan(y)) return std::numeric_limits<T>::quiet_NaN();
    const bool yneg = signbit(y), xneg = signbit(x);
    const T ay = yneg ? -y : y, ax = xneg ? -x : x;
    const T r = exactly_equal(ay, T(0)) ? (xneg ? C::pi_hi : T(0))  // (±0, -0 or x < 0) = ±pi
              : exactly_equal(ay, inf)  ? (exactly_equal(ax, inf) ? (xneg ? T(3) * C::pio4_hi : C::pio4_hi)
                                                                  : C::pio2_hi)
              : exactly_equal(ax, inf)  ? (xneg ? C::pi_hi : T(0))
                                        : C::pio2_hi;  // x = ±0
    return yneg ? -r : r;
}

template <class T>
    requires(!std::is_same_v<T, double>)
constexpr T atan2_impl(T y, T x) noexcept {
    using C = trig_constants<T>;
    constexpr T inf = std::numeric_limits<T>::infinity();
    const bool yneg = y < T(0), xneg = x < T(0);
    const T ay = yneg ? -y : y, ax = xneg ? -x : x;
    if (!(ay > T(0) && ay < inf && ax > T(0) && ax < inf)) return atan2_special(y, x);
    T r;
    const int ey = detail::exponent_of(ay), ex = detail::exponent_of(ax);
    if (ey - ex > digits<T> + 3) {
        r = C::pio2_hi;  // pi/2 -+ a quotient below 2^-(p+2): rounds to pi/2
    } else if (ex - ey > digits<T> + 3) {
        // atan(q) = q (1 - q^2/3 ...) rounds to q; beside pi it vanishes.
        r = xneg ? C::pi_hi + (C::pi_lo - ay / ax) : ay / ax;
    } else {
        const T ys = scale_by_pow2(ay, -ex), xs = scale_by_pow2(ax, -ex);  // exact, x in [1, 2)
        dd<T> a = atan_ratio(dd<T>{ys, T(0)}, dd<T>{xs, T(0)});
        if (xneg) a = pi_minus(a);
        r = a.hi + a.lo;
    }
    return yneg ? -r : r;
}

// double: correctly rounded. The fast path (atan_table_kernel, within 2^-69.1) decides when
// rounds_clearly says so, the accurate path (inverse_trig_accurate.hpp) otherwise. Plain
// overloads rather than branches of the templates, for Clang's constexpr step count.

/// The fast path's error bound for rounds_clearly: atan_table_kernel's 2^-69.1; octant_angle
/// adds 2^-105 (its base m pi/2 is at least twice the angle it adds or subtracts), and asin's and
/// acos's sqrt(1 - x^2) in double-double (2^-103) moves atan(n / d) relatively by less than
/// that. Measured: `math_accuracy --atan-fast-error` (docs/math.md).
inline constexpr double atan_fast_bound = 0x1p-68;

template <bool Fused = CXFORM_DETAIL_FUSED_DEFAULT>
constexpr double atan_impl(double x) noexcept {
    if (is_nan(x)) return std::numeric_limits<double>::quiet_NaN();
    const double ax = x < 0.0 ? -x : x;
    if (ax < 0x1p-27) return x;  // atan x = x - x^3/3 rounds to x
    // pi/2 - 1/x with 1/x below 2^-56 (1/16 ulp) beside pio2_lo (0.28 ulp): rounds to pio2_hi.
    if (ax > 0x1p56) return x < 0.0 ? -trig_constants<double>::pio2_hi : trig_constants<double>::pio2_hi;
    CXFORM_DETAIL_FOLDED(__builtin_atan, x)
    const dd<double> a = ax <= 1.0 ? atan_table_kernel<Fused>({ax, 0.0}, {1.0, 0.0})
                                   : octant_angle(atan_table_kernel<Fused>({1.0, 0.0}, {ax, 0.0}), 1, true);
    const double r = CXFORM_DETAIL_ROUNDS_CLEARLY(a, atan_fast_bound) ? a.hi + a.lo
                   : ax <= 1.0 ? inverse_trig_accurate(to_wide(ax), wide_one, 0, false)
                               : inverse_trig_accurate(wide_one, to_wide(ax), 1, true);
    return x < 0.0 ? -r : r;
}

/// y / x for 0 < y < x 2^-55.6 (finite), as atan(y / x) correctly rounded: atan q = q - q^3/3
/// lies within q 2^-112.8 below q, while q, a quotient of two 53-bit integers times a power of
/// two, is exactly representable, exactly a midpoint (subnormal results only), or at least
/// q 2^-107 from both kinds (the numerator of q - m is a nonzero integer times a power of two
/// no smaller than q 2^-107 over the denominator). So atan q rounds as q does, except that an
/// exact midpoint rounds toward zero: when q rounded up to even, q - 2^-1074.
constexpr double atan_of_tiny_quotient(double y, double x) noexcept {
    const double q = y / x;
    if (!(q <= 0x1p-1022)) return q;  // normal results (and 2^-1022, rounded up from below)
    const wide_float below = to_wide(q) - wide_float{{std::uint64_t(1) << 63, 0, 0}, -1075, false},
                     p = below * to_wide(x), wy = to_wide(y);
    const bool midpoint = p.e == wy.e && p.m[0] == wy.m[0] && p.m[1] == wy.m[1] && p.m[2] == wy.m[2] && !p.neg;
    return midpoint ? q - std::numeric_limits<double>::denorm_min() : q;
}

template <bool Fused = CXFORM_DETAIL_FUSED_DEFAULT>
constexpr double atan2_impl(double y, double x) noexcept {
    using C = trig_constants<double>;
    constexpr double inf = std::numeric_limits<double>::infinity();
    const bool yneg = y < 0.0, xneg = x < 0.0;
    const double ay = yneg ? -y : y, ax = xneg ? -x : x;
    if (!(ay > 0.0 && ay < inf && ax > 0.0 && ax < inf)) return atan2_special(y, x);
    CXFORM_DETAIL_FOLDED(__builtin_atan2, y, x)
    double r;
    // The quotient's extremes by products that cannot overflow (2^-56 times y or x, within a
    // quarter of the product where it is subnormal, and 0 only where no quotient that far out
    // exists: 2^-1074 / x > 2^-56 for x < 2^-1018).
    if (ax < 0x1p-56 * ay) {
        r = C::pio2_hi;  // pi/2 -+ a quotient below 2^-55.6 (1/12 ulp) beside pio2_lo (0.28 ulp)
    } else if (ay < 0x1p-56 * ax) {
        // pi - q: q below 2^-55.6 (1/24 ulp) beside pi_lo (0.28 ulp) rounds to pi_hi.
        r = xneg ? C::pi_hi : atan_of_tiny_quotient(ay, ax);
    } else {
        // |y / x| in [2^-56.4, 2^56.4]; far from 1, both are scaled exactly so that x is in
        // [1, 2) (atan_table_kernel's range). The octant: m pi/2 -+ atan(n / d), n <= d.
        const bool scaled = !(ax >= 0x1p-300 && ax <= 0x1p300);
        const double xs = scaled ? scale_by_pow2(ax, -exponent_of(ax)) : ax,
                     ys = scaled ? scale_by_pow2(ay, -exponent_of(ax)) : ay;
        const atan2_octant o = octant_of(ys, xs, xneg);
        const dd<double> a = octant_angle(atan_table_kernel<Fused>({o.n, 0.0}, {o.d, 0.0}), o.m, o.minus);
        r = CXFORM_DETAIL_ROUNDS_CLEARLY(a, atan_fast_bound)
                ? a.hi + a.lo
                : inverse_trig_accurate(to_wide(o.n), to_wide(o.d), o.m, o.minus);
    }
    return yneg ? -r : r;
}

template <bool Fused = CXFORM_DETAIL_FUSED_DEFAULT>
constexpr double asin_impl(double x) noexcept {
    if (!(x >= -1.0 && x <= 1.0)) return std::numeric_limits<double>::quiet_NaN();
    const double ax = x < 0.0 ? -x : x;
    if (ax < 0x1p-27) return x;  // asin x = x + x^3/6 rounds to x
    CXFORM_DETAIL_FOLDED(__builtin_asin, x)
    double r = trig_constants<double>::pio2_hi;
    if (!exactly_equal(ax, 1.0)) {
        // asin x = atan(x / s), s = sqrt(1 - x^2); pi/2 - atan(s / x) above the diagonal.
        const dd<double> s = sqrt_one_minus_square<double, Fused>(ax);
        const bool steep = ax > s.hi;
        const dd<double> a = steep ? octant_angle(atan_table_kernel<Fused>(s, {ax, 0.0}), 1, true)
                                   : atan_table_kernel<Fused>({ax, 0.0}, s);
        r = CXFORM_DETAIL_ROUNDS_CLEARLY(a, atan_fast_bound)
                ? a.hi + a.lo
                : steep ? inverse_trig_accurate(wide_sqrt_one_minus_square(ax, s.hi), to_wide(ax), 1, true)
                        : inverse_trig_accurate(to_wide(ax), wide_sqrt_one_minus_square(ax, s.hi), 0, false);
    }
    return x < 0.0 ? -r : r;
}

template <bool Fused = CXFORM_DETAIL_FUSED_DEFAULT>
constexpr double acos_impl(double x) noexcept {
    if (!(x >= -1.0 && x <= 1.0)) return std::numeric_limits<double>::quiet_NaN();
    if (exactly_equal(x, 1.0)) return 0.0;
    if (exactly_equal(x, -1.0)) return trig_constants<double>::pi_hi;
    CXFORM_DETAIL_FOLDED(__builtin_acos, x)
    // acos |x| = atan(s / |x|), s = sqrt(1 - x^2), or pi/2 - atan(|x| / s) below the diagonal;
    // acos x = pi - acos |x| for x < 0. Below 2^-60, atan(|x| / s) is |x| to 2^-120.
    const bool xneg = x < 0.0;
    const double ax = xneg ? -x : x;
    const dd<double> s = sqrt_one_minus_square<double, Fused>(ax);
    const bool flat = s.hi <= ax, minus = flat ? xneg : !xneg;
    const int m = flat ? (xneg ? 2 : 0) : 1;
    const dd<double> a = octant_angle(flat ? atan_table_kernel<Fused>(s, {ax, 0.0})
                                      : ax < 0x1p-60 ? dd<double>{ax, 0.0}
                                                     : atan_table_kernel<Fused>({ax, 0.0}, s),
                                      m, minus);
    return CXFORM_DETAIL_ROUNDS_CLEARLY(a, atan_fast_bound) ? a.hi + a.lo
           : flat ? inverse_trig_accurate(wide_sqrt_one_minus_square(ax, s.hi), to_wide(ax), m, minus)
                  : inverse_trig_accurate(to_wide(ax), wide_sqrt_one_minus_square(ax, s.hi), 1, minus);
}

/// atan2 for float, correctly rounded. Special values (zeros, infinities, NaN) as atan2_impl,
/// whose values are exact or a constant rounded to double, then to float: those are correctly
/// rounded (static_tests/math_special.cpp). Otherwise, with q = |y/x|:
/// - q < 2^-26 and x > 0: atan q = q (1 - q^2/3 + ...) lies within q 2^-52 below q, while q, a
///   quotient of two 24-bit integers times a power of two, is either exactly a float midpoint
///   or at least q 2^-48 from every one (normal and subnormal results alike: the numerator of
///   q - m is a nonzero integer times a power of two no smaller than q 2^-48 over the
///   denominator). So atan q rounds as q does (q in double-double), ties toward zero.
/// - else double's fast path (atan_table_kernel in its octant, within 2^-69.1: atan_fast_bound)
///   decides unless it lies within that bound of a float midpoint (about 2^-43 of the inputs),
///   where double's accurate path in 192 bits (inverse_trig_wide, 2^-182) decides, rounded to
///   float once. CORE-MATH's search (every 25-bit result >= 2^-7: the continued fractions of
///   its tangent) finds no input nearer to a midpoint than 2^-77 relative (52 identical bits
///   after the round bit), so that decides all of them; below 2^-7 (2^-26 <= q < 2^-7) no
///   search or proof covers it: that none of the 2^64 inputs comes within 2^-182 of a float
///   midpoint is the probabilistic estimate the double functions rest on (docs/math.md). Out of
///   line at run time, where it is the fast path's fallback.
[[gnu::noinline, gnu::cold]] constexpr float atan2_float(float yf, float xf) noexcept {
    constexpr double inf = std::numeric_limits<double>::infinity();
    const double y = static_cast<double>(yf), x = static_cast<double>(xf);
    const bool yneg = signbit(y), xneg = signbit(x);
    const double ay = yneg ? -y : y, ax = xneg ? -x : x;
    if (!(ay > 0.0 && ay < inf && ax > 0.0 && ax < inf))
        return static_cast<float>(atan2_impl(y, x));
    const int ey = exponent_of(ay), ex = exponent_of(ax);
    const double ys = scale_by_pow2(ay, -ex), xs = scale_by_pow2(ax, -ex);  // exact, xs in [1, 2)
    float r;
    if (ex - ey >= 27 && !xneg) {
        const dd<double> q = dd_div(dd<double>{ys, 0.0}, dd<double>{xs, 0.0});
        const float_split s = split_at_midpoint(q.hi, q.lo);  // ys / xs = |y / x|
        const float toward_zero = s.nearer < s.farther ? s.nearer : s.farther;
        r = s.dist > 0.0 ? s.nearer : s.dist < 0.0 ? s.farther : toward_zero;
    } else {
        // The octant as in atan2_impl: m pi/2 -+ atan(n / d), n <= d, both in [2^-277, 2^278].
        const atan2_octant o = octant_of(ys, xs, xneg);
        const dd<double> a = octant_angle(atan_table_kernel({o.n, 0.0}, {o.d, 0.0}), o.m, o.minus);
        const float_split s = split_at_midpoint(a.hi, a.lo);
        const double bound = a.hi * atan_fast_bound;
        r = s.dist > bound    ? s.nearer
          : s.dist < -bound ? s.farther
                            : to_nearest<float>(inverse_trig_wide(to_wide(o.n), to_wide(o.d), o.m, o.minus));
    }
    return yneg ? -r : r;
}

template <class T>
    requires(!std::is_same_v<T, double>)
constexpr T asin_impl(T x) noexcept {
    using C = trig_constants<T>;
    if (!(x >= T(-1) && x <= T(1))) return std::numeric_limits<T>::quiet_NaN();
    const T ax = x < T(0) ? -x : x;
    if (ax < atan_tiny<T>) return x;  // asin x = x + x^3/6 rounds to x
    T r;
    if (exactly_equal(ax, T(1))) {
        r = C::pio2_hi;
    } else {
        const dd<T> a = atan_ratio(dd<T>{ax, T(0)}, sqrt_one_minus_square(ax));
        r = a.hi + a.lo;
    }
    return x < T(0) ? -r : r;
}

template <class T>
    requires(!std::is_same_v<T, double>)
constexpr T acos_impl(T x) noexcept {
    using C = trig_constants<T>;
    if (!(x >= T(-1) && x <= T(1))) return std::numeric_limits<T>::quiet_NaN();
    const T ax = x < T(0) ? -x : x;
    if (ax < atan_tiny<T>) return C::pio2_hi + (C::pio2_lo - x);
    if (exactly_equal(x, T(1))) return T(0);
    if (exactly_equal(x, T(-1))) return C::pi_hi;
    dd<T> a = atan_ratio(sqrt_one_minus_square(ax), dd<T>{ax, T(0)});
    if (x < T(0)) a = pi_minus(a);
    return a.hi + a.lo;
}

// float at run time where double arithmetic is in hardware, as for sin, cos and tan (trig.hpp):
// plain double evaluations below give atan and atan2 within 2^-50.1, asin and acos within
// 2^-40.9 (fewer than 2^12.1 double ulps); unless the result lies within 64 double ulps (2^-47
// relative; asin and acos: 2^13, about one result in 2^15 then) of a float midpoint
// (float_rounding_decided), rounding it is the correctly rounded float, which the double path
// gives too, so the bits are the same and constant evaluation keeps the double path alone.
// Each is written once with madd<Fused> (math/detail/fp.hpp): separate products and sums, or
// fused multiply-adds, each rounding counted in the bounds below either way. Checked on every
// input, with and without FMA (bench/math/exhaustive_float.sh).

/// The rounding test's window (float_rounding_decided) of asin and acos.
inline constexpr std::uint32_t asin_acos_float_window = 1u << 13;

/// An estimate of 1/d for a float d in [2^-125, 2^125], within 1.5 2^-12 relative, in a few
/// cycles: x86's rcpss (the bound of Intel's and AMD's manuals; the exact values may differ
/// between CPUs, which changes only the table row atan_octant_in_double picks, never its bound
/// or the float returned), else the division.
[[gnu::always_inline]] inline float reciprocal_estimate(float d) noexcept {
#if defined(__SSE__)
    using v4sf = float __attribute__((vector_size(16)));
    return __builtin_ia32_rcpss(v4sf{d, 0.0f, 0.0f, 0.0f})[0];
#else
    return 1.0f / d;
#endif
}

/// m pi/2 + atan(n / d) (- atan(n / d) where `octant` says so) for floats 0 <= n <= d, d in
/// [2^-125, 2^125], in plain double with one division and no branch, within 2^-50.1 relative;
/// octant 0: atan, 1: pi/2 - atan, 2: pi - atan, 3: pi/2 + atan (steep + 2 xneg for atan2):
/// - c = q rounded to a multiple of 2^-8, q = n reciprocal_estimate(d) in float (|q - n/d| <=
///   (1.5 2^-12 + 2^-24) n/d), so |n/d - c| <= 0.594 2^-8 = 2^-8.75 and c <= 1.
/// - t = (n - c d) / (d + c n) = tan(atan(n/d) - atan c): the numerator exact (c d has at most
///   33 bits, and it and n lie within 34 bits of each other), the denominator and the quotient
///   rounded (2^-52 relative); |t| <= 2^-8.75; atan t = t + t z (-1/3 + z/5) (truncation t^7/7,
///   2^-55.3 relative).
/// - atan c from atan_table (hi + lo, 2^-106), the result (m pi/2 +- atan c hi) + ((m pi/2 lo
///   +- atan c lo) +- atan t). For m = 0 the result R is atan(n/d): with c = 0 it is about t;
///   else R >= atan(0.406 2^-8) and |t| <= 1.47 R, so t's error, the truncation and the three
///   sums (2^-53 of at most 1.5 R each, the last of R) give 2^-50.1. For m = 1, 2 the result is
///   at least pi/4 >= atan(n/d) and the first sum's rounding dominates.
template <bool Fused>
[[gnu::always_inline]] inline double atan_octant_in_double(float n, float d, unsigned octant) noexcept {
    using C = trig_constants<double>;
#if defined(__FAST_MATH__) && !defined(__clang__)
    const float cf = CXFORM_DETAIL_NEAREST_INTEGER(float, (n * reciprocal_estimate(d)) * 256.0f) * 0x1p-8f;
#else
    // 1.5 2^15: float's ulp there is 2^-8.
    const float cf = (n * reciprocal_estimate(d) + 0x1.8p15f) - 0x1.8p15f;
#endif
    // The sign and m pi/2 from a table, not from branches the compilers make of selects (they
    // mispredict half the time on random quadrants: measured 16 ns instead of 6 per call).
    static constexpr double octants[4][3] = {{1.0, 0.0, 0.0},
                                             {-1.0, C::pio2_hi, C::pio2_lo},
                                             {-1.0, C::pi_hi, C::pi_lo},
                                             {1.0, C::pio2_hi, C::pio2_lo}};
    const double(&o)[3] = octants[octant & 3u];
    const double(&a)[2] = atan_table[static_cast<int>(cf * 256.0f)];
    const double s = o[0], c = static_cast<double>(cf), nd = static_cast<double>(n),
                 dd = static_cast<double>(d),
                 t = (CXFORM_DETAIL_MUL_RUN_TIME(s, nd) - CXFORM_DETAIL_MUL_RUN_TIME(s * c, dd)) /
                     madd<Fused>(c, nd, dd),
                 z = CXFORM_DETAIL_MUL_RUN_TIME(t, t),
                 p = madd<Fused>(CXFORM_DETAIL_MUL_RUN_TIME(t, z),
                                 madd<Fused>(z, 0x1.999999999999ap-3, -0x1.5555555555555p-2), t);
    return madd<Fused>(s, a[0], o[1]) + (madd<Fused>(s, a[1], o[2]) + p);
}

/// atan x for a float 2^-12 <= |x| <= 2^24 in double, within 2^-50.1: atan(|x| / 1), or pi/2 -
/// atan(1 / |x|) above 1 (atan_octant_in_double), with x's sign.
template <bool Fused>
[[gnu::always_inline]] inline double atan_float_in_double(float x) noexcept {
    const float ax = __builtin_fabsf(x);
    return __builtin_copysign(atan_octant_in_double<Fused>(ax < 1.0f ? ax : 1.0f, ax > 1.0f ? ax : 1.0f,
                                                           ax > 1.0f ? 1u : 0u),
                              static_cast<double>(x));
}

/// z P(z), within 2^-41.97 of asin(sqrt z) / sqrt z - 1 for 0 <= z <= 1/4: P = asin_float_poly
/// (constants.hpp, degree 8, 2^-39.98 from its function, times z <= 1/4) in Estrin's scheme,
/// whose roundings move the result by less than 2^-57 of asin(sqrt z) / sqrt z (P ~ 1/6,
/// z P <= 0.05).
template <bool Fused>
[[gnu::always_inline]] inline double asin_series_in_double(double z) noexcept {
#define CXFORM_DETAIL_M CXFORM_DETAIL_MUL_RUN_TIME
    const double* c = asin_float_poly;
    const double z2 = CXFORM_DETAIL_M(z, z), z4 = CXFORM_DETAIL_M(z2, z2),
                 p0 = madd<Fused>(z2, madd<Fused>(z, c[3], c[2]), madd<Fused>(z, c[1], c[0])),
                 p1 = madd<Fused>(z2, madd<Fused>(z, c[7], c[6]), madd<Fused>(z, c[5], c[4]));
    return CXFORM_DETAIL_M(z, madd<Fused>(z4, madd<Fused>(z4, c[8], p1), p0));
#undef CXFORM_DETAIL_M
}

/// asin x (acos x, when `acos`) for a float 2^-12 <= |x| < 1 in double, within 2^-40.9, with no
/// division: for |x| <= 1/2, w = asin |x| = |x| + |x| (z P(z)), z = x^2 (2^-41.96 relative: the
/// series, the sum and z's rounding); above, z = (1 - |x|) / 2 (exact), s = sqrt z and w =
/// asin s the same way (s's rounding more), asin |x| = pi/2 - 2 w and acos x = 2 w or pi - 2 w
/// (2 w <= pi/3 against a result >= pi/6: twice w's, 2^-40.95, two roundings more); acos x =
/// pi/2 - asin x below 1/2 (>= pi/3: half w's).
template <bool Fused>
[[gnu::always_inline]] inline double asin_acos_float_in_double(double x, bool acos) noexcept {
    using C = trig_constants<double>;
    const bool xneg = x < 0.0;
    const double ax = xneg ? -x : x;
    const bool outer = ax > 0.5;
    const double z = outer ? 0.5 * (1.0 - ax) : CXFORM_DETAIL_MUL_RUN_TIME(ax, ax),
                 s = !outer ? ax
                     : has_sqrt_instruction<double> ? sqrt_instruction(z)  // z >= 2^-25
                                                    : cxform::sqrt(z),
                 w = madd<Fused>(s, asin_series_in_double<Fused>(z), s);
    if (acos)
        return outer ? (xneg ? (C::pi_hi - 2.0 * w) + C::pi_lo : 2.0 * w)
                     : (C::pio2_hi - (xneg ? -w : w)) + C::pio2_lo;
    const double r = outer ? (C::pio2_hi - 2.0 * w) + C::pio2_lo : w;
    return xneg ? -r : r;
}

/// atan2 of floats y, x with |y/x| in [2^-100, 2^100] and max(|y|, |x|) in [2^-125, 2^125]
/// (results in the float normal range), in double, within 2^-50.1: atan_octant_in_double of the
/// smaller magnitude over the larger, placed as atan2_impl places it, with y's sign.
template <bool Fused>
[[gnu::always_inline]] inline double atan2_float_in_double(float y, float x) noexcept {
    const float ay = __builtin_fabsf(y), ax = __builtin_fabsf(x);
    const unsigned octant = static_cast<unsigned>(ay > ax) | (std::bit_cast<std::uint32_t>(x) >> 30 & 2u);
    return __builtin_copysign(atan_octant_in_double<Fused>(ay < ax ? ay : ax, ay > ax ? ay : ax, octant),
                              static_cast<double>(y));
}

// The float inputs whose double evaluation rounds to the wrong float (float_rounding.hpp), with
// the correctly rounded results: every one of the 2^32 inputs was checked by
// `bench/math/exhaustive_float.sh BUILD asin acos atan` (docs/math.md).
// In each case the double evaluation is exactly the midpoint between two floats, and rounding
// it to even goes the wrong way.
inline constexpr std::array<float_correction, 0> asin_float_corrections{};
inline constexpr std::array<float_correction, 2> acos_float_corrections{{
    {0x328885a3u, 0x3fc90fdbu},  // acos(0x1.110b46p-26) = 0x1.921fb6p+0
    {0x39826222u, 0x3fc907b5u},  // acos(0x1.04c444p-12) = 0x1.920f6ap+0
}};
inline constexpr std::array<float_correction, 2> atan_float_corrections{{
    {0x3d8d6b23u, 0x3d8d31c3u},  // atan(0x1.1ad646p-4) = 0x1.1a6386p-4
    {0xbd8d6b23u, 0xbd8d31c3u},  // atan(-0x1.1ad646p-4) = -0x1.1a6386p-4
}};

/// atan, asin and acos of a float x by the double path (correctly rounded, rounded to float,
/// corrected from the lists above): constant evaluation's result, and the run-time fallback,
/// out of line so that the fast paths' frames stay small (the fallback a tail call).
[[gnu::noinline, gnu::cold]] constexpr float atan_float_accurate(float x) noexcept {
    const double y = atan_impl(static_cast<double>(x));
    return CXFORM_DETAIL_FLOAT_RESULT(x, y, atan_float_corrections);
}
[[gnu::noinline, gnu::cold]] constexpr float asin_float_accurate(float x) noexcept {
    const double y = asin_impl(static_cast<double>(x));
    return CXFORM_DETAIL_FLOAT_RESULT(x, y, asin_float_corrections);
}
[[gnu::noinline, gnu::cold]] constexpr float acos_float_accurate(float x) noexcept {
    const double y = acos_impl(static_cast<double>(x));
    return CXFORM_DETAIL_FLOAT_RESULT(x, y, acos_float_corrections);
}

/// atan, asin, acos and atan2 of floats at run time where double arithmetic is in hardware: the
/// evaluations above rounded to float where the inputs are in their ranges and
/// float_rounding_decided says the rounding is the correct one, else the accurate path. Whole
/// functions, so that the FMA clones below return the float.
template <bool Fused>
[[gnu::always_inline]] inline float atan_float_fast(float x) noexcept {
    if (float_magnitude_within(x, 0x1p-12f, 0x1p24f)) {
        const double v = atan_float_in_double<Fused>(x);
        if (float_rounding_decided(v)) return static_cast<float>(v);
    }
    return atan_float_accurate(x);
}
template <bool Fused>
[[gnu::always_inline]] inline float asin_float_fast(float x) noexcept {
    if (float_magnitude_within(x, 0x1p-12f, 0x1.fffffep-1f)) {
        const double v = asin_acos_float_in_double<Fused>(static_cast<double>(x), false);
        if (float_rounding_decided<asin_acos_float_window>(v)) return static_cast<float>(v);
    }
    return asin_float_accurate(x);
}
template <bool Fused>
[[gnu::always_inline]] inline float acos_float_fast(float x) noexcept {
    if (float_magnitude_within(x, 0x1p-12f, 0x1.fffffep-1f)) {
        const double v = asin_acos_float_in_double<Fused>(static_cast<double>(x), true);
        if (float_rounding_decided<asin_acos_float_window>(v)) return static_cast<float>(v);
    }
    return acos_float_accurate(x);
}
template <bool Fused>
[[gnu::always_inline]] inline float atan2_float_fast(float y, float x) noexcept {
    const double ay = y < 0.0f ? -static_cast<double>(y) : static_cast<double>(y),
                 ax = x < 0.0f ? -static_cast<double>(x) : static_cast<double>(x),
                 big = ay > ax ? ay : ax;
    if (ay >= ax * 0x1p-100 && ay <= ax * 0x1p100 && big >= 0x1p-125 && big <= 0x1p125) {
        const double v = atan2_float_in_double<Fused>(y, x);
        if (float_rounding_decided(v)) return static_cast<float>(v);
    }
    return atan2_float(y, x);
}

/// The fast paths as the build compiles them, as sin_float_default (trig.hpp).
CXFORM_DETAIL_DEFAULT_CLONE float atan_float_default(float x) noexcept {
    return atan_float_fast<CXFORM_DETAIL_FAST_FMA>(x);
}
CXFORM_DETAIL_DEFAULT_CLONE float asin_float_default(float x) noexcept {
    return asin_float_fast<CXFORM_DETAIL_FAST_FMA>(x);
}
CXFORM_DETAIL_DEFAULT_CLONE float acos_float_default(float x) noexcept {
    return acos_float_fast<CXFORM_DETAIL_FAST_FMA>(x);
}
CXFORM_DETAIL_DEFAULT_CLONE float atan2_float_default(float y, float x) noexcept {
    return atan2_float_fast<CXFORM_DETAIL_FAST_FMA>(y, x);
}
#if CXFORM_DETAIL_FMA_DISPATCH
CXFORM_DETAIL_FMA_CLONE float atan_float_fused(float x) noexcept { return atan_float_fast<true>(x); }
CXFORM_DETAIL_FMA_CLONE float asin_float_fused(float x) noexcept { return asin_float_fast<true>(x); }
CXFORM_DETAIL_FMA_CLONE float acos_float_fused(float x) noexcept { return acos_float_fast<true>(x); }
CXFORM_DETAIL_FMA_CLONE float atan2_float_fused(float y, float x) noexcept {
    return atan2_float_fast<true>(y, x);
}
#endif

#if CXFORM_DETAIL_DOUBLE_FMA_DISPATCH
// The correctly rounded double functions compiled for FMA (CXFORM_DETAIL_FMA_CLONE_FLAT): their
// exact product errors fused, the same values.
CXFORM_DETAIL_FMA_CLONE_FLAT double atan_double_fused(double x) noexcept { return atan_impl<true>(x); }
CXFORM_DETAIL_FMA_CLONE_FLAT double atan2_double_fused(double y, double x) noexcept {
    return atan2_impl<true>(y, x);
}
CXFORM_DETAIL_FMA_CLONE_FLAT double asin_double_fused(double x) noexcept { return asin_impl<true>(x); }
CXFORM_DETAIL_FMA_CLONE_FLAT double acos_double_fused(double x) noexcept { return acos_impl<true>(x); }
#endif

}  // namespace detail

/// atan x in radians, in [-pi/2, pi/2]. float: correctly rounded (evaluated in double, rounded
/// once, the inputs where that rounds the wrong way corrected: float_rounding.hpp; every float
/// input checked); double: correctly rounded (a fast path with a proved error bound and Ziv's
/// rounding test, an accurate path in 192-bit integer arithmetic when the test fails; GCC's
/// constant folding of the builtin in constant expressions, the same bits); long double: error <= 1
/// ulp (measured: docs/math.md).
/// atan(±0) = ±0, atan(±inf) = ±pi/2 (rounded), atan(NaN) = NaN.
template <ieee_floating T>
[[nodiscard]] constexpr T atan(T x) noexcept {
    // Unbraced, double first: the double path costs Clang the two constexpr steps it always did.
    if constexpr (std::is_same_v<T, detail::eval_t<T>>)
        return CXFORM_DETAIL_DOUBLE_FUSED_OR(T, detail::atan_double_fused(static_cast<double>(x)),
                                             detail::atan_impl(x));
    else if constexpr (std::is_same_v<T, float>) {
#if CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS
        if (!__builtin_is_constant_evaluated()) return detail::atan_float_int(x);
#else
        if (!__builtin_is_constant_evaluated())
            return CXFORM_DETAIL_FUSED_OR(detail::atan_float_fused(x),
                                          detail::atan_float_default(x));
#endif
        // detail::atan_float_accurate spelt out: the call would cost Clang two constexpr steps.
        const double y = detail::atan_impl(static_cast<double>(x));
        return CXFORM_DETAIL_FLOAT_RESULT(x, y, detail::atan_float_corrections);
    } else
        return static_cast<T>(detail::atan_impl(static_cast<detail::eval_t<T>>(x)));
}

/// The angle of the point (x, y) in radians, in [-pi, pi] (C's atan2: y first). float: correctly
/// rounded (detail::atan2_float; at run time on targets without a double FPU, in integers with the
/// same bits: float_trig_int.hpp); double: correctly rounded (a fast path with a proved error bound
/// and Ziv's rounding test, an accurate path in 192-bit integer arithmetic when the test fails;
/// GCC's constant folding of the builtin in constant expressions, the same bits); long double:
/// error <= 1 ulp (measured: docs/math.md). Annex F special values: atan2(±0, +0) = ±0, atan2(±0,
/// -0) = ±pi, atan2(±0, x<0) = ±pi, atan2(y>0, ±0) = pi/2, atan2(±inf, +inf) = ±pi/4, atan2(±inf,
/// -inf) = ±3pi/4, atan2(±y, +inf) = ±0, atan2(±y, -inf) = ±pi, NaN gives NaN.
template <ieee_floating T>
[[nodiscard]] constexpr T atan2(T y, T x) noexcept {
    // Unbraced, double first: the double path costs Clang the two constexpr steps it always did.
    if constexpr (std::is_same_v<T, detail::eval_t<T>>)
        return CXFORM_DETAIL_DOUBLE_FUSED_OR(
            T, detail::atan2_double_fused(static_cast<double>(y), static_cast<double>(x)),
            detail::atan2_impl(y, x));
    else if constexpr (std::is_same_v<T, float>) {
#if CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS
        if (!__builtin_is_constant_evaluated()) return detail::atan2_float_int(y, x);
#else
        if (!__builtin_is_constant_evaluated())
            return CXFORM_DETAIL_FUSED_OR(detail::atan2_float_fused(y, x),
                                          detail::atan2_float_default(y, x));
#endif
        return detail::atan2_float(y, x);
    } else
        return static_cast<T>(
            detail::atan2_impl(static_cast<detail::eval_t<T>>(y), static_cast<detail::eval_t<T>>(x)));
}

/// asin x in radians, in [-pi/2, pi/2], for x in [-1, 1] (NaN outside, and for NaN). Computed as
/// atan(x / sqrt(1 - x^2)) with 1 - x^2 exact. float: correctly rounded (as atan); double:
/// correctly rounded (as atan); long double: error <= 1 ulp (measured: docs/math.md).
template <ieee_floating T>
[[nodiscard]] constexpr T asin(T x) noexcept {
    // Unbraced, double first: the double path costs Clang the two constexpr steps it always did.
    if constexpr (std::is_same_v<T, detail::eval_t<T>>)
        return CXFORM_DETAIL_DOUBLE_FUSED_OR(T, detail::asin_double_fused(static_cast<double>(x)),
                                             detail::asin_impl(x));
    else if constexpr (std::is_same_v<T, float>) {
#if CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS
        if (!__builtin_is_constant_evaluated()) return detail::asin_float_int(x);
#else
        if (!__builtin_is_constant_evaluated())
            return CXFORM_DETAIL_FUSED_OR(detail::asin_float_fused(x),
                                          detail::asin_float_default(x));
#endif
        // detail::asin_float_accurate spelt out: the call would cost Clang two constexpr steps.
        const double y = detail::asin_impl(static_cast<double>(x));
        return CXFORM_DETAIL_FLOAT_RESULT(x, y, detail::asin_float_corrections);
    } else
        return static_cast<T>(detail::asin_impl(static_cast<detail::eval_t<T>>(x)));
}

/// acos x in radians, in [0, pi], for x in [-1, 1] (NaN outside, and for NaN); acos(1) = +0.
/// Computed as atan(sqrt(1 - x^2) / x) with 1 - x^2 exact. float and double: correctly rounded
/// (as atan); long double: error <= 1 ulp (measured: docs/math.md).
template <ieee_floating T>
[[nodiscard]] constexpr T acos(T x) noexcept {
    // Unbraced, double first: the double path costs Clang the two constexpr steps it always did.
    if constexpr (std::is_same_v<T, detail::eval_t<T>>)
        return CXFORM_DETAIL_DOUBLE_FUSED_OR(T, detail::acos_double_fused(static_cast<double>(x)),
                                             detail::acos_impl(x));
    else if constexpr (std::is_same_v<T, float>) {
#if CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS
        if (!__builtin_is_constant_evaluated()) return detail::acos_float_int(x);
#else
        if (!__builtin_is_constant_evaluated())
            return CXFORM_DETAIL_FUSED_OR(detail::acos_float_fused(x),
                                          detail::acos_float_default(x));
#endif
        // detail::acos_float_accurate spelt out: the call would cost Clang two constexpr steps.
        const double y = detail::acos_impl(static_cast<double>(x));
        return CXFORM_DETAIL_FLOAT_RESULT(x, y, detail::acos_float_corrections);
    } else
        return static_cast<T>(detail::acos_impl(static_cast<detail::eval_t<T>>(x)));
}

// Plain overloads, so that `using namespace cxform;` next to <cmath> never silently calls the C
// library's function instead (math/detail/overloads.hpp says why and what happens).
CXFORM_DETAIL_MATH_OVERLOADS(1, atan)
CXFORM_DETAIL_MATH_OVERLOADS(2, atan2)
CXFORM_DETAIL_MATH_OVERLOADS(1, asin)
CXFORM_DETAIL_MATH_OVERLOADS(1, acos)

}  // namespace cxform

CXFORM_FP_END
