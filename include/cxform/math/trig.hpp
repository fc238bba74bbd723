// cxform — constexpr sin, cos, tan, sincos of an argument in radians (float, double,
// x87 and binary128 long double). Same code, same bits at compile time and at run time; no <cmath>.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <array>
#include <limits>
#include <type_traits>

#include "../scalar.hpp"
#include "detail/float_rounding.hpp"
#include "detail/float_trig_int.hpp"
#include "detail/fp.hpp"
#include "detail/overloads.hpp"
#include "detail/reduce.hpp"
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

}  // namespace detail

/// sin x, x in radians. float: correctly rounded (evaluated in double and rounded once, with
/// the inputs where that rounds the wrong way corrected: float_rounding.hpp; every float input
/// checked; at run time on targets without a double FPU, in integers with the same bits:
/// float_trig_int.hpp). double and long double: error <= 1 ulp over the whole finite range (exact
/// Payne–Hanek reduction beyond 2^20 pi/2). sin(±0) = ±0, sin(±inf) = sin(NaN) = NaN. Measured
/// errors against MPFR and Clang constexpr steps per call: docs/math.md.
template <ieee_floating T>
[[nodiscard]] constexpr T sin(T x) noexcept {
    // Unbraced, double first: the double path costs Clang the two constexpr steps it always did.
    if constexpr (std::is_same_v<T, detail::eval_t<T>>)
        return detail::sin_impl(x);
    else if constexpr (std::is_same_v<T, float>) {
#if CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS
        if (!__builtin_is_constant_evaluated()) return detail::sin_float_int(x);
#endif
        const double y = detail::sin_impl(static_cast<double>(x));
        return CXFORM_DETAIL_FLOAT_RESULT(x, y, detail::sin_float_corrections);
    } else
        return static_cast<T>(detail::sin_impl(static_cast<detail::eval_t<T>>(x)));
}

/// cos x, x in radians. float: correctly rounded (as sin). double and long double: error
/// <= 1 ulp over the whole finite range (measured: docs/math.md). cos(±0) = 1,
/// cos(±inf) = cos(NaN) = NaN.
template <ieee_floating T>
[[nodiscard]] constexpr T cos(T x) noexcept {
    // Unbraced, double first: the double path costs Clang the two constexpr steps it always did.
    if constexpr (std::is_same_v<T, detail::eval_t<T>>)
        return detail::cos_impl(x);
    else if constexpr (std::is_same_v<T, float>) {
#if CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS
        if (!__builtin_is_constant_evaluated()) return detail::cos_float_int(x);
#endif
        const double y = detail::cos_impl(static_cast<double>(x));
        return CXFORM_DETAIL_FLOAT_RESULT(x, y, detail::cos_float_corrections);
    } else
        return static_cast<T>(detail::cos_impl(static_cast<detail::eval_t<T>>(x)));
}

/// tan x, x in radians: sin/cos of the reduced argument divided in double precision of T.
/// float: correctly rounded (as sin); double and long double: error <= 1 ulp (measured:
/// docs/math.md). tan(±0) = ±0, tan(±inf) = tan(NaN) = NaN.
template <ieee_floating T>
[[nodiscard]] constexpr T tan(T x) noexcept {
    // Unbraced, double first: the double path costs Clang the two constexpr steps it always did.
    if constexpr (std::is_same_v<T, detail::eval_t<T>>)
        return detail::tan_impl(x);
    else if constexpr (std::is_same_v<T, float>) {
#if CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS
        if (!__builtin_is_constant_evaluated()) return detail::tan_float_int(x);
#endif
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
#endif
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

CXFORM_FP_END
