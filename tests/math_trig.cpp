// Runtime tests for <cxform/math.hpp>: the MPFR reference points and the special values, on
// inputs the compiler cannot fold; compile-time and run-time results agree bit for bit; random
// sampling against the C library as a coarse sanity check (MPFR, not glibc, is the oracle: see
// tests/math_mpfr/).
#include "catch.hpp"
#include "runtime_input.hpp"

#include <cxform/approx.hpp>
#include <cxform/math.hpp>

#include "../static_tests/data/math_reference.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>
#include <utility>
#include <vector>

using cxform_test::opaque;

namespace {

using namespace cxform_reference;

template <class T, std::size_t N>
constexpr std::array<T, N> all_at_compile_time(const ref<T> (&t)[N]) {
    std::array<T, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = eval(t[i].f, t[i].x, t[i].y);
    return out;
}
constexpr auto double_ct = all_at_compile_time(double_points);
constexpr auto float_ct = all_at_compile_time(float_points);
#if CXFORM_LONG_DOUBLE_MATH
constexpr auto long_double_ct = all_at_compile_time(long_double_points);
#endif

template <class T>
bool same_bits(T a, T b) {
    if (a != a && b != b) return true;
    // x87 long double: 10 value bytes (the rest is padding); binary128: all 16.
    return std::memcmp(&a, &b, std::numeric_limits<T>::digits == 64 ? 10 : sizeof(T)) == 0;
}

template <class T, std::size_t N, class CT>
void check_points(const ref<T> (&t)[N], const CT& ct) {
    for (std::size_t i = 0; i < N; ++i) {
        const T got = eval(t[i].f, opaque(t[i].x), opaque(t[i].y));
        INFO("point " << i << " x = " << double(t[i].x));
        CHECK(cxform::ulp_distance(got, t[i].r) <= (t[i].f == ref_fn::sqrt ? 0u : 1u));
        CHECK(same_bits(got, ct[i]));
    }
}

}  // namespace

TEST_CASE("math: MPFR reference points at run time, bit-identical to compile time", "[math]") {
    check_points(double_points, double_ct);
    check_points(float_points, float_ct);
#if CXFORM_LONG_DOUBLE_MATH
    check_points(long_double_points, long_double_ct);
#endif
}

TEMPLATE_TEST_CASE("math: special values at run time", "[math]", CXFORM_TEST_MATH_TYPES) {
    using T = TestType;
    const T inf = opaque(std::numeric_limits<T>::infinity());
    const T nan = opaque(std::numeric_limits<T>::quiet_NaN());
    const T zero = opaque(T(0)), mzero = opaque(T(-0.0));
    CHECK(std::signbit(cxform::sin(mzero)));
    CHECK(!std::signbit(cxform::sin(zero)));
    CHECK(std::isnan(cxform::sin(inf)));
    CHECK(std::isnan(cxform::cos(-inf)));
    CHECK(std::isnan(cxform::tan(nan)));
    CHECK(std::isnan(cxform::sqrt(opaque(T(-1)))));
    CHECK(cxform::sqrt(inf) == inf);
    CHECK(std::signbit(cxform::sqrt(mzero)));
    CHECK(std::isnan(cxform::asin(opaque(T(1.0625)))));
    CHECK(std::isnan(cxform::acos(nan)));
    CHECK(cxform::atan2(zero, mzero) == cxform::atan2(T(0), T(-0.0)));
    CHECK(cxform::atan2(mzero, mzero) < T(-3));
    CHECK(std::signbit(cxform::atan2(mzero, opaque(T(1)))));
    CHECK(cxform::atan2(inf, -inf) > T(2.35));
    CHECK(std::isnan(cxform::atan2(nan, opaque(T(1)))));
    CHECK(cxform::atan(inf) == cxform::atan(std::numeric_limits<T>::infinity()));
}

