// Runtime tests for <cxform/pipeline.hpp>: pipelines of run-time transforms applied to run-time
// vectors give exactly the chained products; compose() agrees up to rounding; inspection works
// on run-time values too.
#include "catch.hpp"
#include "runtime_input.hpp"

#include <cxform/affine.hpp>
#include <cxform/approx.hpp>
#include <cxform/geometry.hpp>
#include <cxform/pipeline.hpp>
#include <cxform/reflection.hpp>
#include <cxform/rotation.hpp>
#include <cxform/scale.hpp>
#include <cxform/shear.hpp>

#include <array>
#include <cmath>
#include <random>

using namespace cxform;
using cxform_test::opaque;

TEST_CASE("pipelines apply their steps in order", "[pipeline]") {
    auto rng = cxform_test::make_rng(11);
    std::uniform_real_distribution<double> ang(-720.0, 720.0), k(0.25, 4.0), x(-10.0, 10.0);
    for (int trial = 0; trial < 2000; ++trial) {
        const auto rz = rotation_z(degrees(opaque(ang(rng))));
        const auto rx = rotation_x(degrees(opaque(ang(rng))));
        const auto sc = scale(opaque(k(rng)), opaque(k(rng)), opaque(k(rng)));
        const auto sh = shear_xz(opaque(x(rng) / 10.0), opaque(x(rng) / 10.0));
        const auto p = pipeline(rz, sc, rx, sh);
        const vec3d v{opaque(x(rng)), opaque(x(rng)), opaque(x(rng))};
        // Bit for bit the chained products: the pipeline adds no arithmetic of its own.
        CHECK(p(v) == v * rz * sc * rx * sh);
        // The folded matrix: same transform up to rounding (associativity).
        const auto m = compose(p);
        STATIC_REQUIRE(decltype(compose(pipeline(rz, sc)))::structure == pattern_from<3, 3>("gg0 gg0 00g"));
        CHECK(within_abs(v * m, p(v), 1e-12 * (1.0 + length(v))));
        // det(R_z S R_x H) = kx ky kz, and handedness is preserved; one reflection flips it.
        const double det = sc(0, 0) * sc(1, 1) * sc(2, 2);
        CHECK(std::abs(determinant(p) - det) <= 1e-12 * det);
        CHECK(preserves_handedness(p));
        CHECK_FALSE(preserves_handedness(then(p, reflection_xy<double>())));
        CHECK(kinds(p) == std::array{transform_kind::rotation, transform_kind::scale,
                                     transform_kind::rotation, transform_kind::shear});
    }
}

TEST_CASE("pipeline of run-time 2D transforms", "[pipeline]") {
    const auto p = pipeline(rotation(degrees(opaque(90.0))), shear_x(opaque(0.5)), scale(opaque(2.0), opaque(4.0)));
    // cxform's rotation is exact at multiples of 90°: (1, 0) -> (0, 1) -> (0.5, 1) -> (1, 4).
    CHECK(p(vec2d{opaque(1.0), opaque(0.0)}) == vec2d{1.0, 4.0});
    CHECK(determinant(p) == 8.0);
    STATIC_REQUIRE(decltype(step_count(p))::value == 3);
}

TEST_CASE("pipelines with affine steps move points, not directions", "[pipeline]") {
    const auto p = pipeline(rotation_z(degrees(opaque(90.0))), translation(opaque(1.0), opaque(2.0), opaque(3.0)),
                            scale(opaque(2.0), opaque(2.0), opaque(2.0)));
    CHECK(p(point3d{opaque(1.0), 0.0, 0.0}) == point3d{2.0, 6.0, 6.0});
    CHECK(p(direction3d{opaque(1.0), 0.0, 0.0}) == direction3d{0.0, 2.0, 0.0});
    CHECK(point3d{opaque(1.0), 0.0, 0.0} * compose(p) == point3d{2.0, 6.0, 6.0});
    CHECK(kinds(p) == std::array{transform_kind::rotation, transform_kind::translation, transform_kind::scale});
}
