// float sin, cos, tan and sincos (of radians and of angles in degrees and turns), atan, asin,
// acos and atan2 with the integer path forced (CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS:
// the run-time path of targets without a double FPU), on inputs the compiler cannot fold:
//  - against a compile-time table of the same calls (constant evaluation takes the double path):
//    same bits;
//  - against the double path at run time (detail::sin_impl etc., rounded and corrected as
//    cxform::sin does where a double FPU exists), on 400 000 random encodings and near multiples of pi/2:
//    same bits. Both paths are correctly rounded (bench/math checks every input), so they must
//    agree everywhere;
//  - atan2 also on the binary32 hard cases (the file given as argument: its accurate path);
//  - the 32-bit cores' bitwise division against the 128-bit one on 10^6 random pairs, and
//    wide_float's division by a small integer in 16-bit digits (32-bit cores) against 32-bit ones.
#define CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS 1
// wide_float as on 32-bit cores (16-bit digits), here too.
#define CXFORM_DETAIL_WIDE_DIGIT_BITS 16
#include <cxform/angle.hpp>
#include <cxform/math.hpp>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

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
    float s, c, t, ss, sc_c, sd, cd, td, st, ct_, tt, at, as, ac, a2;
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
                cxform::acos(y), cxform::atan2(x, ct_input(i + 7))};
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

int main(int argc, char** argv) {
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
            !same(cxform::atan(x), ct[i].at) || !same(cxform::asin(y), ct[i].as) || !same(cxform::acos(y), ct[i].ac) ||
            !same(cxform::atan2(x, opaque(ct_input(i + 7))), ct[i].a2)) {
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
        // atan2 against the double path: random encodings, near-diagonal and far-apart pairs.
        float x2 = std::bit_cast<float>(static_cast<std::uint32_t>(next()));
        if (i % 3 == 1) x2 = x * std::ldexp(1.0f + static_cast<float>(next() % 4096) / 4096, static_cast<int>(next() % 5) - 2);
        if (i % 3 == 2) x2 = std::ldexp(x, static_cast<int>(next() % 80) - 40);
        x2 = opaque(x2);
        if (!same(cxform::atan2(x, x2), cxform::detail::atan2_float(x, x2)) && bad++ < 10)
            std::printf("FAIL atan2(%a, %a): integer path differs from the double path\n", double(x), double(x2));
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
    // wide_float's division by a small integer: 16-bit digits (32-bit cores) and 32-bit ones give
    // the same exact quotient.
    for (int i = 0; i < 200000; ++i) {
        const cxform::detail::wide_float a{{next() | (std::uint64_t(1) << 63), next(), next()}, static_cast<int>(next() % 64) - 32, (next() & 1) != 0};
        const std::uint32_t d = static_cast<std::uint32_t>(next() % 65535 + 1);
        const auto q16 = cxform::detail::divide_by_small<16>(a, d), q32 = cxform::detail::divide_by_small<32>(a, d);
        if ((q16.m[0] != q32.m[0] || q16.m[1] != q32.m[1] || q16.m[2] != q32.m[2] || q16.e != q32.e ||
             q16.neg != q32.neg) && bad++ < 10)
            std::printf("FAIL wide_float / %u: 16-bit and 32-bit digits differ\n", d);
    }
    // atan2's binary32 hard cases (tests/math_mpfr/hard_cases/atan2f.txt), all sign and swap
    // variants: many reach the 192-bit path.
    long hard = 0;
    if (argc > 1) {
        std::ifstream in(argv[1]);
        if (!in) {
            std::printf("FAIL cannot read %s\n", argv[1]);
            ++bad;
        }
        std::string line;
        while (std::getline(in, line)) {
            if (line.empty() || line[0] == '#') continue;
            char* end = nullptr;
            const float y0 = std::strtof(line.c_str(), &end), x0 = std::strtof(*end == ',' ? end + 1 : end, nullptr);
            for (int v = 0; v < 8; ++v) {
                const float yy = opaque((v & 1 ? -1.0f : 1.0f) * (v & 4 ? x0 : y0)),
                            xx = opaque((v & 2 ? -1.0f : 1.0f) * (v & 4 ? y0 : x0));
                ++hard;
                if (!same(cxform::atan2(yy, xx), cxform::detail::atan2_float(yy, xx)) && bad++ < 10)
                    std::printf("FAIL hard atan2(%a, %a): integer path differs\n", double(yy), double(xx));
            }
        }
    }
    std::printf("float sin/cos/tan/sincos (radians, degrees, turns), atan/asin/acos/atan2, integer path: "
                "%zu compile-time values, %ld run-time inputs, %ld atan2 hard-case results; %ld differ\n", n_ct, n,
                hard, bad);
    return bad == 0 ? 0 : 1;
}
