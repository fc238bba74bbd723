// static_assert suite for <cxform/math.hpp>: IEEE special values (C Annex F), symmetries,
// exact identities, the bit tools, and the cost proof: a 16384-entry sine table built in one
// constant expression under Clang's default step limit.
#include <cxform/approx.hpp>
#include <cxform/angle.hpp>
#include <cxform/math.hpp>

#include <array>
#include <cstdint>
#include <limits>

namespace {
using namespace cxform;
// With libc++ the C library's ::sin(double) ... are visible too (its headers include <cmath>), and
// a using-directive makes an unqualified sin(0.5) ambiguous (by design: never silently glibc's).
// Using-declarations in this namespace hide the global ones: what a user writes for the same.
using cxform::abs;
using cxform::acos;
using cxform::asin;
using cxform::atan;
using cxform::atan2;
using cxform::ceil;
using cxform::copysign;
using cxform::cos;
using cxform::floor;
using cxform::fmod;
using cxform::frexp;
using cxform::ldexp;
using cxform::remainder;
using cxform::round;
using cxform::signbit;
using cxform::sin;
using cxform::sqrt;
using cxform::tan;
using cxform::trunc;

template <class T>
constexpr bool is_neg_zero(T x) { return x == T(0) && signbit(x); }
template <class T>
constexpr bool is_pos_zero(T x) { return x == T(0) && !signbit(x); }

template <class T>
constexpr bool special_values() {
    constexpr T inf = std::numeric_limits<T>::infinity();
    constexpr T nan = std::numeric_limits<T>::quiet_NaN();
    constexpr T pi = T(3.14159265358979323846264338327950288L);
    constexpr T pio2 = T(1.57079632679489661923132169163975144L);
    constexpr T pio4 = T(0.785398163397448309615660845819875721L);
    bool ok = true;
    // sin, cos, tan
    ok = ok && is_pos_zero(sin(T(0))) && is_neg_zero(sin(T(-0.0))) && cos(T(0)) == T(1) &&
         cos(T(-0.0)) == T(1) && is_pos_zero(tan(T(0))) && is_neg_zero(tan(T(-0.0)));
    ok = ok && is_nan(sin(inf)) && is_nan(sin(-inf)) && is_nan(cos(inf)) && is_nan(tan(-inf)) &&
         is_nan(sin(nan)) && is_nan(cos(nan)) && is_nan(tan(nan));
    ok = ok && is_nan(sincos(inf).sin) && is_nan(sincos(nan).cos);
    ok = ok && sin(std::numeric_limits<T>::denorm_min()) == std::numeric_limits<T>::denorm_min();
    // sqrt
    ok = ok && is_pos_zero(sqrt(T(0))) && is_neg_zero(sqrt(T(-0.0))) && sqrt(inf) == inf &&
         is_nan(sqrt(T(-1))) && is_nan(sqrt(-inf)) && is_nan(sqrt(nan)) &&
         is_nan(sqrt(-std::numeric_limits<T>::denorm_min()));
    ok = ok && sqrt(T(4)) == T(2) && sqrt(T(0.25)) == T(0.5) && sqrt(T(1)) == T(1);
    // asin, acos, atan
    ok = ok && is_pos_zero(asin(T(0))) && is_neg_zero(asin(T(-0.0))) && asin(T(1)) == pio2 &&
         asin(T(-1)) == -pio2 && is_nan(asin(T(1.5))) && is_nan(asin(-inf)) && is_nan(asin(nan));
    ok = ok && is_pos_zero(acos(T(1))) && acos(T(-1)) == pi && acos(T(0)) == pio2 &&
         is_nan(acos(T(-1.5))) && is_nan(acos(inf)) && is_nan(acos(nan));
    ok = ok && is_pos_zero(atan(T(0))) && is_neg_zero(atan(T(-0.0))) && atan(inf) == pio2 &&
         atan(-inf) == -pio2 && is_nan(atan(nan)) && atan(T(1)) == pio4;
    // atan2 (Annex F.10.1.4)
    ok = ok && is_pos_zero(atan2(T(0), T(0))) && is_neg_zero(atan2(T(-0.0), T(0))) &&
         atan2(T(0), T(-0.0)) == pi && atan2(T(-0.0), T(-0.0)) == -pi &&
         atan2(T(0), T(-1)) == pi && atan2(T(-0.0), T(-1)) == -pi &&
         is_pos_zero(atan2(T(0), T(1))) && is_neg_zero(atan2(T(-0.0), T(1))) &&
         atan2(T(1), T(0)) == pio2 && atan2(T(1), T(-0.0)) == pio2 &&
         atan2(T(-1), T(0)) == -pio2 && atan2(T(-1), T(-0.0)) == -pio2 &&
         atan2(T(1), -inf) == pi && atan2(T(-1), -inf) == -pi &&
         is_pos_zero(atan2(T(1), inf)) && is_neg_zero(atan2(T(-1), inf)) &&
         atan2(inf, T(3)) == pio2 && atan2(-inf, T(3)) == -pio2 &&
         atan2(inf, -inf) == T(3) * pio4 && atan2(-inf, -inf) == T(-3) * pio4 &&
         atan2(inf, inf) == pio4 && atan2(-inf, inf) == -pio4 &&
         is_nan(atan2(nan, T(1))) && is_nan(atan2(T(1), nan));
    ok = ok && atan2(T(1), T(1)) == pio4 && atan2(T(-1), T(-1)) == T(-3) * pio4;
    return ok;
}
static_assert(special_values<float>());
static_assert(special_values<double>());
#if CXFORM_LONG_DOUBLE_MATH
static_assert(special_values<long double>());
#endif

// Symmetries hold bit for bit; sincos is the pair of sin and cos.
template <class T>
constexpr bool symmetries() {
    const T xs[] = {T(0.1), T(0.7853981), T(1), T(2.5), T(3.14159), T(100), T(12345.678),
                    T(1e6), T(3e7), T(1e30), std::numeric_limits<T>::max()};
    for (const T x : xs) {
        if (sin(-x) != -sin(x) || cos(-x) != cos(x) || tan(-x) != -tan(x)) return false;
        if (sincos(x).sin != sin(x) || sincos(x).cos != cos(x)) return false;
        if (sincos(-x).sin != sin(-x) || sincos(-x).cos != cos(-x)) return false;
    }
    const T us[] = {T(0.001), T(0.1), T(0.5), T(0.75), T(0.999)};
    for (const T u : us) {
        if (asin(-u) != -asin(u) || atan(-u) != -atan(u) || atan(-T(1) / u) != -atan(T(1) / u))
            return false;
        if (atan2(-u, T(2)) != -atan2(u, T(2)) || atan2(-u, T(-2)) != -atan2(u, T(-2)))
            return false;
    }
    return true;
}
static_assert(symmetries<float>());
static_assert(symmetries<double>());
#if CXFORM_LONG_DOUBLE_MATH
static_assert(symmetries<long double>());
#endif

// Pythagoras within rounding; inverse functions round-trip within a few ulp.
template <class T>
constexpr bool identities() {
    for (int i = -40; i <= 40; ++i) {
        const T x = T(i) * T(0.1);
        const auto sc = sincos(x);
        const T one = sc.sin * sc.sin + sc.cos * sc.cos;
        if (!within_ulps(one, T(1), 2)) return false;
        if (x > T(-1.5) && x < T(1.5) && !within_ulps(atan(tan(x)), x, 4)) return false;
        // acos is ill-conditioned near 0 and pi (error x cot x / x): check where it is not.
        if (x >= T(0.5) && x <= T(2.5) && !within_ulps(acos(cos(x)), x, 8)) return false;
    }
    return sqrt(T(2)) * sqrt(T(2)) != T(0) && sqrt(T(144)) == T(12) && sqrt(std::numeric_limits<T>::denorm_min()) > T(0);
}
static_assert(identities<float>());
static_assert(identities<double>());
#if CXFORM_LONG_DOUBLE_MATH
static_assert(identities<long double>());
#endif

// Bit tools: exact.
static_assert(abs(-2.5) == 2.5 && is_pos_zero(abs(-0.0)) && copysign(3.0, -0.0) == -3.0);
static_assert(floor(-0.5) == -1.0 && is_neg_zero(floor(-0.0)) && floor(2.0) == 2.0 &&
              floor(1e300) == 1e300 && floor(-1.5f) == -2.0f && floor(2.5L) == 2.0L);
static_assert(ceil(-0.5) == 0.0 && signbit(ceil(-0.5)) && ceil(1.25) == 2.0);
static_assert(trunc(-2.7) == -2.0 && round(2.5) == 3.0 && round(-2.5) == -3.0);
static_assert(fmod(10.0, 3.0) == 1.0 && fmod(-10.0, 3.0) == -1.0 && fmod(1e300, 7.0) == fmod(1e300, -7.0));
static_assert(fmod(5.5, 0.5) == 0.0 && is_nan(fmod(1.0, 0.0)) && fmod(2.0, std::numeric_limits<double>::infinity()) == 2.0);
static_assert(remainder(10.0, 3.0) == 1.0 && remainder(11.0, 3.0) == -1.0 &&
              remainder(5.0, 2.0) == 1.0 && remainder(7.0, 2.0) == -1.0 && remainder(7.5L, 2.0L) == -0.5L);
static_assert(remainder(1e22, 360.0) == -80.0);  // 1e22 = 280 (mod 360)
static_assert(frexp(8.0).mantissa == 0.5 && frexp(8.0).exponent == 4 && frexp(-0.75f).exponent == 0);
static_assert(ldexp(0.5, 4) == 8.0 && ldexp(1.0, -1074) == 0x1p-1074 && ldexp(1.0L, 16000) > 1e4000L);
static_assert(ldexp(1.0, 2000) == std::numeric_limits<double>::infinity());
static_assert(frexp(0x1p-1074).exponent == -1073 && frexp(1e4000L).mantissa >= 0.5L);

// Correctly rounded float: each listed correction (math/detail/float_rounding.hpp; the values are
// MPFR's, checked again by tests/math_mpfr) is what the function gives in a constant expression.
template <class F, std::size_t N>
constexpr bool gives_corrections(F f, const std::array<cxform::detail::float_correction, N>& list) {
    for (const auto& c : list)
        if (__builtin_bit_cast(std::uint32_t, f(__builtin_bit_cast(float, c.x))) != c.result) return false;
    return true;
}
static_assert(gives_corrections([](float x) { return cxform::sin(x); }, cxform::detail::sin_float_corrections));
static_assert(gives_corrections([](float x) { return cxform::sincos(x).sin; }, cxform::detail::sin_float_corrections));
static_assert(gives_corrections([](float x) { return cxform::cos(x); }, cxform::detail::cos_float_corrections));
static_assert(gives_corrections([](float x) { return cxform::sincos(x).cos; }, cxform::detail::cos_float_corrections));
static_assert(gives_corrections([](float x) { return cxform::tan(x); }, cxform::detail::tan_float_corrections));
static_assert(gives_corrections([](float x) { return cxform::asin(x); }, cxform::detail::asin_float_corrections));
static_assert(gives_corrections([](float x) { return cxform::acos(x); }, cxform::detail::acos_float_corrections));
static_assert(gives_corrections([](float x) { return cxform::atan(x); }, cxform::detail::atan_float_corrections));

// float atan2 is correctly rounded in constant expressions too (math/inverse_trig.hpp,
// atan2_float). Two of CORE-MATH's binary32 hard cases that reach the accurate path, with MPFR's
// correctly rounded values (the double result rounded to float gives 0x1.921facp+1 for both):
static_assert(cxform::atan2(0x1.15cadcp+3f, -0x1.0cd504p+23f) == 0x1.921faep+1f);
static_assert(cxform::atan2(0x1.afb924p+3f, -0x1.50688ep+23f) == 0x1.921faap+1f);
// A tie by closed form: 3 2^-149 / 2 = 1.5 2^-149 is the midpoint between the subnormals 2^-149
// and 2^-148, and atan q < q, so the correctly rounded value is 2^-149 (ties-to-even would give
// 2^-148).
static_assert(cxform::atan2(0x1.8p-148f, 2.0f) == 0x1p-149f);
static_assert(cxform::atan2(-0x1.8p-148f, 2.0f) == -0x1p-149f);
static_assert(cxform::atan2(0x1p-149f, 2.0f) == 0.0f);  // 2^-150: the midpoint below 2^-149

// double sin, cos and tan are correctly rounded in constant expressions too (math/trig.hpp):
// three of CORE-MATH's binary64 hard cases where the fast path's rounding test fails and the
// accurate path (math/detail/trig_accurate.hpp) decides, with MPFR's correctly rounded values
// (the fast path's sum would round to the neighbour: ...88e, ...f96 and ...f97).
static_assert(cxform::sin(0x1.005023d32fee5p+1) == 0x1.d109ad145c88fp-1);
static_assert(cxform::cos(0x1.0346a25a58d14p-20) == 0x1.fffffffffef97p-1);
static_assert(cxform::tan(0x1.07ab3a02f73c2p-4) == 0x1.08089d991cf96p-4);
static_assert(cxform::sincos(-0x1.005023d32fee5p+1).sin == -0x1.d109ad145c88fp-1);

// double atan, asin, acos and atan2 likewise (math/inverse_trig.hpp): CORE-MATH's binary64 hard
// cases where the fast path's rounding test fails and the accurate path
// (math/detail/inverse_trig_accurate.hpp) decides, with MPFR's correctly rounded values; and two
// quotients that are exact subnormal midpoints, which round toward zero (ties-to-even would give
// 0x1p-1022 and 0x0.0000000000002p-1022).
static_assert(cxform::atan(0x1.000321dec01a8p-10) == 0x1.00031c8938d9ep-10);
static_assert(cxform::atan(-0x1.002a1bf91d1aep+2) == -0x1.5372b040512dcp+0);
static_assert(cxform::asin(0x1.021e9520a507cp-1) == 0x1.0e8887427e054p-1);
static_assert(cxform::acos(0x1.c15aa293be744p-1) == 0x1.ffde10d37aca4p-2);
static_assert(cxform::acos(-0x1.c15aa293be744p-1) == 0x1.5223f329d3784p+1);
static_assert(cxform::acos(-0x1.fd672cece675dp-41) == 0x1.921fb54443d03p+0);
static_assert(cxform::atan2(-0x1.49343d4e26bb6p+53, 0x1.d786165a1b544p+51) == -0x1.3a18eab6b8e0dp+0);
static_assert(cxform::atan2(0x1.fffffffffffffp-356, 0x1p+667) == 0x0.fffffffffffffp-1022);
static_assert(cxform::atan2(0x0.0000000000003p-1022, 2.0) == 0x0.0000000000001p-1022);

// The integer float path of targets without a double FPU (math/detail/float_trig_int.hpp) gives
// the double path's (correctly rounded) bits in constant expressions too.
constexpr bool integer_path_agrees(float x) {
    using namespace cxform::detail;
    auto same = [](float a, float b) {
        return __builtin_bit_cast(std::uint32_t, a) == __builtin_bit_cast(std::uint32_t, b);
    };
    const float y = x / 64;
    return same(sin_float_int(x), cxform::sin(x)) && same(cos_float_int(x), cxform::cos(x)) &&
           same(tan_float_int(x), cxform::tan(x)) && same(atan_float_int(x), cxform::atan(x)) &&
           (!(y >= -1.0f && y <= 1.0f) ||
            (same(asin_float_int(y), cxform::asin(y)) && same(acos_float_int(y), cxform::acos(y)))) &&
           same(sincos_unit_float_int(x, false).sin, cxform::sin(cxform::degrees(x))) &&
           same(tan_unit_float_int(x, true), cxform::tan(cxform::turns(x)));
}
static_assert(integer_path_agrees(0.5f) && integer_path_agrees(-3.0f) && integer_path_agrees(100.25f));
static_assert(integer_path_agrees(0x1.921fb6p+0f) && integer_path_agrees(-0x1.33333p+13f));
static_assert(integer_path_agrees(0x1p-10f) && integer_path_agrees(1e30f) && integer_path_agrees(-45.0f));

// The float fast paths' range test on the encoding (float_rounding.hpp): the bounds themselves
// are in, the floats next to them and NaN, infinities and zeros are out, for either sign.
constexpr bool magnitude_within(float x) {
    return cxform::detail::float_magnitude_within(x, 0x1p-12f, 0x1.fffffep-1f);
}
static_assert(magnitude_within(0x1p-12f) && magnitude_within(-0x1p-12f) && magnitude_within(0.5f) &&
              magnitude_within(0x1.fffffep-1f) && magnitude_within(-0x1.fffffep-1f));
static_assert(!magnitude_within(0x1.fffffep-13f) && !magnitude_within(-0x1.fffffep-13f) &&
              !magnitude_within(1.0f) && !magnitude_within(-1.0f) && !magnitude_within(0.0f) &&
              !magnitude_within(-0.0f) && !magnitude_within(std::numeric_limits<float>::infinity()) &&
              !magnitude_within(-std::numeric_limits<float>::infinity()) &&
              !magnitude_within(std::numeric_limits<float>::quiet_NaN()) &&
              !magnitude_within(-std::numeric_limits<float>::quiet_NaN()));
// sin, cos and tan's range ends at the largest float <= medium_limit<double>.
constexpr float trig_fast_end = cxform::detail::float_trig_fast_end;
static_assert(static_cast<double>(trig_fast_end) <= cxform::detail::medium_limit<double> &&
              static_cast<double>(__builtin_bit_cast(float, __builtin_bit_cast(std::uint32_t, trig_fast_end) + 1u)) >
                  cxform::detail::medium_limit<double> &&
              cxform::detail::float_in_double_range(trig_fast_end) &&
              !cxform::detail::float_in_double_range(
                  __builtin_bit_cast(float, __builtin_bit_cast(std::uint32_t, trig_fast_end) + 1u)));

// The cost proof: 40,000 sines in ONE constant expression within Clang's default
// -fconstexpr-steps (1,048,576): about 25.5 steps per sine, loop included (docs/math.md).
constexpr std::size_t table_size = 40000;
constexpr auto sine_table = [] {
    std::array<double, table_size> t{};
    for (std::size_t i = 0; i < table_size; ++i)
        t[i] = cxform::sin(2.0 * 3.141592653589793 * static_cast<double>(i) / double(table_size));
    return t;
}();
static_assert(sine_table[0] == 0.0 && sine_table[table_size / 4] == 1.0 &&
              sine_table[3 * table_size / 4] == -1.0);
// sin(fl(pi/4)) correctly rounded (MPFR; sqrt(1/2) itself rounds to ...bcd).
static_assert(sine_table[table_size / 8] == 0x1.6a09e667f3bccp-1);

}  // namespace