TEMPLATE_TEST_CASE("math: random sampling, sanity against the C library", "[math]", float, double) {
    using T = TestType;
    auto rng = cxform_test::make_rng();
    std::uniform_real_distribution<double> d(-1e4, 1e4), u(-1, 1);
    // Both are accurate to about 0.5 ulp, so they may differ by 1 ulp, never more.
    for (int i = 0; i < 20000; ++i) {
        const T x = static_cast<T>(d(rng)), y = static_cast<T>(u(rng));
        INFO("x = " << double(x) << " y = " << double(y));
        CHECK(cxform::ulp_distance(cxform::sin(x), std::sin(x)) <= 1);
        CHECK(cxform::ulp_distance(cxform::cos(x), std::cos(x)) <= 1);
        CHECK(cxform::ulp_distance(cxform::sqrt(std::fabs(x)), std::sqrt(std::fabs(x))) == 0);
        CHECK(cxform::ulp_distance(cxform::atan2(y, x), std::atan2(y, x)) <= 1);
        CHECK(cxform::ulp_distance(cxform::asin(y), std::asin(y)) <= 1);
        CHECK(cxform::ulp_distance(cxform::acos(y), std::acos(y)) <= 1);
        CHECK(cxform::ulp_distance(cxform::atan(x), std::atan(x)) <= 1);
    }
}

#if !CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS
namespace {

// Floats for the float fast paths: uniform over the encodings of [lo, hi] with either sign, the
// floats nearest the points `near` (each with its neighbours), and any encoding at all.
std::vector<float> fast_path_inputs(float lo, float hi, const std::vector<double>& near) {
    auto rng = cxform_test::make_rng(20261221);
    const auto a = std::bit_cast<std::uint32_t>(lo), b = std::bit_cast<std::uint32_t>(hi);
    std::vector<float> in;
    for (int i = 0; i < 20000; ++i) {
        const float x = std::bit_cast<float>(a + static_cast<std::uint32_t>(rng() % (b - a + 1)));
        in.push_back(i % 2 ? -x : x);
    }
    for (const double v : near)
        for (float x = std::nextafter(std::nextafter(static_cast<float>(v), 0.0f), 0.0f), i = 0; i < 5; ++i) {
            in.push_back(cxform_test::opaque(x));
            x = std::nextafter(x, 2 * x);
        }
    for (int i = 0; i < 2000; ++i) in.push_back(std::bit_cast<float>(static_cast<std::uint32_t>(rng())));
    return in;
}

// Every input's float from `fast` (a fast path, separate or fused) against the double path's
// (`accurate`); `kernel` (x -> double) is the fast path's unrounded value, whose rounding test
// must decide almost every input in `lo`..`hi` (else the comparison would test the fallback).
template <std::uint32_t Window, class Fast, class Accurate, class Kernel>
void check_fast_path(const char* what, const std::vector<float>& in, float lo, float hi, Fast fast,
                     Accurate accurate, Kernel kernel) {
    INFO(what);
    long differ = 0, in_range = 0, decided = 0;
    for (const float x : in) {
        const float want = accurate(x), got = fast(x);
        if (!same_bits(got, want)) {
            if (++differ <= 5) UNSCOPED_INFO("x = " << double(x) << ": " << double(got) << " vs " << double(want));
        }
        if (std::fabs(x) >= lo && std::fabs(x) <= hi) {
            ++in_range;
            decided += cxform::detail::float_rounding_decided<Window>(kernel(x));
        }
    }
    CHECK(differ == 0);
    CHECK(decided >= in_range - in_range / 1000);
    CHECK(in_range > 10000);
}

}  // namespace

TEST_CASE("math: the float rounding test decides exactly where the 29 low bits are more than 64 from 2^28",
          "[math]") {
    // float_rounding_decided is written for the instructions it becomes (a shift into the top of
    // 32 bits); its meaning is the plain test below, checked at and around both edges of the
    // window in every position of the higher bits, and on random doubles.
    const auto plain = [](double v) {
        const std::int64_t low = static_cast<std::int64_t>(std::bit_cast<std::uint64_t>(v) & 0x1fffffffu);
        return low - 0x10000000 > 64 || low - 0x10000000 < -64;
    };
    long checked = 0, decided = 0;
    auto rng = cxform_test::make_rng(20261222);
    for (int i = 0; i < 4000; ++i) {
        const std::uint64_t high = rng() & ~std::uint64_t{0x1fffffff};
        for (const std::int64_t d : {-66, -65, -64, -63, 0, 63, 64, 65, 66}) {
            const double v = cxform_test::opaque(
                std::bit_cast<double>(high | static_cast<std::uint64_t>(0x10000000 + d)));
            CHECK(cxform::detail::float_rounding_decided(v) == plain(v));
            decided += plain(v);
            ++checked;
        }
        for (const std::uint64_t low : {std::uint64_t{0}, std::uint64_t{0x1fffffff}, rng() & 0x1fffffff}) {
            const double v = cxform_test::opaque(std::bit_cast<double>(high | low));
            CHECK(cxform::detail::float_rounding_decided(v) == plain(v));
            ++checked;
        }
    }
    CHECK(decided == 4000 * 4);  // -66, -65, 65, 66 of the nine offsets
    CHECK(checked == 4000 * 12);
}

