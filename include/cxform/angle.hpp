// cxform — a strong angle type that remembers its unit (radians, degrees, turns), so that
// degrees are never passed as radians and exact angles (multiples of 90°, 30°, quarter turns)
// give exact sines and cosines.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <compare>
#include <concepts>
#include <type_traits>

#include "math/bits.hpp"
#include "math/detail/constants.hpp"
#include "math/detail/fp.hpp"
#include "math/detail/trig_kernels.hpp"
#include "math/trig.hpp"
#include "scalar.hpp"

CXFORM_FP_BEGIN

namespace cxform {

/// The unit an angle's value is counted in: 2π radians = 360 degrees = 1 turn.
enum class angle_unit : unsigned char { radians, degrees, turns };

namespace detail {
template <class T>
constexpr T to_radians_value(T v, angle_unit u) noexcept;
// Computing type: float angles are evaluated in double and rounded once.
template <class T>
using angle_work_t = eval_t<T>;
}  // namespace detail

/// An angle: a value and the unit it is counted in (an aggregate; structural where T is).
/// Keeping the unit means sin(degrees(30)) is reduced exactly in degrees first and is 0.5
/// exactly, and sin(degrees(1e6 + 30)) is as accurate as sin(degrees(30)).
/// Make one with radians(x), degrees(x), turns(x) or the literals in cxform::literals.
template <ieee_floating T>
struct angle {
    using value_type = T;
    T value{};
    angle_unit unit = angle_unit::radians;

    /// The angle in radians (rounded once from the exact product; error <= 0.5 ulp + 2^-p).
    [[nodiscard]] constexpr T radians() const noexcept {
        return detail::to_radians_value(value, unit);
    }
    /// The angle in degrees (exact from degrees; from turns, value * 360 rounded once).
    [[nodiscard]] constexpr T degrees() const noexcept {
        if (unit == angle_unit::degrees) return value;
        if (unit == angle_unit::turns) return value * T(360);
        return value * static_cast<T>(180 / detail::trig_constants<detail::angle_work_t<T>>::pi_hi);
    }
    /// The angle in turns (exact from turns; otherwise rounded once).
    [[nodiscard]] constexpr T turns() const noexcept {
        if (unit == angle_unit::turns) return value;
        if (unit == angle_unit::degrees) return value / T(360);
        return value / static_cast<T>(detail::trig_constants<detail::angle_work_t<T>>::two_pi_hi);
    }

