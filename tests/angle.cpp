// Runtime tests for <cxform/angle.hpp>: exact angles and unit reduction on inputs the compiler
// cannot fold, compile-time == run-time bits, and units that agree with each other.
#include "catch.hpp"
#include "runtime_input.hpp"

#include <cxform/angle.hpp>
#include <cxform/approx.hpp>

#include <cmath>
#include <random>

using namespace cxform;
using namespace cxform::literals;
using cxform_test::opaque;

TEMPLATE_TEST_CASE("angle: exact multiples of 90 degrees and 30 degrees", "[angle]",
                   CXFORM_TEST_MATH_TYPES) {
    using T = TestType;
    for (int k = -12; k <= 12; ++k) {
        const auto sc = sincos(degrees(opaque(T(90 * k))));
        const int m = ((k % 4) + 4) % 4;
        CHECK(sc.sin == (m == 1 ? T(1) : m == 3 ? T(-1) : T(0)));
        CHECK(sc.cos == (m == 0 ? T(1) : m == 2 ? T(-1) : T(0)));
        const auto st = sincos(turns(opaque(T(k) / T(4))));
        CHECK(st.sin == sc.sin);
        CHECK(st.cos == sc.cos);
    }
    CHECK(sin(degrees(opaque(T(30)))) == T(0.5));
    CHECK(cos(degrees(opaque(T(60)))) == T(0.5));
    CHECK(sin(degrees(opaque(T(-30)))) == T(-0.5));
    CHECK(cos(degrees(opaque(T(240)))) == T(-0.5));
}

TEST_CASE("angle: double sin of degrees and turns is correctly rounded where the fast path cannot decide", "[angle]") {
    // MPFR's sinu values; static_tests/angle.cpp checks the same in constant expressions and
    // bench/math (math_accuracy --double-cr-unit) 3 10^7 results of each unit against MPFR.
    CHECK(sin(degrees(opaque(0x1.2149ac7ae2788p+7))) == 0x1.2845ab68c456ep-1);
    CHECK(sin(degrees(opaque(0x1.161ca48bca1acp+9))) == -0x1.1e1847f4a36e7p-2);
    CHECK(sincos(degrees(opaque(0x1.161ca48bca1acp+9))).sin == -0x1.1e1847f4a36e7p-2);
    CHECK(sin(turns(opaque(0x1.99d9aa0fa2566p-2))) == 0x1.2c4f4599f678cp-1);
    CHECK(sin(turns(opaque(-0x1.0ce2ebb21a172p-1))) == 0x1.4285c67e94548p-3);
    CHECK(sin(turns(opaque(0x1p-1070))) == 101 * 0x1p-1074);
}

TEST_CASE("angle: large angles reduce exactly in their own unit", "[angle]") {
    CHECK(sin(degrees(opaque(360.0 * 2777 + 30))) == 0.5);
    CHECK(sin(degrees(opaque(1e6 + 30))) == sin(degrees(310.0)));
    CHECK(cos(turns(opaque(1e12 + 0.5))) == -1.0);
    auto rng = cxform_test::make_rng(3);
    std::uniform_real_distribution<double> d(-360, 360);
    for (int i = 0; i < 5000; ++i) {
        const double a = std::round(d(rng) * 0x1p20) * 0x1p-20;  // 30 bits: a + 360 k exact
        const double k = std::floor(d(rng) * 1000);
        // a + 360 k is exact for these magnitudes, so it must give the same bits as a.
        CHECK(sincos(degrees(opaque(a + 360 * k))).sin == sincos(degrees(a)).sin);
    }
}

TEST_CASE("angle: units agree, and run time equals compile time", "[angle]") {
    constexpr auto ct = sincos(37_deg);
    const auto rt = sincos(degrees(opaque(37.0)));
    CHECK(ct.sin == rt.sin);
    CHECK(ct.cos == rt.cos);
    auto rng = cxform_test::make_rng(5);
    std::uniform_real_distribution<double> d(-720, 720);
    for (int i = 0; i < 5000; ++i) {
        const double deg = opaque(d(rng));
        const double rad = degrees(deg).radians();
        // Degrees are reduced exactly, radians carry one rounding of deg * pi/180: 1 ulp apart
        // at most, except near zeros of the function (relative error grows there).
        const double sd = sin(degrees(deg)), sr = sin(radians(rad));
        CHECK(std::fabs(sd - sr) <= 4e-16 * std::fabs(rad) + 1e-300);
        CHECK(std::fabs(cos(turns(deg / 360)) - cos(degrees(deg))) <= 1e-15);
    }
    CHECK(to_radians(degrees(opaque(180.0))) == 0x1.921fb54442d18p1);
    CHECK((opaque(1.0) * 90_deg) == 0.25_turn);
}

TEMPLATE_TEST_CASE("angle: signed zeros of exact multiples follow sinPi/cosPi", "[angle]",
                   CXFORM_TEST_MATH_TYPES) {
    using T = TestType;
    for (const T k : {T(0), T(1), T(2), T(-1), T(-2), T(7)}) {
        const T neg_zero = opaque(-T(0));
        const T d = opaque(T(180) * k);
        // sin(n·180°) is a zero with the sign of the angle; (−0)° gives −0.
        const T s = sin(degrees(k == T(0) ? neg_zero : d));
        CHECK(s == T(0));
        CHECK(std::signbit(s) == (k == T(0) ? true : k < T(0)));
        // cos(odd·90°) is +0 on both sides.
        CHECK_FALSE(std::signbit(cos(degrees(d + opaque(T(90))))));
        CHECK_FALSE(std::signbit(cos(degrees(d - opaque(T(90))))));
    }
    CHECK(std::signbit(sin(turns(opaque(-T(0))))));
    CHECK(std::signbit(tan(degrees(opaque(-T(0))))));
}