TEST_CASE("math: the reciprocal estimate of the float atan paths is within its bound", "[math]") {
    // atan_octant_in_double's proof takes |r d - 1| <= 1.5 2^-12 from x86's rcpss (Intel's and
    // AMD's manuals) or the division elsewhere: every float in [1, 2), and powers of two across
    // the range it is used on ([2^-125, 2^125]), checked on the CPU running the tests.
    double worst = 0;
    for (auto b = std::bit_cast<std::uint32_t>(1.0f); b < std::bit_cast<std::uint32_t>(2.0f); ++b) {
        const float d = cxform_test::opaque(std::bit_cast<float>(b));
        worst = std::max(worst, std::fabs(static_cast<double>(cxform::detail::reciprocal_estimate(d)) * d - 1.0));
    }
    for (int e = -125; e <= 125; ++e)
        for (const float m : {1.0f, 1.3f, 1.999f}) {
            const float d = cxform_test::opaque(std::ldexp(m, e));
            worst = std::max(worst, std::fabs(static_cast<double>(cxform::detail::reciprocal_estimate(d)) * d - 1.0));
        }
    CHECK(worst <= 0x1.8p-12);
    CHECK(worst > 0.0);  // an estimate on x86, the rounded quotient elsewhere: never exact everywhere
}