    /// Same angle, same unit, opposite sign (exact).
    [[nodiscard]] constexpr angle operator-() const noexcept { return {-value, unit}; }
    [[nodiscard]] constexpr angle operator+() const noexcept { return *this; }
};

/// An angle of x radians.
template <ieee_floating T>
[[nodiscard]] constexpr angle<T> radians(T x) noexcept { return {x, angle_unit::radians}; }
/// An angle of x degrees (kept in degrees: reduced exactly by 360 and 90 before conversion).
template <ieee_floating T>
[[nodiscard]] constexpr angle<T> degrees(T x) noexcept { return {x, angle_unit::degrees}; }
/// An angle of x turns (1 turn = 360° = 2π; kept in turns, reduced exactly by 1 and 1/4).
template <ieee_floating T>
[[nodiscard]] constexpr angle<T> turns(T x) noexcept { return {x, angle_unit::turns}; }
/// Integer spellings give angle<double>: degrees(90) is degrees(90.0).
template <std::integral I>
[[nodiscard]] constexpr angle<double> radians(I x) noexcept {
    return radians(static_cast<double>(x));
}
template <std::integral I>
[[nodiscard]] constexpr angle<double> degrees(I x) noexcept {
    return degrees(static_cast<double>(x));
}
template <std::integral I>
[[nodiscard]] constexpr angle<double> turns(I x) noexcept {
    return turns(static_cast<double>(x));
}

/// The angle in radians, as a number (same as a.radians()).
template <ieee_floating T>
[[nodiscard]] constexpr T to_radians(angle<T> a) noexcept { return a.radians(); }

namespace detail {

/// v (in unit u) times the radians per unit, as an unevaluated sum (Dekker product with the
/// two-part constant), so that the kernels see the angle to about 2^-2p.
template <class W>
constexpr dd<W> radians_dd(W v, angle_unit u) noexcept {
    using C = trig_constants<W>;
    if (u == angle_unit::radians) return {v, W(0)};
    const W hi = u == angle_unit::degrees ? C::pi_over_180_hi : C::two_pi_hi;
    const W lo = u == angle_unit::degrees ? C::pi_over_180_lo : C::two_pi_lo;
    const dd<W> p = two_prod(v, hi);
    return fast_two_sum(p.hi, p.lo + CXFORM_MUL(v, lo));
}

template <class T>
constexpr T to_radians_value(T v, angle_unit u) noexcept {
    using W = angle_work_t<T>;
    if (u == angle_unit::radians || !is_finite(v)) return v;
    const dd<W> r = radians_dd(static_cast<W>(v), u);
    return static_cast<T>(r.hi + r.lo);
}

/// An angle reduced exactly in its own unit: angle = q * 90° + r (r in the same unit,
/// |r| <= 45° or 1/8 turn), and whether |r| is exactly 30° (sine exactly ±1/2).
template <class W>
struct unit_reduced {
    W r;
    int q;
    bool thirty;
};
/// v mod 360 (degrees) or mod 1 (turns) for |v| >= 2^p, in [-180, 180] / 0: v = M 2^E is an
/// integer, so this is integer arithmetic, (M mod 360)(2^E mod 360) mod 360, in a few steps
/// (a loop of remainder() would take one step per bit of v / 360).
template <class W>
constexpr W huge_in_unit(W v, angle_unit u) noexcept {
    if (u != angle_unit::degrees) return W(0);
    const int_decomposition d = decompose(v < W(0) ? -v : v);
    std::uint64_t p = 1, b = 2;
    for (int e = d.e; e > 0; e >>= 1, b = b * b % 360)
        if (e & 1) p = p * b % 360;
    const std::uint64_t m = (d.m % 360) * p % 360;
    const W r = m > 180 ? W(static_cast<int>(m) - 360) : W(static_cast<int>(m));
    return v < W(0) ? -r : r;
}

template <class W>
constexpr unit_reduced<W> reduce_in_unit(W v, angle_unit u) noexcept {
    const W full = u == angle_unit::degrees ? W(360) : W(1);
    const W quarter = u == angle_unit::degrees ? W(90) : W(0.25);
    const W eighth = u == angle_unit::degrees ? W(45) : W(0.125);
    // remainder is exact; the quarter steps below are exact too (Sterbenz, multiples of 90).
    W r = (v <= full / 2 && v >= -full / 2) ? v
        : (v < pow2<W>(digits<W>) && v > -pow2<W>(digits<W>)) ? cxform::remainder(v, full)
                                                                : huge_in_unit(v, u);
    int q = 0;
    if (r > eighth) {
        q = r > W(3) * eighth ? 2 : 1;
    } else if (r < -eighth) {
        q = r < W(-3) * eighth ? -2 : -1;
    }
    r = r - W(q) * quarter;
    return {r, q & 3, u == angle_unit::degrees && (exactly_equal(r, W(30)) || exactly_equal(r, W(-30)))};
}

/// Below this many units (|r|, after the exact reduction) double's degree and turn forms take
/// the accurate path: double-double products of smaller values could underflow.
inline constexpr double unit_fast_path_min = 0x1p-900;

/// sin and cos of an angle in a degree or turn unit, reduced exactly first.
template <class W>
constexpr sincos_result<W> sincos_unit(W v, angle_unit u) noexcept {
    const unit_reduced<W> red = reduce_in_unit(v, u);
    if (exactly_equal(red.r, W(0))) {
        // Exact multiples of 90°, signed as IEEE 754's sinPi/cosPi: sin(±n·180°) = ±0 (so
        // sin(−0°) = −0 as Annex F wants of sin(−0)), cos(odd·90°) = +0.
        const W zero = cxform::copysign(W(0), v);
        switch (red.q) {
            case 0: return {zero, W(1)};
            case 1: return {W(1), W(0)};
            case 2: return {zero, W(-1)};
            default: return {W(-1), W(0)};
        }
    }
    W s, c;
    if constexpr (std::is_same_v<W, double>) {
        // Correctly rounded: the table kernel and Ziv's test (math/trig.hpp; the conversion to
        // radians adds 2^-104 to the fast path's bound), the accurate path otherwise, and below
        // unit_fast_path_min.
        const dd<W> x = radians_dd(red.r, u);
        const sin_cos_dd k = sin_cos_table_pair(x.hi, x.lo);
        const bool fast = !((red.r) < unit_fast_path_min && (red.r) > -unit_fast_path_min),
                   turns = u == angle_unit::turns;
        s = red.thirty ? (red.r < W(0) ? W(-0.5) : W(0.5))
          : fast && rounds_clearly(k.sin, sin_cos_fast_bound) ? k.sin.hi + k.sin.lo
                                                               : trig_accurate_in_unit(red.r, turns, trig_fn::sin);
        c = fast && rounds_clearly(k.cos, sin_cos_fast_bound) ? k.cos.hi + k.cos.lo
                                                               : trig_accurate_in_unit(red.r, turns, trig_fn::cos);
    } else {
        const dd<W> x = radians_dd(red.r, u);
        const dd<W> ks = sin_kernel(x.hi, x.lo), kc = cos_kernel(x.hi, x.lo);
        s = red.thirty ? (red.r < W(0) ? W(-0.5) : W(0.5)) : ks.hi + ks.lo;
        c = kc.hi + kc.lo;
    }
    switch (red.q) {
        case 0: return {s, c};
        case 1: return {c, -s};
        case 2: return {-s, -c};
        default: return {-c, s};
    }
}

}  // namespace detail

/// sin and cos of an angle, with one reduction. Degrees and turns are reduced exactly in their
/// own unit (by 360° / 1 turn, then by 90° / a quarter turn) before the conversion to radians,
/// so multiples of 90° give exact 0 and ±1, ±30° (+ multiples of 90°) give exact ±0.5, and large
/// angles lose nothing. float: correctly rounded (every float input checked, in degrees and in
/// turns: docs/math.md); double: correctly rounded (sin(2 pi x / 360), sin(2 pi x) exactly
/// rounded: the fast path and Ziv's test of sin(x), the 192-bit accurate path otherwise); long
/// double: error <= 1 ulp (the kernels' 0.57 ulp plus the rounding of the degree-to-radian
/// product, ~2^-2p). Radians: as sincos(x).
/// Non-finite values give NaN.
template <ieee_floating T>
[[nodiscard]] constexpr sincos_result<T> sincos(angle<T> a) noexcept {
    if (a.unit == angle_unit::radians) return cxform::sincos(a.value);
    if (!is_finite(a.value))
        return {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::quiet_NaN()};
#if CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS
    // No double FPU: float in integers at run time, same bits (math/detail/float_trig_int.hpp).
    if constexpr (std::is_same_v<T, float>) {
        if (!__builtin_is_constant_evaluated()) {
            const detail::float_pair p = detail::sincos_unit_float_int(a.value, a.unit == angle_unit::turns);
            return {p.sin, p.cos};
        }
    }
#endif
    using W = detail::angle_work_t<T>;
    const auto r = detail::sincos_unit(static_cast<W>(a.value), a.unit);
    return {static_cast<T>(r.sin), static_cast<T>(r.cos)};
}

/// sin of an angle (see sincos(angle) for exactness and accuracy).
template <ieee_floating T>
[[nodiscard]] constexpr T sin(angle<T> a) noexcept {
    if (a.unit == angle_unit::radians) return cxform::sin(a.value);
    return sincos(a).sin;
}

/// cos of an angle (see sincos(angle) for exactness and accuracy).
template <ieee_floating T>
[[nodiscard]] constexpr T cos(angle<T> a) noexcept {
    if (a.unit == angle_unit::radians) return cxform::cos(a.value);
    return sincos(a).cos;
}

namespace detail {
/// tan in a degree or turn unit: exact reduction, exact 0 and ±1 at multiples of 45°, else the
/// double-T quotient of the kernels (the radians tan's accuracy). A pole gives NaN.
template <class W>
constexpr W tan_unit(W v, angle_unit u) noexcept {
    const unit_reduced<W> red = reduce_in_unit(v, u);
    const W eighth = u == angle_unit::degrees ? W(45) : W(0.125);
    if (exactly_equal(red.r, W(0)))  // sin/cos of the exact multiple: tan(±0°) = ±0, tan(±180°) = ∓0
        return (red.q & 1) ? std::numeric_limits<W>::quiet_NaN()
                           : (red.q == 0 ? cxform::copysign(W(0), v) : -cxform::copysign(W(0), v));
    if (exactly_equal(red.r, eighth) || exactly_equal(red.r, -eighth)) {
        const W one = red.r > W(0) ? W(1) : W(-1);
        return (red.q & 1) ? -one : one;
    }
    const dd<W> x = radians_dd(red.r, u);
    if constexpr (std::is_same_v<W, double>) {  // correctly rounded, as sincos_unit
        const sin_cos_dd k = sin_cos_table_pair(x.hi, x.lo);
        const dd<W> t = (red.q & 1) ? dd_div(-k.cos, k.sin) : dd_div(k.sin, k.cos);
        if (!((red.r) < unit_fast_path_min && (red.r) > -unit_fast_path_min) &&
            rounds_clearly(t, tan_fast_bound))
            return t.hi + t.lo;
        const W a = trig_accurate_in_unit(red.r, u == angle_unit::turns, (red.q & 1) ? trig_fn::cot : trig_fn::tan);
        return (red.q & 1) ? -a : a;
    } else {
        return tan_quadrant(red.q, x.hi, x.lo);
    }
}
}  // namespace detail

/// tan of an angle. Degrees and turns are reduced exactly: multiples of 180° give 0, odd
/// multiples of 45° give exactly ±1, odd multiples of 90° (poles) give NaN; otherwise float
/// (every input checked) and double are correctly rounded and long double within 1 ulp, as
/// tan(x) in radians. Non-finite values give NaN.
template <ieee_floating T>
[[nodiscard]] constexpr T tan(angle<T> a) noexcept {
    if (a.unit == angle_unit::radians) return cxform::tan(a.value);
    if (!is_finite(a.value)) return std::numeric_limits<T>::quiet_NaN();
#if CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS
    if constexpr (std::is_same_v<T, float>) {
        if (!__builtin_is_constant_evaluated())
            return detail::tan_unit_float_int(a.value, a.unit == angle_unit::turns);
    }
#endif
    using W = detail::angle_work_t<T>;
    return static_cast<T>(detail::tan_unit(static_cast<W>(a.value), a.unit));
}

namespace detail {
// The unit in which two angles combine: their own if equal, else degrees for degrees+turns
// (turns * 360 is exact for the usual fractions), else radians.
template <class T>
constexpr angle_unit common_unit(angle<T> a, angle<T> b) noexcept {
    if (a.unit == b.unit) return a.unit;
    if (a.unit != angle_unit::radians && b.unit != angle_unit::radians) return angle_unit::degrees;
    return angle_unit::radians;
}
template <class T>
constexpr T value_in(angle<T> a, angle_unit u) noexcept {
    if (a.unit == u) return a.value;
    if (u == angle_unit::degrees) return a.degrees();
    return a.radians();
}
}  // namespace detail

/// Sum and difference; the result keeps a common unit (see detail::common_unit).
template <ieee_floating T>
[[nodiscard]] constexpr angle<T> operator+(angle<T> a, angle<T> b) noexcept {
    const angle_unit u = detail::common_unit(a, b);
    return {detail::value_in(a, u) + detail::value_in(b, u), u};
}
template <ieee_floating T>
[[nodiscard]] constexpr angle<T> operator-(angle<T> a, angle<T> b) noexcept {
    const angle_unit u = detail::common_unit(a, b);
    return {detail::value_in(a, u) - detail::value_in(b, u), u};
}
/// Scaling by a number keeps the unit.
template <ieee_floating T>
[[nodiscard]] constexpr angle<T> operator*(angle<T> a, std::type_identity_t<T> k) noexcept {
    return {a.value * k, a.unit};
}
template <ieee_floating T>
[[nodiscard]] constexpr angle<T> operator*(std::type_identity_t<T> k, angle<T> a) noexcept {
    return {k * a.value, a.unit};
}
template <ieee_floating T>
[[nodiscard]] constexpr angle<T> operator/(angle<T> a, std::type_identity_t<T> k) noexcept {
    return {a.value / k, a.unit};
}
/// Ratio of two angles (a number).
template <ieee_floating T>
[[nodiscard]] constexpr T operator/(angle<T> a, angle<T> b) noexcept {
    const angle_unit u = detail::common_unit(a, b);
    return detail::value_in(a, u) / detail::value_in(b, u);
}
template <ieee_floating T>
constexpr angle<T>& operator+=(angle<T>& a, angle<T> b) noexcept { return a = a + b; }
template <ieee_floating T>
constexpr angle<T>& operator-=(angle<T>& a, angle<T> b) noexcept { return a = a - b; }

/// Comparison of the angles as quantities (90° == 0.25 turn), in their common unit.
template <ieee_floating T>
[[nodiscard]] constexpr bool operator==(angle<T> a, angle<T> b) noexcept {
    const angle_unit u = detail::common_unit(a, b);
    return detail::exactly_equal(detail::value_in(a, u), detail::value_in(b, u));
}
template <ieee_floating T>
[[nodiscard]] constexpr std::partial_ordering operator<=>(angle<T> a, angle<T> b) noexcept {
    const angle_unit u = detail::common_unit(a, b);
    return detail::value_in(a, u) <=> detail::value_in(b, u);
}

/// Angle literals: 30_deg, 1.5_rad, 0.25_turn give angle<double>; 30_degf, 1.5_radf,
/// 0.25_turnf give angle<float>; 30_degl, 1.5_radl, 0.25_turnl give angle<long double>.
namespace literals {
// clang-format off
constexpr angle<double> operator""_deg(long double v) noexcept { return degrees(static_cast<double>(v)); }
constexpr angle<double> operator""_deg(unsigned long long v) noexcept { return degrees(static_cast<double>(v)); }
constexpr angle<double> operator""_rad(long double v) noexcept { return radians(static_cast<double>(v)); }
constexpr angle<double> operator""_rad(unsigned long long v) noexcept { return radians(static_cast<double>(v)); }
constexpr angle<double> operator""_turn(long double v) noexcept { return turns(static_cast<double>(v)); }
constexpr angle<double> operator""_turn(unsigned long long v) noexcept { return turns(static_cast<double>(v)); }
constexpr angle<float> operator""_degf(long double v) noexcept { return degrees(static_cast<float>(v)); }
constexpr angle<float> operator""_degf(unsigned long long v) noexcept { return degrees(static_cast<float>(v)); }
constexpr angle<float> operator""_radf(long double v) noexcept { return radians(static_cast<float>(v)); }
constexpr angle<float> operator""_radf(unsigned long long v) noexcept { return radians(static_cast<float>(v)); }
constexpr angle<float> operator""_turnf(long double v) noexcept { return turns(static_cast<float>(v)); }
constexpr angle<float> operator""_turnf(unsigned long long v) noexcept { return turns(static_cast<float>(v)); }
constexpr angle<long double> operator""_degl(long double v) noexcept { return degrees(v); }
constexpr angle<long double> operator""_degl(unsigned long long v) noexcept { return degrees(static_cast<long double>(v)); }
constexpr angle<long double> operator""_radl(long double v) noexcept { return radians(v); }
constexpr angle<long double> operator""_radl(unsigned long long v) noexcept { return radians(static_cast<long double>(v)); }
constexpr angle<long double> operator""_turnl(long double v) noexcept { return turns(v); }
constexpr angle<long double> operator""_turnl(unsigned long long v) noexcept { return turns(static_cast<long double>(v)); }
// clang-format on
}  // namespace literals

}  // namespace cxform

CXFORM_FP_END
