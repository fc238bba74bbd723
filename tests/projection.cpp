// Runtime tests for <cxform/projection.hpp>: P(n) = S(n, 0) over thousands of random normals
// against a long-double evaluation of the book's closed form I − n nᵀ; cardinal projections;
// untrusted and non-unit normals.
#include "catch.hpp"
#include "runtime_input.hpp"
#include "transform_testing.hpp"

#include <cxform/approx.hpp>
#include <cxform/classify.hpp>
#include <cxform/projection.hpp>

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
void check_projections(std::mt19937_64& rng, int trials) {
    const T eps = std::numeric_limits<T>::epsilon();
    for (int trial = 0; trial < trials; ++trial) {
        const auto n = random_unit<T, N>(rng);
        const auto p = projection(n);
        // Error analysis (projection.hpp): ≤ 2 ε per entry.
        REQUIRE(max_error_eps(p, reference_scale(n, T(0))) <= 2);
        CHECK(within_abs(p * p, p, 8 * eps));             // idempotent
        CHECK(within_abs(determinant(p), T(0), 8 * eps));  // singular
        CHECK(within_abs(n * p, zero_vec<T, N>(), 4 * eps));
        CHECK(transpose(p) == p);
    }
}
}  // namespace

TEST_CASE("P(n) over random normals against the long-double closed form", "[projection]") {
    auto rng = cxform_test::make_rng(21);
    check_projections<double, 3>(rng, 3000);
    check_projections<double, 2>(rng, 2000);
    check_projections<float, 3>(rng, 3000);
    check_projections<float, 2>(rng, 2000);
}

TEST_CASE("cardinal projections and bad normals at run time", "[projection]") {
    CHECK(projection(vec3d{0.0, 0.0, opaque(1.0)}) == projection_xy());
    CHECK(projection(vec3d{opaque(1.0), 0.0, 0.0}) == projection_yz());
    CHECK(projection(vec3d{0.0, opaque(1.0), 0.0}) == projection_xz());
    CHECK(projection(vec2d{0.0, opaque(-1.0)}) == projection_x());
    CHECK(projection(vec2d{opaque(1.0), 0.0}) == projection_y());
    CHECK(vec3d{opaque(1.0), 2.0, 3.0} * projection_xz() == vec3d{1.0, 0.0, 3.0});
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_FALSE(try_projection(vec3d{opaque(nan), 1.0, 0.0}).has_value());
    CHECK_FALSE(try_projection(vec3d{opaque(0.0), 0.0, 0.0}).has_value());
    const auto ok = try_projection(vec3d{opaque(0.0), 0.0, opaque(-3.0)});
    REQUIRE(ok.has_value());
    CHECK(*ok == projection_xy());
    // Huge but finite: scaled by a power of two first, so it normalises; never a trap.
    const auto h = try_projection(vec3d{opaque(1e300), 0.0, 0.0});
    REQUIRE(h.has_value());
    CHECK(*h == projection_yz());
    CHECK(violates_precondition([] { (void)opaque(projection(vec3d{opaque(1.0), opaque(1.0), 0.0})[0][0]); }));
}