TEST_CASE("math: float fast paths, separate and fused, give the double path's floats", "[math]") {
    // The fast paths (math/trig.hpp, math/inverse_trig.hpp) are written once for separate
    // products and once fused (madd): the fused one runs here through the C library's fma (the
    // same values as the instruction), and as the FMA clone the public functions call where the
    // CPU has FMA (CXFORM_DETAIL_FMA_DISPATCH). Reference: the double path, rounded and corrected
    // (correctly rounded; tests/math_mpfr checks it against MPFR). Inputs near multiples of pi/32
    // (the trig reduction's worst), near 2^12 (where it changes route) and near (k + 1/2)/256
    // and its reciprocal (where the atan reduction's row depends on the reciprocal estimate).
    using namespace cxform::detail;
    std::vector<double> pi32, half256;
    for (double k = 1; k < 0x1p24; k = k * 1.37 + 1) pi32.push_back(k * 0x1.921fb54442d18p-4);
    pi32.push_back(0x1p12);  // where reduce_pi32 changes from its float to its double route
    for (int k = 0; k < 256; ++k) {
        half256.push_back((k + 0.5) / 256);
        half256.push_back(256 / (k + 0.5));
    }
    const float trig_hi = float_trig_fast_end, inv_hi = 0x1.fffffep-1f;
    const auto trig_in = fast_path_inputs(0x1p-12f, trig_hi, pi32),
               atan_in = fast_path_inputs(0x1p-12f, 0x1p24f, half256),
               asin_in = fast_path_inputs(0x1p-12f, inv_hi, half256);
#define CXFORM_TEST_FAST(fn, window, in, lo, hi, kernel_sep, kernel_fused)                               \
    check_fast_path<window>(#fn " separate", in, lo, hi, [](float x) { return fn##_float_fast<false>(x); }, \
                            [](float x) { return fn##_float_accurate(x); },                               \
                            [](float x) { return kernel_sep; });                                          \
    check_fast_path<window>(#fn " fused", in, lo, hi, [](float x) { return fn##_float_fast<true>(x); },     \
                            [](float x) { return fn##_float_accurate(x); },                               \
                            [](float x) { return kernel_fused; });                                        \
    check_fast_path<window>(#fn " public", in, lo, hi, [](float x) { return cxform::fn(x); },             \
                            [](float x) { return fn##_float_accurate(x); },                               \
                            [](float x) { return kernel_sep; })
#define CXFORM_TEST_ROW(fused, offset) \
    sin_pi32_row<fused>(reduce_pi32<fused>(x).y, reduce_pi32<fused>(x).k + (offset))
    CXFORM_TEST_FAST(sin, sin_cos_float_window, trig_in, 0x1p-12f, trig_hi, CXFORM_TEST_ROW(false, 0u),
                     CXFORM_TEST_ROW(true, 0u));
    CXFORM_TEST_FAST(cos, sin_cos_float_window, trig_in, 0x1p-12f, trig_hi, CXFORM_TEST_ROW(false, 16u),
                     CXFORM_TEST_ROW(true, 16u));
    CXFORM_TEST_FAST(tan, tan_float_window, trig_in, 0x1p-12f, trig_hi,
                     CXFORM_TEST_ROW(false, 0u) / CXFORM_TEST_ROW(false, 16u),
                     CXFORM_TEST_ROW(true, 0u) / CXFORM_TEST_ROW(true, 16u));
#undef CXFORM_TEST_ROW
    CXFORM_TEST_FAST(atan, 64, atan_in, 0x1p-12f, 0x1p24f, atan_float_in_double<false>(x),
                     atan_float_in_double<true>(x));
    CXFORM_TEST_FAST(asin, asin_acos_float_window, asin_in, 0x1p-12f, inv_hi, asin_acos_float_in_double<false>(x, false),
                     asin_acos_float_in_double<true>(x, false));
    CXFORM_TEST_FAST(acos, asin_acos_float_window, asin_in, 0x1p-12f, inv_hi, asin_acos_float_in_double<false>(x, true),
                     asin_acos_float_in_double<true>(x, true));
#undef CXFORM_TEST_FAST
    // sincos: both halves; atan2: each float of atan_in over 1 and over a random float.
    const auto same_pair = [](cxform::sincos_result<float> a, cxform::sincos_result<float> b) {
        return same_bits(a.sin, b.sin) && same_bits(a.cos, b.cos);
    };
    long differ = 0;
    auto rng = cxform_test::make_rng(7);
    for (const float x : trig_in) {
        const auto want = sincos_float_accurate(x);
        differ += !same_pair(sincos_float_fast<false>(x), want);
        differ += !same_pair(sincos_float_fast<true>(x), want);
        differ += !same_pair(cxform::sincos(x), want);
    }
    for (const float x : atan_in) {
        const float y = std::bit_cast<float>(static_cast<std::uint32_t>(rng()) & 0x7fffffffu) *
                        (x < 0 ? -1.0f : 1.0f);
        for (const auto& [n, d] : {std::pair{x, 1.0f}, std::pair{1.0f, x}, std::pair{y, x}}) {
            const float want = atan2_float(n, d);
            differ += !same_bits(atan2_float_fast<false>(n, d), want) +
                      !same_bits(atan2_float_fast<true>(n, d), want) + !same_bits(cxform::atan2(n, d), want);
        }
    }
    CHECK(differ == 0);
    // Where the dispatch exists and the CPU has FMA, the public calls above ran the FMA clones.
#if defined(__x86_64__) && !CXFORM_DETAIL_FAST_FMA && !defined(CXFORM_NO_FMA_DISPATCH)
    STATIC_REQUIRE(CXFORM_DETAIL_FMA_DISPATCH == 1);
    WARN("FMA clones " << (CXFORM_DETAIL_CPU_HAS_FMA() ? "ran" : "not run: this CPU has no FMA"));
#endif
}
#endif

TEST_CASE("math: double paths with fused product errors give the same values", "[math]") {
    // The correctly rounded double functions take `Fused` (math/detail/fp.hpp): the exact error
    // of a product by fma instead of Dekker's splits, the same value, so every intermediate must
    // be the same. The fused kernels run here through the C library's fma (the instruction's
    // values) on any CPU, hi and lo compared bit for bit; then the public calls, which take the
    // FMA clones where the CPU has FMA (CXFORM_DETAIL_FMA_DISPATCH), against the separate impls.
    using namespace cxform::detail;
    auto rng = cxform_test::make_rng(20261223);
    const auto same_dd = [](dd<double> a, dd<double> b) { return same_bits(a.hi, b.hi) && same_bits(a.lo, b.lo); };
    std::uniform_real_distribution<double> unit(0.0, 1.0), wide(-8.0, 8.0);
    long kernels = 0, functions = 0;
    for (int i = 0; i < 20000; ++i) {
        const double u = cxform_test::opaque(unit(rng)), v = cxform_test::opaque(unit(rng)),
                     n = u < v ? u : v, d = u < v ? v : u, w = cxform_test::opaque(wide(rng)),
                     any = std::bit_cast<double>(static_cast<std::uint64_t>(rng()));
        kernels += !same_dd(two_prod<double, true>(w, u), two_prod<double, false>(w, u));
        kernels += !same_dd(dd_div<double, true>({w, 0.0}, {d, 0.0}), dd_div<double, false>({w, 0.0}, {d, 0.0}));
        kernels += !same_dd(atan_table_kernel<true>({n, 0.0}, {d, 0.0}), atan_table_kernel<false>({n, 0.0}, {d, 0.0}));
        kernels += !same_dd(sqrt_one_minus_square<double, true>(u), sqrt_one_minus_square<double, false>(u));
        for (const double x : {w, u, any}) {
            functions += !same_bits(cxform::tan(x), tan_impl<false>(x)) + !same_bits(cxform::atan(x), atan_impl<false>(x)) +
                         !same_bits(cxform::asin(x), asin_impl<false>(x)) + !same_bits(cxform::acos(x), acos_impl<false>(x)) +
                         !same_bits(cxform::atan2(x, w), atan2_impl<false>(x, w)) + !same_bits(cxform::sin(x), sin_impl(x)) +
                         !same_bits(cxform::cos(x), cos_impl(x));
            functions += !same_bits(tan_impl<true>(x), tan_impl<false>(x)) + !same_bits(atan_impl<true>(x), atan_impl<false>(x)) +
                         !same_bits(asin_impl<true>(x), asin_impl<false>(x)) + !same_bits(atan2_impl<true>(x, w), atan2_impl<false>(x, w));
        }
    }
    CHECK(kernels == 0);
    CHECK(functions == 0);
}

// At run time cxform::sqrt is the square-root instruction where the target has one
// (math/sqrt.hpp), so the software path would otherwise run only in constant evaluation: its
// core, sqrt_unit on [1, 4), is run here on random inputs against the C library's sqrt (the
// instruction; IEEE 754 makes both correctly rounded, so the bits must be equal).
TEMPLATE_TEST_CASE("math: sqrt's software path at run time gives the instruction's bits", "[math]",
                   float, double) {
    using T = TestType;
    using U = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
    const auto same = [](T m) {
        return std::bit_cast<U>(cxform::detail::sqrt_unit(opaque(m))) == std::bit_cast<U>(std::sqrt(m));
    };
    auto rng = cxform_test::make_rng();
    std::uniform_real_distribution<T> d(T(1), T(4));
    int differ = 0;
    for (int i = 0; i < 200000; ++i) differ += same(d(rng)) ? 0 : 1;
    CHECK(differ == 0);
    // Both binade ends and their neighbours.
    for (const T m : {T(1), std::nextafter(T(1), T(2)), std::nextafter(T(2), T(1)), T(2),
                      std::nextafter(T(2), T(4)), std::nextafter(T(4), T(1))})
        CHECK(same(m));
}

TEST_CASE("math: float atan2 is correctly rounded at run time where double rounding fails", "[math]") {
    // MPFR's values for two of CORE-MATH's binary32 hard cases (the accurate path; the double
    // result rounded to float is 0x1.921facp+1 for both), and a subnormal tie by closed form:
    // 3 2^-149 / 2 is the midpoint between 2^-149 and 2^-148 and atan q < q (static_tests/
    // math_special.cpp checks the same in constant expressions; tests/math_mpfr all of them).
    CHECK(cxform::atan2(opaque(0x1.15cadcp+3f), opaque(-0x1.0cd504p+23f)) == 0x1.921faep+1f);
    CHECK(cxform::atan2(opaque(0x1.afb924p+3f), opaque(-0x1.50688ep+23f)) == 0x1.921faap+1f);
    CHECK(cxform::atan2(opaque(0x1.8p-148f), opaque(2.0f)) == 0x1p-149f);
    CHECK(cxform::atan2(opaque(-0x1.8p-148f), opaque(2.0f)) == -0x1p-149f);
}

TEST_CASE("math: double sin, cos, tan are correctly rounded at run time where the fast path cannot decide", "[math]") {
    // static_tests/math_special.cpp holds the same cases in constant expressions; the values are
    // MPFR's (CORE-MATH's hard cases; tests/math_mpfr checks ~2,000 per function against MPFR).
    CHECK(cxform::sin(opaque(0x1.005023d32fee5p+1)) == 0x1.d109ad145c88fp-1);
    CHECK(cxform::sin(opaque(-0x1.005023d32fee5p+1)) == -0x1.d109ad145c88fp-1);
    CHECK(cxform::cos(opaque(0x1.0346a25a58d14p-20)) == 0x1.fffffffffef97p-1);
    CHECK(cxform::tan(opaque(0x1.07ab3a02f73c2p-4)) == 0x1.08089d991cf96p-4);
    CHECK(cxform::sincos(opaque(0x1.005023d32fee5p+1)).sin == 0x1.d109ad145c88fp-1);
    CHECK(cxform::sincos(opaque(0x1.0346a25a58d14p-20)).cos == 0x1.fffffffffef97p-1);
}

TEST_CASE("math: double atan, asin, acos, atan2 are correctly rounded at run time where the fast path cannot decide", "[math]") {
    // static_tests/math_special.cpp holds the same cases in constant expressions; the values are
    // MPFR's (CORE-MATH's hard cases; tests/math_mpfr checks ~2,000 per function against MPFR),
    // the last two exact subnormal midpoints (they round toward zero).
    CHECK(cxform::atan(opaque(0x1.000321dec01a8p-10)) == 0x1.00031c8938d9ep-10);
    CHECK(cxform::atan(opaque(-0x1.002a1bf91d1aep+2)) == -0x1.5372b040512dcp+0);
    CHECK(cxform::asin(opaque(0x1.021e9520a507cp-1)) == 0x1.0e8887427e054p-1);
    CHECK(cxform::acos(opaque(0x1.c15aa293be744p-1)) == 0x1.ffde10d37aca4p-2);
    CHECK(cxform::acos(opaque(-0x1.c15aa293be744p-1)) == 0x1.5223f329d3784p+1);
    CHECK(cxform::acos(opaque(-0x1.fd672cece675dp-41)) == 0x1.921fb54443d03p+0);
    CHECK(cxform::atan2(opaque(-0x1.49343d4e26bb6p+53), opaque(0x1.d786165a1b544p+51)) == -0x1.3a18eab6b8e0dp+0);
    CHECK(cxform::atan2(opaque(0x1.fffffffffffffp-356), opaque(0x1p+667)) == 0x0.fffffffffffffp-1022);
    CHECK(cxform::atan2(opaque(0x0.0000000000003p-1022), opaque(2.0)) == 0x0.0000000000001p-1022);
}

TEST_CASE("math: bit tools at run time agree with the C library exactly", "[math]") {
    auto rng = cxform_test::make_rng(7);
    std::uniform_real_distribution<double> d(-1e6, 1e6);
    for (int i = 0; i < 20000; ++i) {
        const double x = opaque(d(rng)), y = opaque(d(rng) / 1000.0);
        CHECK(cxform::floor(x) == std::floor(x));
        CHECK(cxform::ceil(x) == std::ceil(x));
        CHECK(cxform::trunc(x) == std::trunc(x));
        CHECK(cxform::round(x) == std::round(x));
        CHECK(cxform::fmod(x, y) == std::fmod(x, y));
        CHECK(cxform::remainder(x, y) == std::remainder(x, y));
        int e = 0;
        const double m = std::frexp(x, &e);
        CHECK(cxform::frexp(x).mantissa == m);
        CHECK(cxform::frexp(x).exponent == e);
        CHECK(cxform::ldexp(x, e % 40 - 20) == std::ldexp(x, e % 40 - 20));
    }
    CHECK(cxform::fmod(opaque(1e300), 3.0) == std::fmod(1e300, 3.0));
    CHECK(cxform::remainder(opaque(-1e300), 7.0) == std::remainder(-1e300, 7.0));
}
