// static_assert suite for <cxform/angle.hpp>: units, exact angles, arithmetic, literals.
#include <cxform/angle.hpp>
#include <cxform/approx.hpp>

#include <type_traits>

namespace {
using namespace cxform;
using namespace cxform::literals;

// An aggregate value type (structural where its element type is).
static_assert(std::is_aggregate_v<angle<double>>);
static_assert(std::is_trivially_copyable_v<angle<float>>);
static_assert(std::is_same_v<decltype(30_deg), angle<double>>);
static_assert(std::is_same_v<decltype(30_degf), angle<float>>);
static_assert(std::is_same_v<decltype(0.5_radl), angle<long double>>);
static_assert(std::is_same_v<decltype(degrees(90)), angle<double>>);
// A bare number is not an angle.
static_assert(!std::is_convertible_v<double, angle<double>>);

// Exact angles: multiples of 90 degrees and of a quarter turn, and 30/60 degrees.
template <class T>
constexpr bool exact_angles() {
    for (int k = -8; k <= 8; ++k) {
        const auto sc = sincos(degrees(T(90 * k)));
        const int m = ((k % 4) + 4) % 4;
        const T s = m == 1 ? T(1) : m == 3 ? T(-1) : T(0);
        const T c = m == 0 ? T(1) : m == 2 ? T(-1) : T(0);
        if (sc.sin != s || sc.cos != c) return false;
        const auto st = sincos(turns(T(k) / T(4)));
        if (st.sin != s || st.cos != c) return false;
    }
    for (int k = -8; k <= 8; ++k) {  // 30 + 90k: sine or cosine exactly ±1/2
        const auto sc = sincos(degrees(T(30 + 90 * k)));
        const int m = ((k % 4) + 4) % 4;
        const bool ok = m == 0 ? sc.sin == T(0.5) : m == 1 ? sc.cos == T(-0.5)
                      : m == 2 ? sc.sin == T(-0.5) : sc.cos == T(0.5);
        if (!ok) return false;
    }
    return sin(degrees(T(30))) == T(0.5) && cos(degrees(T(60))) == T(0.5) &&
           sin(degrees(T(150))) == T(0.5) && sin(degrees(T(-30))) == T(-0.5) &&
           cos(degrees(T(120))) == T(-0.5) && cos(degrees(T(-60))) == T(0.5);
}
static_assert(exact_angles<float>());
static_assert(exact_angles<double>());
#if CXFORM_LONG_DOUBLE_MATH
static_assert(exact_angles<long double>());
#endif

static_assert(cos(90_deg) == 0.0 && sin(180_deg) == 0.0 && sin(-90_deg) == -1.0);
static_assert(sin(30_deg) == 0.5 && cos(60_deg) == 0.5);
static_assert(sin(30_degf) == 0.5f && cos(60_degf) == 0.5f);
#if CXFORM_LONG_DOUBLE_MATH
static_assert(sin(30_degl) == 0.5L);
#endif
static_assert(cos(0.25_turn) == 0.0 && sin(0.5_turn) == 0.0 && sin(-0.25_turn) == -1.0);
static_assert(tan(45_deg) == 1.0 && tan(-45_deg) == -1.0 && tan(180_deg) == 0.0);
static_assert(tan(135_deg) == -1.0 && tan(225_deg) == 1.0 && tan(0.125_turnf) == 1.0f);
static_assert(is_nan(tan(90_deg)) && is_nan(tan(-0.25_turn)));
#if CXFORM_LONG_DOUBLE_MATH
static_assert(tan(-180_degl) == 0.0L);
#endif
static_assert(within_ulps(tan(30_deg), 0x1.279a74590331cp-1, 1));  // 1/sqrt(3), MPFR-rounded

// Large angles are reduced exactly in their own unit: 360 * 2777 + 30 degrees is 30 degrees.
static_assert(sin(degrees(360.0 * 2777 + 30)) == 0.5);
static_assert(sin(degrees(1e6 + 30)) == sin(degrees(310.0)));
static_assert(sin(turns(1e9 + 0.25)) == 1.0);
static_assert(sin(degrees(1e22)) == sin(degrees(280.0)));  // 1e22 = 280 (mod 360), exactly

// Same value whichever unit it is written in (1 ulp: the radians path rounds once more).
static_assert(sin(radians(0.5)) == cxform::sin(0.5) && cos(1.5_rad) == cxform::cos(1.5));
}  // namespace

