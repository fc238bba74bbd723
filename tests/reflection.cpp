// Runtime tests for <cxform/reflection.hpp>: S(n, −1) over thousands of random normals against
// a long-double evaluation of the book's closed form I − 2 n nᵀ; cardinal reflections; untrusted
// and non-unit normals.
#include "catch.hpp"
#include "runtime_input.hpp"
#include "transform_testing.hpp"

#include <cxform/approx.hpp>
#include <cxform/classify.hpp>
#include <cxform/reflection.hpp>

#include <cmath>
#include <limits>
#include <random>

using namespace cxform;
using cxform_test::violates_precondition;
using cxform_test::max_error_eps;
using cxform_test::opaque;
using cxform_test::random_unit;
using cxform_test::reference_scale;

namespace {
template <class T, std::size_t N>
void check_reflections(std::mt19937_64& rng, int trials) {
    const T eps = std::numeric_limits<T>::epsilon();
    for (int trial = 0; trial < trials; ++trial) {
        const auto n = random_unit<T, N>(rng);
        const auto r = reflection(n);
        // Error analysis (reflection.hpp): ≤ 4 ε per entry.
        REQUIRE(max_error_eps(r, reference_scale(n, T(-1))) <= 4);
        CHECK(within_abs(r * r, identity<T, N>(), 16 * eps));  // involutive
        CHECK(within_abs(determinant(r), T(-1), 16 * eps));
        CHECK(is_orthogonal(r));
        CHECK(flips_handedness(r));
        CHECK_FALSE(is_rotation(r));
        CHECK(within_abs(n * r, -n, 8 * eps));
    }
}
}  // namespace

TEST_CASE("S(n, -1) over random normals against the long-double closed form", "[reflection]") {
    auto rng = cxform_test::make_rng(22);
    check_reflections<double, 3>(rng, 3000);
    check_reflections<double, 2>(rng, 2000);
    check_reflections<float, 3>(rng, 3000);
    check_reflections<float, 2>(rng, 2000);
}

TEST_CASE("cardinal reflections and bad normals at run time", "[reflection]") {
    CHECK(reflection(vec3d{0.0, opaque(1.0), 0.0}) == reflection_xz());
    CHECK(reflection(vec3d{0.0, 0.0, opaque(-1.0)}) == reflection_xy());
    CHECK(reflection(vec3d{opaque(1.0), 0.0, 0.0}) == reflection_yz());
    CHECK(reflection(vec2d{opaque(1.0), 0.0}) == reflection_y());
    CHECK(reflection(vec2d{0.0, opaque(1.0)}) == reflection_x());
    CHECK(is_rotation(reflection_xy() * reflection_yz()));
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    // Tiny but non-zero (|v|² underflows): scaled by a power of two first, so it normalises.
    const auto tiny = try_reflection(vec3d{opaque(1e-320), 0.0, 0.0});
    REQUIRE(tiny.has_value());
    CHECK(*tiny == reflection_yz());
    CHECK_FALSE(try_reflection(vec2d{opaque(-inf), opaque(nan)}).has_value());
    const auto r = try_reflection(vec3d{opaque(3.0), 0.0, opaque(4.0)});
    REQUIRE(r.has_value());
    CHECK(within_abs(*r, reflection(vec3d{0.6, 0.0, 0.8}), 2e-16));
    CHECK(violates_precondition([] { (void)opaque(reflection(vec2f{opaque(0.5f), 0.5f})[0][0]); }));
}
