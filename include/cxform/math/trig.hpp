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

// float at run time where double arithmetic is in hardware: sin_cos_pi32_in_double below gives
// sin and cos within 2^-49.7 (tan, their quotient, 2^-48.6); unless the result lies within 64
// double ulps (2^-47 relative at least, over 2.8 times that) of a midpoint between two floats,
// rounding it gives the correctly rounded float, which the double path gives too (correctly
// rounded, then corrected from its list): the same bits, so constant evaluation keeps the
// double path alone. |x| < 2^-12, |x| > medium_limit, NaN, infinities and the undecided results
// (about one in 2^22) take the double path. Checked on every input, with and without FMA:
// bench/math/exhaustive_float.sh.

/// sin x and cos x for a float x with 2^-12 <= |x| <= medium_limit<double>, in plain double,
/// each within 2^-49.7 relative, with no branch on x and no division; separate products and
/// sums, or fused multiply-adds when `Fused` (madd, math/detail/fp.hpp):
/// - x = k pi/32 + y, k = round(x 32/pi) (|k| < 2^25; k mod 64 picks the table row). Separate:
///   y = ((x - k pi32_1) - k pi32_2) - k pi32_3; the two products with the 28-bit pieces are
///   exact, the first difference too (Sterbenz), then two roundings (2^-53 |y| each) and k
///   pi32_3's and pi32_3's own (2^-89.4 absolute). Fused: y = fma(-k, pi32_fused_1, x) - k
///   pi32_fused_2; the fma's exact value is y + k (pi/32 - pi32_fused_1), |k (...)| < 2^-33.9,
///   then its rounding, the product's and the difference's, and k times the rest (2^-85).
///   |y| <= pi/64 (1 + 2^-27). No float in the range comes closer to a nonzero multiple of pi/32
///   than |y| = 2^-31.8 (x = 0x1.f9cbe2p+3: every one checked, `math_accuracy
///   --float-trig-fast`), so y is within 2^-51.9 relative separate, 2^-51.4 fused (k = 0: y = x
///   exactly).
/// - With z = y^2, sin y = y + y z Ps(z), Ps = s3 + z s5 + z^2 (s7 + z s9) (truncation 2^-68.7),
///   and cos y - 1 = z Pc(z), Pc = -1/2 + z c4 + z^2 (c6 + z c8) (truncation 2^-65.3 absolute),
///   Taylor coefficients rounded once, in Estrin's scheme.
/// - (S, C) = sin, cos of k pi/32 (sin_cos_pi32: hi + lo). sin x = ((S + C y) + (S z) Pc) +
///   ((C y z) Ps + S_lo), cos x = ((C - S y) + (C z) Pc) + (-(S y z) Ps + C_lo). For sin, the
///   result R is at least sin(pi/64) unless S = 0 exactly (k = 0 mod 32: then R = C sin y, C =
///   +-1, and S + C y is exact), |S| <= 2 |R|, |C y| <= |R| and S + C y = R (1 + O(y^2)); the
///   terms in z are below 2^-8.7 |R|, their roundings and those of Ps and Pc below 2^-60 |R|.
///   So: y (2^-51.4), C's rounding (times y: 2^-53), C y, the sum with S, the sum with the
///   (S z) Pc term and the last one (2^-53 |R| each): 2^-50.0 (fused) or 2^-50.2. cos: the same
///   with S and C exchanged (C = 0 exactly at k = 16 mod 32).
template <bool Fused>
[[gnu::always_inline]] inline sincos_result<double> sin_cos_pi32_in_double(double x) noexcept {
    using K = trig_coefficients<double>;
#define CXFORM_DETAIL_M CXFORM_DETAIL_MUL_RUN_TIME
    double y;
    std::size_t row;
    if constexpr (Fused) {
        const double t = __builtin_fma(x, thirtytwo_over_pi, round_magic<double>),
                     kd = t - round_magic<double>;
        y = __builtin_fma(-kd, pi32_fused_1, x) - CXFORM_DETAIL_M(kd, pi32_fused_2);
        row = static_cast<std::size_t>(std::bit_cast<std::uint64_t>(t) & 63u);
    } else {
        const double kd = CXFORM_DETAIL_NEAREST_INTEGER(double, x * thirtytwo_over_pi);
        y = ((x - CXFORM_DETAIL_M(kd, pi32_1)) - CXFORM_DETAIL_M(kd, pi32_2)) - CXFORM_DETAIL_M(kd, pi32_3);
        row = static_cast<std::size_t>(static_cast<std::int64_t>(kd) & 63);
    }
    const double z = CXFORM_DETAIL_M(y, y), z2 = CXFORM_DETAIL_M(z, z),
                 ps = madd<Fused>(z2, madd<Fused>(z, K::s9, K::s7), madd<Fused>(z, K::s5, K::s3)),
                 pc = madd<Fused>(z2, madd<Fused>(z, K::c8, K::c6), madd<Fused>(z, K::c4, -0.5));
    const double(&t)[4] = sin_cos_pi32[row];
    const double s = t[0], c = t[2], sy = CXFORM_DETAIL_M(s, y), cy = CXFORM_DETAIL_M(c, y);
    return {madd<Fused>(CXFORM_DETAIL_M(s, z), pc, madd<Fused>(c, y, s)) +
                madd<Fused>(CXFORM_DETAIL_M(cy, z), ps, t[1]),
            madd<Fused>(CXFORM_DETAIL_M(c, z), pc, madd<Fused>(-s, y, c)) +
                madd<Fused>(-CXFORM_DETAIL_M(sy, z), ps, t[3])};
#undef CXFORM_DETAIL_M
}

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