namespace {
using namespace cxform;
using namespace cxform::literals;
// Arithmetic keeps the unit; comparisons compare quantities.
static_assert((30_deg + 60_deg).unit == angle_unit::degrees && (30_deg + 60_deg).value == 90.0);
static_assert(30_deg + 60_deg == 90_deg && 90_deg == 0.25_turn && 0.5_turn == 180_deg);
static_assert(-30_deg == degrees(-30.0) && 2.0 * 45_deg == 90_deg && 90_deg / 3.0 == 30_deg);
static_assert(30_deg < 45_deg && 1_turn > 359_deg && (90_deg - 0.25_turn).value == 0.0);
static_assert(90_deg / 45_deg == 2.0);
static_assert(180_deg .radians() == 0x1.921fb54442d18p1 && to_radians(90_deg) == 0x1.921fb54442d18p0);
static_assert(0.25_turn .degrees() == 90.0 && 90_deg .turns() == 0.25);
constexpr angle<double> a = [] { angle<double> x = 10_deg; x += 20_deg; return x; }();
static_assert(sin(a) == 0.5);
}  // namespace

// A structural type: usable as a non-type template parameter where the compiler supports
// floating-point class NTTPs (GCC 12 does; Clang 14 does not).
#if defined(__cpp_nontype_template_args) && __cpp_nontype_template_args >= 201911L
namespace {
template <cxform::angle<double> A>
constexpr double sine_of = cxform::sin(A);
using namespace cxform::literals;
static_assert(sine_of<30_deg> == 0.5 && sine_of<cxform::turns(0.75)> == -1.0);
}  // namespace
#endif

// Signed zeros of exact multiples, as IEEE 754's sinPi/cosPi: sin(−0°) = −0 (Annex F's
// sin(−0) = −0 carried to degrees and turns), sin(±180°) = ±0, cos(±90°) = +0.
namespace {
using cxform::signbit;
static_assert(signbit(cxform::sin(cxform::degrees(-0.0))) && signbit(cxform::sin(cxform::turns(-0.0))));
static_assert(!signbit(cxform::sin(cxform::degrees(0.0))) && !signbit(cxform::sin(cxform::degrees(180.0))));
static_assert(signbit(cxform::sin(cxform::degrees(-180.0))) && signbit(cxform::sin(cxform::turns(-0.5f))));
static_assert(!signbit(cxform::cos(cxform::degrees(90.0))) && !signbit(cxform::cos(cxform::degrees(-90.0))));
static_assert(signbit(cxform::tan(cxform::degrees(-0.0))) && signbit(cxform::tan(cxform::degrees(180.0))));

// double sin of degrees and turns is correctly rounded in constant expressions too: inputs where
// the fast path's rounding test fails and the accurate path (trig_accurate_in_unit) decides, with
// MPFR's sinu values (the subnormal one: 2^-1070 turns is 2 pi 2^-1070, rounded to 101 2^-1074).
static_assert(cxform::sin(cxform::degrees(0x1.2149ac7ae2788p+7)) == 0x1.2845ab68c456ep-1);
static_assert(cxform::sin(cxform::degrees(0x1.161ca48bca1acp+9)) == -0x1.1e1847f4a36e7p-2);
static_assert(cxform::sin(cxform::turns(0x1.99d9aa0fa2566p-2)) == 0x1.2c4f4599f678cp-1);
static_assert(cxform::sin(cxform::turns(-0x1.0ce2ebb21a172p-1)) == 0x1.4285c67e94548p-3);
static_assert(cxform::sin(cxform::turns(0x1p-1070)) == 101 * 0x1p-1074);
}  // namespace
