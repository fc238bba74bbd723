// float sin, cos, tan and sincos (of radians and of angles in degrees and turns), atan, asin and
// acos with the integer path forced (CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS:
// the run-time path of targets without a double FPU), on inputs the compiler cannot fold:
//  - against a compile-time table of the same calls (constant evaluation takes the double path):
//    same bits;
//  - against the double path at run time (detail::sin_impl etc., rounded and corrected as
//    cxform::sin does where a double FPU exists), on 400 000 random encodings and near multiples of pi/2:
//    same bits. Both paths are correctly rounded (bench/math checks every input), so they must
//    agree everywhere;
//  - the 32-bit cores' bitwise division against the 128-bit one on 10^6 random pairs.
#define CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS 1
#include <cxform/angle.hpp>
#include <cxform/math.hpp>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "runtime_input.hpp"

static_assert(CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS == 1);

namespace {

constexpr std::size_t n_ct = 256;
// Spread over magnitudes 2^-14 .. 2^25 (Cody-Waite), both signs; every 64th beyond 2^30 (the
// integer reduction's long window; Payne-Hanek on the double path, ~1000 Clang steps each).
constexpr float ct_input(std::size_t i) {
    const float m = 1.0f + static_cast<float>(i % 97) / 97.0f;
    const int e = i % 64 == 0 ? 30 + static_cast<int>(i % 67) : static_cast<int>(i % 40) - 14;
    const float x = e >= 0 ? m * static_cast<float>(std::uint64_t(1) << (e > 62 ? 62 : e)) *
                                 (e > 62 ? 1e11f : 1.0f)
                           : m / static_cast<float>(std::uint64_t(1) << -e);
    return (i & 1) ? -x : x;
}
struct sc {
    float s, c, t, ss, sc_c, sd, cd, td, st, ct_, tt, at, as, ac;
};
constexpr auto ct = [] {
    std::array<sc, n_ct> t{};
    for (std::size_t i = 0; i < n_ct; ++i) {
        const float x = ct_input(i);
        const auto p = cxform::sincos(x);
        const auto d = cxform::degrees(x), u = cxform::turns(x / 64);
        const float y = x / 256;  // often in [-1, 1]
        t[i] = {cxform::sin(x), cxform::cos(x), cxform::tan(x), p.sin, p.cos, cxform::sin(d), cxform::cos(d),
                cxform::tan(d), cxform::sin(u), cxform::cos(u), cxform::tan(u), cxform::atan(x), cxform::asin(y),
                cxform::acos(y)};
    }
    return t;
}();

using cxform_test::opaque;

bool same(float a, float b) {
    return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b) || (std::isnan(a) && std::isnan(b));
}
// A float function on the double path, as cxform evaluates it where a double FPU exists: the
// double evaluation rounded once, corrected from the function's list.
template <std::size_t N>
float double_path(double (*impl)(double), float x, const std::array<cxform::detail::float_correction, N>& list) {
    const double y = impl(static_cast<double>(x));
    return CXFORM_DETAIL_FLOAT_RESULT(x, y, list);
}
namespace cxd = cxform::detail;
float sin_double_path(float x) { return double_path(static_cast<double (*)(double)>(cxd::sin_impl), x, cxd::sin_float_corrections); }
float cos_double_path(float x) { return double_path(static_cast<double (*)(double)>(cxd::cos_impl), x, cxd::cos_float_corrections); }
float tan_double_path(float x) { return double_path(static_cast<double (*)(double)>(cxd::tan_impl), x, cxd::tan_float_corrections); }
float atan_double_path(float x) { return double_path(static_cast<double (*)(double)>(cxd::atan_impl), x, cxd::atan_float_corrections); }
float asin_double_path(float x) { return double_path(static_cast<double (*)(double)>(cxd::asin_impl), x, cxd::asin_float_corrections); }
float acos_double_path(float x) { return double_path(static_cast<double (*)(double)>(cxd::acos_impl), x, cxd::acos_float_corrections); }
// sin, cos and tan of an angle in degrees or turns on the double path (angle.hpp's).
struct unit3 {
    float s, c, t;
};
unit3 unit_double_path(float v, cxform::angle_unit u) {
    const auto r = cxform::detail::sincos_unit(static_cast<double>(v), u);
    return {static_cast<float>(r.sin), static_cast<float>(r.cos),
            static_cast<float>(cxform::detail::tan_unit(static_cast<double>(v), u))};
}

}  // namespace