/// sin, cos, tan and both of a float x by the double path (correctly rounded, rounded to float,
/// corrected from the lists above): constant evaluation's result, and the run-time fallback.
constexpr float sin_float_accurate(float x) noexcept {
    const double y = sin_impl(static_cast<double>(x));
    return CXFORM_DETAIL_FLOAT_RESULT(x, y, sin_float_corrections);
}
constexpr float cos_float_accurate(float x) noexcept {
    const double y = cos_impl(static_cast<double>(x));
    return CXFORM_DETAIL_FLOAT_RESULT(x, y, cos_float_corrections);
}
constexpr float tan_float_accurate(float x) noexcept {
    const double y = tan_impl(static_cast<double>(x));
    return CXFORM_DETAIL_FLOAT_RESULT(x, y, tan_float_corrections);
}
constexpr sincos_result<float> sincos_float_accurate(float x) noexcept {
    const auto r = sincos_impl(static_cast<double>(x));
    return {CXFORM_DETAIL_FLOAT_RESULT(x, r.sin, sin_float_corrections),
            CXFORM_DETAIL_FLOAT_RESULT(x, r.cos, cos_float_corrections)};
}

/// sin, cos, tan and both of a float x at run time where double arithmetic is in hardware:
/// sin_cos_pi32_in_double<Fused> (tan: the quotient, within 2^-48.6) rounded to float where x is
/// in float_in_double_range and float_rounding_decided says the rounding is the correct one,
/// else the accurate path. Whole functions, so that the FMA clones below return the float.
template <bool Fused>
[[gnu::always_inline]] inline float sin_float_fast(float x) noexcept {
    if (float_in_double_range(x)) {
        const double v = sin_cos_pi32_in_double<Fused>(static_cast<double>(x)).sin;
        if (float_rounding_decided(v)) return static_cast<float>(v);
    }
    return sin_float_accurate(x);
}
template <bool Fused>
[[gnu::always_inline]] inline float cos_float_fast(float x) noexcept {
    if (float_in_double_range(x)) {
        const double v = sin_cos_pi32_in_double<Fused>(static_cast<double>(x)).cos;
        if (float_rounding_decided(v)) return static_cast<float>(v);
    }
    return cos_float_accurate(x);
}
template <bool Fused>
[[gnu::always_inline]] inline float tan_float_fast(float x) noexcept {
    if (float_in_double_range(x)) {
        const sincos_result<double> k = sin_cos_pi32_in_double<Fused>(static_cast<double>(x));
        const double v = k.sin / k.cos;
        if (float_rounding_decided(v)) return static_cast<float>(v);
    }
    return tan_float_accurate(x);
}
template <bool Fused>
[[gnu::always_inline]] inline sincos_result<float> sincos_float_fast(float x) noexcept {
    if (float_in_double_range(x)) {
        const sincos_result<double> k = sin_cos_pi32_in_double<Fused>(static_cast<double>(x));
        if (float_rounding_decided(k.sin) && float_rounding_decided(k.cos))
            return {static_cast<float>(k.sin), static_cast<float>(k.cos)};
    }
    return sincos_float_accurate(x);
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
                                          detail::sin_float_fast<CXFORM_DETAIL_FAST_FMA>(x));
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
                                          detail::cos_float_fast<CXFORM_DETAIL_FAST_FMA>(x));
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
                                          detail::tan_float_fast<CXFORM_DETAIL_FAST_FMA>(x));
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
                                          detail::sincos_float_fast<CXFORM_DETAIL_FAST_FMA>(x));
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
