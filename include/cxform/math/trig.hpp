// cxform — constexpr sin, cos, tan, sincos of an argument in radians (float, double,
// x87 and binary128 long double). Same code, same bits at compile time and at run time; no <cmath>.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <array>
#include <limits>
#include <type_traits>

#include "../scalar.hpp"
#include "detail/correct_rounding.hpp"
#include "detail/float_rounding.hpp"
#include "detail/float_trig_int.hpp"
#include "detail/fp.hpp"
#include "detail/overloads.hpp"
#include "detail/reduce.hpp"
#include "detail/trig_accurate.hpp"
#include "detail/trig_kernels.hpp"

CXFORM_FP_BEGIN

namespace cxform {

/// The pair returned by sincos: `.sin` and `.cos` of the same argument.
template <class T>
struct sincos_result {
    T sin;
    T cos;
};

namespace detail {

// Below this |x|, sin x rounds to x and cos x to 1 (x^2/6 < 2^-(p+1)).
template <class T>
inline constexpr T trig_tiny = digits<T> == 53 ? T(0x1p-27) : digits<T> == 64 ? T(0x1p-33L) : T(0x1p-58L);

/// sin (or cos, when `cosine`) of the reduced argument q pi/2 + hi + lo, as hi + lo.
template <class T>
constexpr dd<T> sin_quadrant(int q, T hi, T lo) noexcept {
    const dd<T> k = (q & 1) ? cos_kernel(hi, lo) : sin_kernel(hi, lo);
    return (q & 2) ? dd<T>{-k.hi, -k.lo} : k;
}

/// tan of q pi/2 + hi + lo: s/c or -c/s from the kernels' unevaluated sums, divided in
/// double-T so that only the final rounding remains.
template <class T>
constexpr T tan_quadrant(int q, T hi, T lo) noexcept {
    const dd<T> s = sin_kernel(hi, lo);
    const dd<T> c = cos_kernel(hi, lo);
    const dd<T> t = (q & 1) ? dd_div(dd<T>{-c.hi, -c.lo}, s) : dd_div(s, c);
    return t.hi + t.lo;
}

template <class T>
constexpr T sin_impl(T x) noexcept {
    constexpr T max = (std::numeric_limits<T>::max)();
    if (!(x <= max && x >= -max)) return std::numeric_limits<T>::quiet_NaN();
    const T ax = x < T(0) ? -x : x;
    if (ax <= T(0.78539816339744830961L)) {
        if (ax < trig_tiny<T>) return x;
        const dd<T> k = sin_kernel(x, T(0));
        return k.hi + k.lo;
    }
    const reduced<T> r = reduce(ax);
    const dd<T> k = sin_quadrant(r.q, r.hi, r.lo);
    return x < T(0) ? -(k.hi + k.lo) : k.hi + k.lo;
}

template <class T>
constexpr T cos_impl(T x) noexcept {
    constexpr T max = (std::numeric_limits<T>::max)();
    if (!(x <= max && x >= -max)) return std::numeric_limits<T>::quiet_NaN();
    const T ax = x < T(0) ? -x : x;
    if (ax <= T(0.78539816339744830961L)) {
        if (ax < trig_tiny<T>) return T(1);
        const dd<T> k = cos_kernel(ax, T(0));
        return k.hi + k.lo;
    }
    const reduced<T> r = reduce(ax);
    const dd<T> k = sin_quadrant(r.q + 1, r.hi, r.lo);
    return k.hi + k.lo;
}

template <class T>
    requires(!std::is_same_v<T, double>)
constexpr T tan_impl(T x) noexcept {
    constexpr T max = (std::numeric_limits<T>::max)();
    if (!(x <= max && x >= -max)) return std::numeric_limits<T>::quiet_NaN();
    const T ax = x < T(0) ? -x : x;
    if (ax < trig_tiny<T>) return x;
    if (ax <= T(0.78539816339744830961L)) return tan_quadrant(0, x, T(0));
    const reduced<T> r = reduce(ax);
    const T t = tan_quadrant(r.q, r.hi, r.lo);
    return x < T(0) ? -t : t;
}

template <class T>
constexpr sincos_result<T> sincos_impl(T x) noexcept {
    constexpr T max = (std::numeric_limits<T>::max)();
    if (!(x <= max && x >= -max))
        return {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::quiet_NaN()};
    const T ax = x < T(0) ? -x : x;
    if (ax < trig_tiny<T>) return {x, T(1)};
    const reduced<T> r = ax <= T(0.78539816339744830961L) ? reduced<T>{ax, T(0), 0} : reduce(ax);
    const dd<T> s = sin_quadrant(r.q, r.hi, r.lo);
    const dd<T> c = sin_quadrant(r.q + 1, r.hi, r.lo);
    const T sv = s.hi + s.lo;
    return {x < T(0) ? -sv : sv, c.hi + c.lo};
}

// double: correctly rounded. The fast path (sin_cos_table_kernel, within 2^-68.9 with the
// reduction) decides when rounds_clearly says so, the accurate path (trig_accurate.hpp) otherwise.
// Plain overloads rather than branches of the templates, for Clang's constexpr step count.

// The fast paths' error bounds for rounds_clearly: the kernel's 2^-69.4 (trig_kernels.hpp,
// sin_cos_table_kernel) plus the reduction's 2^-70.6 (reduce_medium: each stage is kept only
// when its result has 17 bits more than double), times at most 1 for sin and cos and pi/2 for
// tan: sin, cos 2^-68.9; tan (two kernels, one dd_div within 2^-100) 2^-67.97. Measured:
// `math_accuracy --trig-fast-error` (docs/math.md).
inline constexpr double sin_cos_fast_bound = 0x1p-68;
inline constexpr double tan_fast_bound = 0x1p-67;

/// The reduction of finite ax >= 2^-27 as an expression (reduce() inlined, with |x| <= pi/4
/// kept as it is; each call would cost Clang constexpr steps).
#define CXFORM_DETAIL_REDUCED(ax)                                                                  \
    ((ax) <= 0.78539816339744830961 ? reduced<double>{(ax), 0.0, 0}                                \
     : (ax) <= medium_limit<double> ? reduce_medium(ax)                                            \
                                    : reduce_huge(ax))

/// tan of q pi/2 + hi + lo from the table kernels: s/c or -c/s divided in double-double.
template <bool Fused = CXFORM_DETAIL_FUSED_DEFAULT>
constexpr dd<double> tan_table(int q, double hi, double lo) noexcept {
    const sin_cos_dd k = sin_cos_table_pair(hi, lo);
    return (q & 1) ? dd_div<double, Fused>(-k.cos, k.sin) : dd_div<double, Fused>(k.sin, k.cos);
}

constexpr double sin_impl(double x) noexcept {
    const double ax = x < 0.0 ? -x : x;
    if (!(ax <= (std::numeric_limits<double>::max)()) || ax < trig_tiny<double>)
        return ax < trig_tiny<double> ? x : std::numeric_limits<double>::quiet_NaN();
    CXFORM_DETAIL_FOLDED(__builtin_sin, x)
    const reduced<double> r = CXFORM_DETAIL_REDUCED(ax);
    const dd<double> k = sin_cos_table_kernel(r.hi, r.lo, r.q);
    return CXFORM_DETAIL_ROUNDS_CLEARLY(k, sin_cos_fast_bound)
               ? (x < 0.0 ? -(k.hi + k.lo) : k.hi + k.lo)
               : trig_accurate(x, trig_fn::sin);
}

constexpr double cos_impl(double x) noexcept {
    const double ax = x < 0.0 ? -x : x;
    if (!(ax <= (std::numeric_limits<double>::max)()) || ax < trig_tiny<double>)
        return ax < trig_tiny<double> ? 1.0 : std::numeric_limits<double>::quiet_NaN();
    CXFORM_DETAIL_FOLDED(__builtin_cos, x)
    const reduced<double> r = CXFORM_DETAIL_REDUCED(ax);
    const dd<double> k = sin_cos_table_kernel(r.hi, r.lo, r.q + 1);
    return CXFORM_DETAIL_ROUNDS_CLEARLY(k, sin_cos_fast_bound) ? k.hi + k.lo
                                                              : trig_accurate(x, trig_fn::cos);
}

template <bool Fused = CXFORM_DETAIL_FUSED_DEFAULT>
constexpr double tan_impl(double x) noexcept {
    const double ax = x < 0.0 ? -x : x;
    if (!(ax <= (std::numeric_limits<double>::max)()) || ax < trig_tiny<double>)
        return ax < trig_tiny<double> ? x : std::numeric_limits<double>::quiet_NaN();
    CXFORM_DETAIL_FOLDED(__builtin_tan, x)
    const reduced<double> r = CXFORM_DETAIL_REDUCED(ax);
    const dd<double> t = tan_table<Fused>(r.q, r.hi, r.lo);
    return CXFORM_DETAIL_ROUNDS_CLEARLY(t, tan_fast_bound)
               ? (x < 0.0 ? -(t.hi + t.lo) : t.hi + t.lo)
               : trig_accurate(x, trig_fn::tan);
}

constexpr sincos_result<double> sincos_impl(double x) noexcept {
    const double ax = x < 0.0 ? -x : x;
    if (!(ax <= (std::numeric_limits<double>::max)()) || ax < trig_tiny<double>)
        return ax < trig_tiny<double>
                   ? sincos_result<double>{x, 1.0}
                   : sincos_result<double>{std::numeric_limits<double>::quiet_NaN(),
                                           std::numeric_limits<double>::quiet_NaN()};
#if defined(__GNUC__) && !defined(__clang__) && !CXFORM_DETAIL_NO_FOLDING_BUILTINS
    if (__builtin_is_constant_evaluated() && __builtin_constant_p(__builtin_sin(x)) &&
        __builtin_constant_p(__builtin_cos(x)))
        return {__builtin_sin(x), __builtin_cos(x)};
#endif
    const reduced<double> r = CXFORM_DETAIL_REDUCED(ax);
    const sin_cos_dd k = sin_cos_table_pair(r.hi, r.lo);
    const dd<double> s0 = (r.q & 1) ? k.cos : k.sin, c0 = (r.q & 1) ? -k.sin : k.cos,
                     s = (r.q & 2) ? -s0 : s0, c = (r.q & 2) ? -c0 : c0;
    const double sv = CXFORM_DETAIL_ROUNDS_CLEARLY(s, sin_cos_fast_bound)
                          ? s.hi + s.lo
                          : trig_accurate(ax, trig_fn::sin),
                 cv = CXFORM_DETAIL_ROUNDS_CLEARLY(c, sin_cos_fast_bound)
                          ? c.hi + c.lo
                          : trig_accurate(ax, trig_fn::cos);
    return {x < 0.0 ? -sv : sv, cv};
}

// The float inputs whose double evaluation rounds to the wrong float (float_rounding.hpp), with
// the correctly rounded results: every one of the 2^32 inputs was checked by
// `bench/math/exhaustive_float.sh BUILD sin cos tan` (docs/math.md).
// In each case the double evaluation is exactly the midpoint between two floats (for example
// sin(9830.4f) in double is -0x1.63f4bbp-2), and rounding it to even goes the wrong way.
inline constexpr std::array<float_correction, 2> sin_float_corrections{{
    {0x46199998u, 0xbeb1fa5du},  // sin(0x1.33333p+13) = -0x1.63f4bap-2
    {0xc6199998u, 0x3eb1fa5du},  // sin(-0x1.33333p+13) = 0x1.63f4bap-2
}};
inline constexpr std::array<float_correction, 4> cos_float_corrections{{
    {0x5f18b878u, 0x3f7f14bbu},  // cos(0x1.3170fp+63) = 0x1.fe2976p-1
    {0x6115cb11u, 0x3f78142fu},  // cos(0x1.2b9622p+67) = 0x1.f0285ep-1
    {0xdf18b878u, 0x3f7f14bbu},  // cos(-0x1.3170fp+63)
    {0xe115cb11u, 0x3f78142fu},  // cos(-0x1.2b9622p+67)
}};
inline constexpr std::array<float_correction, 0> tan_float_corrections{};

// float at run time where double arithmetic is in hardware: reduce_pi32 and sin_pi32_row below
// give sin and cos within 2^-38.3 (tan, their quotient, 2^-37.3): fewer than 2^14.7 (2^15.7)
// double ulps. Unless the result lies within 2^16 (tan: 2^17) double ulps of a midpoint between
// two floats, rounding it gives the correctly rounded float, which the double path gives too
// (correctly rounded, then corrected from its list): the same bits, so constant evaluation
// keeps the double path alone. |x| < 2^-12, |x| > medium_limit, NaN, infinities and the
// undecided results (about one in 2^12, tan 2^11) take the double path. Checked on every
// input, with and without FMA: bench/math/exhaustive_float.sh.
/// The rounding tests' windows (float_rounding_decided) of sin and cos, and of tan.
inline constexpr std::uint32_t sin_cos_float_window = 1u << 16, tan_float_window = 1u << 17;

/// The largest float <= v (v positive, within float's range), for the bound below.
constexpr float float_below(double v) noexcept {
    const float f = static_cast<float>(v);
    return static_cast<double>(f) <= v ? f
                                       : std::bit_cast<float>(std::bit_cast<std::uint32_t>(f) - 1u);
}
/// The largest |x| the float run-time path of sin, cos and tan takes: a constant, so that the
/// range test below is one comparison at every optimisation level.
inline constexpr float float_trig_fast_end = float_below(medium_limit<double>);

/// Whether a float x takes the run-time double evaluation above (its results are in the float
/// normal range: |sin x|, |tan x| >= 2^-13; |cos x| >= 2^-29, as close as a float comes to a
/// multiple of pi/2).
constexpr bool float_in_double_range(float x) noexcept {
    return float_magnitude_within(x, 0x1p-12f, float_trig_fast_end);
}

/// x = k pi/32 + y for a float x with 2^-12 <= |x| <= medium_limit<double>: y in double and the
/// low bits of k (k mod 64 picks the table row), with no division; separate products and sums,
/// or fused multiply-adds when `Fused` (madd, math/detail/fp.hpp).
/// - |x| < 2^12: k = round(x c) in float, c = thirtytwo_over_pi_float (|32/pi - c| < 2^-21.2;
///   separate, x c is rounded first, within 2^-9 as |x c| < 2^15.4), so the table row waits
///   for no conversion and no double operation. Beyond, k = round(x 32/pi) in double (separate:
///   of the rounded product, within 2^-29 of it). Either way |x 32/pi - k| <= 1/2 + 2^-9 +
///   2^-9.2, so |y| <= pi/64 (1 + 2^-7.09) < 0x1.96p-5 (sin_pi32_poly's interval), and |k| <= 2^24.
/// - Fused: y = fma(-k, pi32_fused_1, x) - k pi32_fused_2. The fma is exact (x and k
///   pi32_fused_1 are multiples of 2^-56, their difference below 2^-3); then k pi32_fused_2's
///   rounding (|k pi32_fused_2| < 2^-33.9), the difference's, and k times the rest (below
///   2^-86). Separate: y = ((x - k pi32_1) - k pi32_2) - k pi32_3, the two products with the
///   28-bit pieces exact, the first difference too (Sterbenz), then two roundings (2^-53 |y|
///   each) and k pi32_3's and pi32_3's own (2^-89.4 absolute). No float in the range comes
///   closer to a nonzero multiple of pi/32 than |y| = 2^-31.83 (every one checked: `math_accuracy
///   --float-trig-fast`), so y is within 1.68 2^-53 relative fused, 2.04 2^-53 separate (k = 0:
///   y = x exactly).
struct pi32_reduction {
    double y;
    unsigned k;  // k modulo 2^32 (two's complement)
};
template <bool Fused>
[[gnu::always_inline]] inline pi32_reduction reduce_pi32(float xf) noexcept {
#define CXFORM_DETAIL_M CXFORM_DETAIL_MUL_RUN_TIME
    const double x = static_cast<double>(xf);
    double kd;
    unsigned k;
    if (float_magnitude_within(xf, 0.0f, 0x1.fffffep11f)) {
        // t = 1.5 2^23 + k: k in its low bits, t - 1.5 2^23 exact.
        const float t = madd<Fused>(xf, thirtytwo_over_pi_float, round_magic<float>);
        kd = static_cast<double>(t - round_magic<float>);
        k = std::bit_cast<std::uint32_t>(t);
    } else if constexpr (Fused) {
        const double t = __builtin_fma(x, thirtytwo_over_pi, round_magic<double>);
        kd = t - round_magic<double>;
        k = static_cast<unsigned>(std::bit_cast<std::uint64_t>(t));
    } else {
        kd = CXFORM_DETAIL_NEAREST_INTEGER(double, x * thirtytwo_over_pi);
        k = static_cast<unsigned>(static_cast<std::int64_t>(kd));
    }
    if constexpr (Fused)
        return {__builtin_fma(-kd, pi32_fused_1, x) - CXFORM_DETAIL_M(kd, pi32_fused_2), k};
    else
        return {((x - CXFORM_DETAIL_M(kd, pi32_1)) - CXFORM_DETAIL_M(kd, pi32_2)) - CXFORM_DETAIL_M(kd, pi32_3),
                k};
#undef CXFORM_DETAIL_M
}

/// sin(j pi/32 + y) for |y| <= 0x1.96p-5 from row j mod 64 of sin_pi32_poly (degree 5 in y,
/// the row's Taylor polynomial with its degree-6 term economized), in Estrin's scheme: the row's
/// coefficients enter the first level, so the table load overlaps the reduction. cos x is row
/// k + 16 (x + pi/2 = (k + 16) pi/32 + y). Relative to R = sin(j pi/32 + y) (|R| >= sin(pi/32 -
/// 0x1.96p-5) = 2^-4.36 but at j = 0, 32 mod 64, where R = +-sin y): the polynomial itself within
/// 2^-38.31 (constants.hpp); y's error e |y| moves R by |y| e <= 1.02 e |R|; the roundings of
/// p01 = a0 + a1 y (within 2^-9.5 |R| of R), q = p01 + y^2 p23 and R = q + y^4 p45, 2^-53 (1 +
/// 2^-9) |R| each, and separate, a1 y's (|a1 y| <= 1.02 |R|); y^2, y^4, p23, p45 and the other
/// products below 2^-9 |R| times 2^-52. In all 2^-38.31 + (1.72 + 3.04) 2^-53 fused, + (2.09 +
/// 4.07) 2^-53 separate: 2^-38.3 either way; tan = sin / cos within twice that and the
/// division's rounding: 2^-37.3.
template <bool Fused>
[[gnu::always_inline]] inline double sin_pi32_row(double y, unsigned j) noexcept {
#define CXFORM_DETAIL_M CXFORM_DETAIL_MUL_RUN_TIME
    const auto& a = sin_pi32_poly;
    j &= 63u;
    const double y2 = CXFORM_DETAIL_M(y, y), y4 = CXFORM_DETAIL_M(y2, y2),
                 p01 = madd<Fused>(a[1][j], y, a[0][j]), p23 = madd<Fused>(a[3][j], y, a[2][j]),
                 p45 = madd<Fused>(a[5][j], y, a[4][j]);
    return madd<Fused>(y4, p45, madd<Fused>(y2, p23, p01));
#undef CXFORM_DETAIL_M
}

/// sin, cos, tan and both of a float x by the double path (correctly rounded, rounded to float,
/// corrected from the lists above): constant evaluation's result, and the run-time fallback,
/// out of line so that the fast paths' frames stay small (the fallback a tail call).
[[gnu::noinline, gnu::cold]] constexpr float sin_float_accurate(float x) noexcept {
    const double y = sin_impl(static_cast<double>(x));
    return CXFORM_DETAIL_FLOAT_RESULT(x, y, sin_float_corrections);
}
[[gnu::noinline, gnu::cold]] constexpr float cos_float_accurate(float x) noexcept {
    const double y = cos_impl(static_cast<double>(x));
    return CXFORM_DETAIL_FLOAT_RESULT(x, y, cos_float_corrections);
}
[[gnu::noinline, gnu::cold]] constexpr float tan_float_accurate(float x) noexcept {
    const double y = tan_impl(static_cast<double>(x));
    return CXFORM_DETAIL_FLOAT_RESULT(x, y, tan_float_corrections);
}
[[gnu::noinline, gnu::cold]] constexpr sincos_result<float> sincos_float_accurate(float x) noexcept {
    const auto r = sincos_impl(static_cast<double>(x));
    return {CXFORM_DETAIL_FLOAT_RESULT(x, r.sin, sin_float_corrections),
            CXFORM_DETAIL_FLOAT_RESULT(x, r.cos, cos_float_corrections)};
}

/// sin, cos, tan and both of a float x at run time where double arithmetic is in hardware:
/// reduce_pi32<Fused> and sin_pi32_row<Fused> (tan: the quotient) rounded to float where x is
/// in float_in_double_range and float_rounding_decided says the rounding is the correct one,
/// else the accurate path. Whole functions, so that the FMA clones below return the float.
template <bool Fused>
[[gnu::always_inline]] inline float sin_float_fast(float x) noexcept {
    if (float_in_double_range(x)) {
        const pi32_reduction r = reduce_pi32<Fused>(x);
        const double v = sin_pi32_row<Fused>(r.y, r.k);
        if (float_rounding_decided<sin_cos_float_window>(v)) return static_cast<float>(v);
    }
    return sin_float_accurate(x);
}
template <bool Fused>
[[gnu::always_inline]] inline float cos_float_fast(float x) noexcept {
    if (float_in_double_range(x)) {
        const pi32_reduction r = reduce_pi32<Fused>(x);
        const double v = sin_pi32_row<Fused>(r.y, r.k + 16u);
        if (float_rounding_decided<sin_cos_float_window>(v)) return static_cast<float>(v);
    }
    return cos_float_accurate(x);
}
template <bool Fused>
[[gnu::always_inline]] inline float tan_float_fast(float x) noexcept {
    if (float_in_double_range(x)) {
        const pi32_reduction r = reduce_pi32<Fused>(x);
        const double v = sin_pi32_row<Fused>(r.y, r.k) / sin_pi32_row<Fused>(r.y, r.k + 16u);
        if (float_rounding_decided<tan_float_window>(v)) return static_cast<float>(v);
    }
    return tan_float_accurate(x);
}
template <bool Fused>
[[gnu::always_inline]] inline sincos_result<float> sincos_float_fast(float x) noexcept {
    if (float_in_double_range(x)) {
        const pi32_reduction r = reduce_pi32<Fused>(x);
        const double s = sin_pi32_row<Fused>(r.y, r.k), c = sin_pi32_row<Fused>(r.y, r.k + 16u);
        if (float_rounding_decided<sin_cos_float_window>(s) &&
            float_rounding_decided<sin_cos_float_window>(c))
            return {static_cast<float>(s), static_cast<float>(c)};
    }
    return sincos_float_accurate(x);
}

/// The fast paths as the build compiles them (separate products unless the build has FMA):
/// out of line where each call chooses between them and the FMA clones below
/// (CXFORM_DETAIL_DEFAULT_CLONE, math/detail/fp.hpp), inline elsewhere.
CXFORM_DETAIL_DEFAULT_CLONE float sin_float_default(float x) noexcept {
    return sin_float_fast<CXFORM_DETAIL_FAST_FMA>(x);
}
CXFORM_DETAIL_DEFAULT_CLONE float cos_float_default(float x) noexcept {
    return cos_float_fast<CXFORM_DETAIL_FAST_FMA>(x);
}
CXFORM_DETAIL_DEFAULT_CLONE float tan_float_default(float x) noexcept {
    return tan_float_fast<CXFORM_DETAIL_FAST_FMA>(x);
}
CXFORM_DETAIL_DEFAULT_CLONE sincos_result<float> sincos_float_default(float x) noexcept {
    return sincos_float_fast<CXFORM_DETAIL_FAST_FMA>(x);
}
#if CXFORM_DETAIL_FMA_DISPATCH
CXFORM_DETAIL_FMA_CLONE float sin_float_fused(float x) noexcept { return sin_float_fast<true>(x); }
CXFORM_DETAIL_FMA_CLONE float cos_float_fused(float x) noexcept { return cos_float_fast<true>(x); }
CXFORM_DETAIL_FMA_CLONE float tan_float_fused(float x) noexcept { return tan_float_fast<true>(x); }
CXFORM_DETAIL_FMA_CLONE sincos_result<float> sincos_float_fused(float x) noexcept {
    return sincos_float_fast<true>(x);
}
#endif

#if CXFORM_DETAIL_DOUBLE_FMA_DISPATCH
// The correctly rounded double functions compiled for FMA (CXFORM_DETAIL_FMA_CLONE_FLAT): tan's
// exact product errors fused, the same values; sin and cos gain the three-operand forms only.
CXFORM_DETAIL_FMA_CLONE_FLAT double sin_double_fused(double x) noexcept { return sin_impl(x); }
CXFORM_DETAIL_FMA_CLONE_FLAT double cos_double_fused(double x) noexcept { return cos_impl(x); }
CXFORM_DETAIL_FMA_CLONE_FLAT double tan_double_fused(double x) noexcept { return tan_impl<true>(x); }
#endif

}  // namespace detail

/// sin x, x in radians. float: correctly rounded (evaluated in double and rounded once, with
/// the inputs where that rounds the wrong way corrected: float_rounding.hpp; every float input
/// checked; at run time on targets without a double FPU, in integers with the same bits:
/// float_trig_int.hpp). double: correctly rounded over the whole finite range (a fast path with
/// a proved error bound and Ziv's rounding test, an accurate path in 192-bit integer arithmetic
/// when the test fails; GCC's constant folding of __builtin_sin in constant expressions, the
/// same bits). long double: error <= 1 ulp (exact Payne–Hanek reduction beyond 2^23 pi/2, x87).
/// sin(±0) = ±0, sin(±inf) = sin(NaN) = NaN. Measured errors against MPFR and Clang constexpr
/// steps per call: docs/math.md.
template <ieee_floating T>
[[nodiscard]] constexpr T sin(T x) noexcept {
    // Unbraced, double first: the double path costs Clang the two constexpr steps it always did.
    if constexpr (std::is_same_v<T, detail::eval_t<T>>)
        return CXFORM_DETAIL_DOUBLE_FUSED_OR(T, detail::sin_double_fused(static_cast<double>(x)),
                                             detail::sin_impl(x));
    else if constexpr (std::is_same_v<T, float>) {
#if CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS
        if (!__builtin_is_constant_evaluated()) return detail::sin_float_int(x);
#else
        if (!__builtin_is_constant_evaluated())
            return CXFORM_DETAIL_FUSED_OR(detail::sin_float_fused(x),
                                          detail::sin_float_default(x));
#endif
        // detail::sin_float_accurate spelt out: the call would cost Clang two constexpr steps.
        const double y = detail::sin_impl(static_cast<double>(x));
        return CXFORM_DETAIL_FLOAT_RESULT(x, y, detail::sin_float_corrections);
    } else
        return static_cast<T>(detail::sin_impl(static_cast<detail::eval_t<T>>(x)));
}

/// cos x, x in radians. float and double: correctly rounded (as sin). long double: error
/// <= 1 ulp over the whole finite range (measured: docs/math.md). cos(±0) = 1,
/// cos(±inf) = cos(NaN) = NaN.
template <ieee_floating T>
[[nodiscard]] constexpr T cos(T x) noexcept {
    // Unbraced, double first: the double path costs Clang the two constexpr steps it always did.
    if constexpr (std::is_same_v<T, detail::eval_t<T>>)
        return CXFORM_DETAIL_DOUBLE_FUSED_OR(T, detail::cos_double_fused(static_cast<double>(x)),
                                             detail::cos_impl(x));
    else if constexpr (std::is_same_v<T, float>) {
#if CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS
        if (!__builtin_is_constant_evaluated()) return detail::cos_float_int(x);
#else
        if (!__builtin_is_constant_evaluated())
            return CXFORM_DETAIL_FUSED_OR(detail::cos_float_fused(x),
                                          detail::cos_float_default(x));
#endif
        // detail::cos_float_accurate spelt out: the call would cost Clang two constexpr steps.
        const double y = detail::cos_impl(static_cast<double>(x));
        return CXFORM_DETAIL_FLOAT_RESULT(x, y, detail::cos_float_corrections);
    } else
        return static_cast<T>(detail::cos_impl(static_cast<detail::eval_t<T>>(x)));
}

/// tan x, x in radians: sin/cos of the reduced argument divided in double precision of T.
/// float and double: correctly rounded (as sin); long double: error <= 1 ulp (measured:
/// docs/math.md). tan(±0) = ±0, tan(±inf) = tan(NaN) = NaN.
template <ieee_floating T>
[[nodiscard]] constexpr T tan(T x) noexcept {
    // Unbraced, double first: the double path costs Clang the two constexpr steps it always did.
    if constexpr (std::is_same_v<T, detail::eval_t<T>>)
        return CXFORM_DETAIL_DOUBLE_FUSED_OR(T, detail::tan_double_fused(static_cast<double>(x)),
                                             detail::tan_impl(x));
    else if constexpr (std::is_same_v<T, float>) {
#if CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS
        if (!__builtin_is_constant_evaluated()) return detail::tan_float_int(x);
#else
        if (!__builtin_is_constant_evaluated())
            return CXFORM_DETAIL_FUSED_OR(detail::tan_float_fused(x),
                                          detail::tan_float_default(x));
#endif
        // detail::tan_float_accurate spelt out: the call would cost Clang two constexpr steps.
        const double y = detail::tan_impl(static_cast<double>(x));
        return CXFORM_DETAIL_FLOAT_RESULT(x, y, detail::tan_float_corrections);
    } else
        return static_cast<T>(detail::tan_impl(static_cast<detail::eval_t<T>>(x)));
}

/// {sin x, cos x} with one reduction; bit-identical to sin(x) and cos(x).
template <ieee_floating T>
[[nodiscard]] constexpr sincos_result<T> sincos(T x) noexcept {
    if constexpr (std::is_same_v<T, detail::eval_t<T>>) {
        return detail::sincos_impl(x);
    } else if constexpr (std::is_same_v<T, float>) {
#if CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS
        if (!__builtin_is_constant_evaluated()) {
            const detail::float_pair r = detail::sincos_float_int_pair(x);
            return {r.sin, r.cos};
        }
#else
        if (!__builtin_is_constant_evaluated())
            return CXFORM_DETAIL_FUSED_OR(detail::sincos_float_fused(x),
                                          detail::sincos_float_default(x));
#endif
        // detail::sincos_float_accurate spelt out: the call would cost Clang two constexpr steps.
        const auto r = detail::sincos_impl(static_cast<double>(x));
        return {CXFORM_DETAIL_FLOAT_RESULT(x, r.sin, detail::sin_float_corrections),
                CXFORM_DETAIL_FLOAT_RESULT(x, r.cos, detail::cos_float_corrections)};
    } else {
        const auto r = detail::sincos_impl(static_cast<detail::eval_t<T>>(x));
        return {static_cast<T>(r.sin), static_cast<T>(r.cos)};
    }
}

// Plain overloads, so that `using namespace cxform;` next to <cmath> never silently calls the C
// library's function instead (math/detail/overloads.hpp says why and what happens).
CXFORM_DETAIL_MATH_OVERLOADS(1, sin)
CXFORM_DETAIL_MATH_OVERLOADS(1, cos)
CXFORM_DETAIL_MATH_OVERLOADS(1, tan)

}  // namespace cxform

#undef CXFORM_DETAIL_REDUCED

CXFORM_FP_END