int main() {
    long bad = 0;
    for (std::size_t i = 0; i < n_ct; ++i) {
        const float x = opaque(ct_input(i));
        const auto p = cxform::sincos(x);
        if (!same(cxform::sin(x), ct[i].s) || !same(cxform::cos(x), ct[i].c) || !same(cxform::tan(x), ct[i].t) ||
            !same(p.sin, ct[i].ss) || !same(p.cos, ct[i].sc_c)) {
            if (bad++ < 10) std::printf("FAIL x = %a: run time differs from compile time\n", double(x));
        }
        const auto d = cxform::degrees(x), u = cxform::turns(x / 64);
        const float y = x / 256;
        if (!same(cxform::sin(d), ct[i].sd) || !same(cxform::cos(d), ct[i].cd) || !same(cxform::tan(d), ct[i].td) ||
            !same(cxform::sin(u), ct[i].st) || !same(cxform::cos(u), ct[i].ct_) || !same(cxform::tan(u), ct[i].tt) ||
            !same(cxform::atan(x), ct[i].at) || !same(cxform::asin(y), ct[i].as) || !same(cxform::acos(y), ct[i].ac)) {
            if (bad++ < 10) std::printf("FAIL x = %a: run time differs from compile time\n", double(x));
        }
    }
    auto rng = cxform_test::make_rng();
    auto next = [&rng] { return static_cast<std::uint64_t>(rng()); };
    long n = 0;
    for (int i = 0; i < 400000; ++i) {
        float x = std::bit_cast<float>(static_cast<std::uint32_t>(next()));
        if (i % 4 == 1) x = static_cast<float>(static_cast<double>(next() % 2000000) * 1.5707963267948966);  // ~k pi/2
        if (i % 4 == 2) x = std::nextafter(x, 0.0f);
        if (!std::isfinite(x)) continue;
        x = opaque(x);
        ++n;
        const auto p = cxform::sincos(x);
        if (!same(cxform::sin(x), sin_double_path(x)) || !same(cxform::cos(x), cos_double_path(x)) ||
            !same(cxform::tan(x), tan_double_path(x)) || !same(p.sin, sin_double_path(x)) ||
            !same(p.cos, cos_double_path(x))) {
            if (bad++ < 10) std::printf("FAIL x = %a: integer path %a %a, double path %a %a\n", double(x),
                                        double(cxform::sin(x)), double(cxform::cos(x)), double(sin_double_path(x)),
                                        double(cos_double_path(x)));
        }
        const float y = std::fmod(x, 1.0f);  // in (-1, 1)
        if (!same(cxform::atan(x), atan_double_path(x)) || !same(cxform::asin(y), asin_double_path(y)) ||
            !same(cxform::acos(y), acos_double_path(y))) {
            if (bad++ < 10) std::printf("FAIL atan(%a) / asin, acos(%a): integer path differs\n", double(x), double(y));
        }
        for (const auto unit : {cxform::angle_unit::degrees, cxform::angle_unit::turns}) {
            const cxform::angle<float> a{unit == cxform::angle_unit::degrees ? x : x / 1024, unit};
            const unit3 want = unit_double_path(a.value, unit);
            if (!same(cxform::sin(a), want.s) || !same(cxform::cos(a), want.c) || !same(cxform::tan(a), want.t)) {
                if (bad++ < 10) std::printf("FAIL %s(%a): integer path differs from the double path\n",
                                            unit == cxform::angle_unit::degrees ? "degrees" : "turns", double(a.value));
            }
        }
    }
    // The 64-step restoring division of 32-bit cores against the 128-bit one used here: the same
    // exact floor(a 2^63 / b) on random normalized pairs and at the ends of the range.
    long div_bad = 0;
    for (int i = 0; i < 1000000; ++i) {
        const std::uint64_t a = next() | (std::uint64_t(1) << 63), b = next() | (std::uint64_t(1) << 63);
        const std::uint64_t pa = i == 0 ? ~std::uint64_t(0) : a, pb = i == 1 ? ~std::uint64_t(0) : b;
        if (cxform::detail::div_q63_bitwise(pa, pb) != cxform::detail::div_q63(pa, pb) && div_bad++ < 5)
            std::printf("FAIL division %llx / %llx\n", static_cast<unsigned long long>(pa),
                        static_cast<unsigned long long>(pb));
    }
    bad += div_bad;
    std::printf("float sin/cos/tan/sincos (radians, degrees, turns), atan/asin/acos, integer path: "
                "%zu compile-time values, "
                "%ld run-time inputs; %ld differ\n", n_ct, n,
                bad);
    return bad == 0 ? 0 : 1;
}
