// Runtime tests for <cxform/decompose.hpp> and <cxform/orthogonalize.hpp>: random TRS (and
// sheared) affine transforms decompose and recompose within bounds; Gram–Schmidt output is a
// rotation; reflections are refused unless allowed.
#include "catch.hpp"
#include "runtime_input.hpp"
#include "transform_testing.hpp"

#include <cxform/approx.hpp>
#include <cxform/classify.hpp>
#include <cxform/decompose.hpp>
#include <cxform/orthogonalize.hpp>

#include <cmath>
#include <cstdio>
#include <random>

using namespace cxform;
using cxform_test::opaque;

TEST_CASE("decompose: TRS and sheared affine transforms round-trip", "[decompose]") {
    auto rng = cxform_test::make_rng(51);
    std::uniform_real_distribution<double> sc(-3, 3), tr(-100, 100), shd(-0.5, 0.5);
    long double worst = 0;
    for (int i = 0; i < 10000; ++i) {
        const auto qv = cxform_test::random_unit<double, 4>(rng);
        const quatd q{qv[0], qv[1], qv[2], qv[3]};
        const vec3d s{std::exp(opaque(sc(rng))), std::exp(opaque(sc(rng))), std::exp(opaque(sc(rng)))};
        const vec3d t{opaque(tr(rng)), opaque(tr(rng)), opaque(tr(rng))};
        const trs<double> x{t, q, s};
        const auto a = to_affine(x);
        const auto d = decompose(a);
        REQUIRE(same_rotation(d.rotation, q, 1e-13));
        for (std::size_t k = 0; k < 3; ++k) REQUIRE(std::fabs(d.scale[k] / s[k] - 1) <= 1e-14);
        REQUIRE(d.translation == t);
        const double rel = 1e-15 * std::fmax(std::fmax(s[0], s[1]), s[2]);
        REQUIRE(within_abs(to_affine(d).linear, a.linear, 8 * rel));
        worst = std::fmax(worst, cxform_test::max_error_eps(dense(to_affine(d) * inverse(x)), [] {
                              mat<long double, 4, 4> id{};
                              for (std::size_t k = 0; k < 4; ++k) id[k][k] = 1;
                              return id;
                          }()) / static_cast<long double>(std::fmax(s[0], s[1]) / std::fmin(s[0], s[1])));
        const trs_shear<double> xs{t, q, s, opaque(shd(rng)), opaque(shd(rng)), opaque(shd(rng))};
        const auto as = to_affine(xs);
        const auto ds = decompose_shear(as);
        REQUIRE(within_abs(to_affine(ds).linear, as.linear, 32 * rel));
        REQUIRE(std::fabs(ds.xy - xs.xy) <= 1e-12);
        // A reflection: refused, or folded into the z scale.
        const auto m = affine3d{as.linear * mat3d{{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}, t};
        REQUIRE(!try_decompose_shear(m).has_value());
        const auto dm = try_decompose_shear(m, reflections::allow);
        REQUIRE(dm.has_value());
        REQUIRE(dm->scale[2] < 0);
        REQUIRE(within_abs(to_affine(*dm).linear, m.linear, 32 * rel));
    }
    std::printf("measured: to_affine(decompose(a)) * inverse(trs) vs I: %.2Lf eps per unit scale ratio\n", worst);
}

TEST_CASE("Gram-Schmidt and the iterative form give rotations near the input", "[decompose]") {
    auto rng = cxform_test::make_rng(52);
    std::uniform_real_distribution<double> noise(-1e-6, 1e-6);
    for (int i = 0; i < 5000; ++i) {
        const auto qv = cxform_test::random_unit<double, 4>(rng);
        const auto r = to_matrix(quatd{qv[0], qv[1], qv[2], qv[3]});
        mat3d m = r;
        for (auto& row : m.rows)
            for (auto& e : row) e += opaque(noise(rng));
        const auto g = gram_schmidt(m), it = orthogonalize_iterative(m);
        REQUIRE(is_rotation(g));
        REQUIRE(is_rotation(it));
        REQUIRE(within_abs(g, r, 1e-5));
        REQUIRE(within_abs(it, r, 1e-5));
    }
    CHECK(cxform_test::violates_precondition([] { (void)gram_schmidt(mat3d{{{opaque(1.0), 2, 3}, {2, 4, 6}, {0, 0, 1}}}); }));
}
