// Runtime tests for <cxform/scale.hpp>: the static suite's properties on inputs the compiler
// cannot fold, over thousands of random axes, against a long-double evaluation of the book's
// closed form S(n, k) = I + (k − 1) n nᵀ.
#include "catch.hpp"
#include "runtime_input.hpp"
#include "transform_testing.hpp"

#include <cxform/approx.hpp>
#include <cxform/classify.hpp>
#include <cxform/scale.hpp>

#include <cmath>
#include <limits>
#include <random>

using namespace cxform;
using cxform_test::dies;
using cxform_test::violates_precondition;
using cxform_test::max_error_eps;
using cxform_test::opaque;
using cxform_test::random_unit;
using cxform_test::reference_scale;

namespace {
template <class T, std::size_t N>
void check_scale_family(std::mt19937_64& rng, int trials) {
    std::uniform_real_distribution<double> kd(-4.0, 4.0);
    const T eps = std::numeric_limits<T>::epsilon();
    long double worst = 0;
    for (int trial = 0; trial < trials; ++trial) {
        const auto n = random_unit<T, N>(rng);
        const T k = opaque(static_cast<T>(kd(rng)));
        const auto s = scale(n, k);
        // Error analysis (scale.hpp): ≤ (|k| + 1) · 2 ε per entry.
        const long double err = max_error_eps(s, reference_scale(n, k));
        worst = std::fmax(worst, err / (std::fabs(static_cast<long double>(k)) + 1));
        REQUIRE(err <= 2 * (std::fabs(static_cast<long double>(k)) + 1));
        CHECK(within_abs(n * s, k * n, 8 * eps * (std::abs(k) + 1)));
        CHECK(within_abs(determinant(s), k, 16 * eps * (std::abs(k) + 1)));
        CHECK(transpose(s) == s);

    }
    INFO("worst S(n, k) error / (|k| + 1): " << static_cast<double>(worst) << " eps");
    CHECK(worst <= 2);
}
}  // namespace

TEST_CASE("S(n, k) over random axes and factors against the long-double closed form",
          "[scale]") {
    auto rng = cxform_test::make_rng();
    check_scale_family<double, 3>(rng, 3000);
    check_scale_family<double, 2>(rng, 2000);
    check_scale_family<float, 3>(rng, 3000);
    check_scale_family<float, 2>(rng, 2000);
#if CXFORM_LONG_DOUBLE_MATH
    check_scale_family<long double, 3>(rng, 500);
#endif
}

TEST_CASE("cardinal and uniform scale, exact cardinal axes, try_scale at run time", "[scale]") {
    const double a = opaque(2.5), b = opaque(-0.75), c = opaque(4.0);
    CHECK(scale(a, b, c) == mat3d{{{2.5, 0, 0}, {0, -0.75, 0}, {0, 0, 4}}});
    CHECK(scale(a, b) == mat2d{{{2.5, 0}, {0, -0.75}}});
    CHECK(uniform_scale<3>(a) == scale(a, a, a));
    CHECK(scale(vec3d{opaque(0.0), opaque(1.0), 0.0}, a) == scale(1.0, a, 1.0));
    CHECK(scale(vec2d{opaque(-1.0), 0.0}, b) == scale(b, 1.0));
    CHECK(scale(vec3d{0.0, 0.0, opaque(1.0)}, opaque(1e-20)) == scale(1.0, 1.0, 1e-20));
    CHECK(inverse(scale(opaque(2.0), 4.0, 0.5)) == scale(0.5, 0.25, 2.0));
    const double inf = std::numeric_limits<double>::infinity();
    CHECK_FALSE(try_scale(vec3d{opaque(0.0), 0.0, 0.0}, 2.0).has_value());
    CHECK_FALSE(try_scale(vec2d{opaque(inf), 0.0}, 2.0).has_value());
    const auto s = try_scale(vec3d{opaque(0.0), opaque(0.0), opaque(-7.0)}, 3.0);
    REQUIRE(s.has_value());
    CHECK(*s == scale(1.0, 1.0, 3.0));
}

TEST_CASE("every normalize()d axis passes the unit-length precondition", "[scale]") {
    auto rng = cxform_test::make_rng(42);
    std::uniform_real_distribution<double> d(-1e3, 1e3);
    long double worst = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const vec3f vf{opaque(float(d(rng))), float(d(rng)), float(d(rng))};
        const vec3d vd{opaque(d(rng)), d(rng), d(rng)};
        const auto nf = try_normalize(vf);
        const auto nd = try_normalize(vd);
        if (!nf || !nd) continue;
        worst = std::fmax(worst, std::fabs(static_cast<long double>(dot(*nd, *nd)) - 1.0L) /
                                     std::numeric_limits<double>::epsilon());
        worst = std::fmax(worst, std::fabs(static_cast<long double>(dot(*nf, *nf)) - 1.0L) /
                                     std::numeric_limits<float>::epsilon());
        REQUIRE(is_unit_length(*nf));
        REQUIRE(is_unit_length(*nd));
    }
    INFO("worst | |n|^2 - 1 | after normalize: " << static_cast<double>(worst) << " eps");
    CHECK(worst <= 3);
}

TEST_CASE("a non-unit axis is a checked precondition at run time", "[scale]") {
    // The test build has checks on and the default handler (__builtin_trap): the violation must
    // kill the process. Run each in a child process.
    const vec3d bad{opaque(1.0), opaque(1.0), 0.0};
    CHECK(violates_precondition([&] { (void)opaque(scale(bad, 2.0)[0][0]); }));
    CHECK_FALSE(dies([&] { (void)opaque(scale(vec3d{opaque(0.6), 0.0, 0.8}, 2.0)[0][0]); }));
}
