// Runtime tests for <cxform/perspective.hpp>, <cxform/view.hpp> and <cxform/homogeneous.hpp>:
// random view volumes map their near and far planes and their side planes onto the clip
// volume's in every convention; look-at frames are orthonormal and put the target on the view
// axis; degenerate inputs are checked preconditions.
#include "catch.hpp"
#include "runtime_input.hpp"
#include "transform_testing.hpp"

#include <cxform/approx.hpp>
#include <cxform/classify.hpp>
#include <cxform/homogeneous.hpp>
#include <cxform/perspective.hpp>
#include <cxform/view.hpp>

#include <cmath>
#include <limits>
#include <random>

using namespace cxform;
using cxform_test::opaque;

namespace {
template <class T>
void check_convention(const clip_convention& c) {
    auto rng = cxform_test::make_rng(41);
    std::uniform_real_distribution<double> fovd(5, 170), asp(0.2, 5), nd(1e-3, 10), fd(1.5, 1e4);
    const T eps = std::numeric_limits<T>::epsilon();
    const T zn = c.reversed_z ? T(1) : (c.depth == depth_range::zero_to_one ? T(0) : T(-1));
    const T zf = c.reversed_z ? (c.depth == depth_range::zero_to_one ? T(0) : T(-1)) : T(1);
    const T s = c.hand == handedness::left ? T(1) : T(-1);
    for (int i = 0; i < 2000; ++i) {
        const T fov = opaque(static_cast<T>(fovd(rng))), aspect = opaque(static_cast<T>(asp(rng))),
                n = opaque(static_cast<T>(nd(rng))), f = n * opaque(static_cast<T>(fd(rng)));
        const auto m = perspective(degrees(fov), aspect, n, f, c);
        // The corners of the near and far rectangles go to (±1, ±1, near/far depth).
        const T ty = std::tan(static_cast<T>(fov * 3.14159265358979323846L / 360)), tx = ty * aspect;
        for (const T d : {n, f}) {
            const auto p = transform_point(vec<T, 3>{tx * d, -ty * d, s * d}, m);
            REQUIRE(std::fabs(p[0] - 1) <= 8 * eps);
            REQUIRE(std::fabs(p[1] + 1) <= 8 * eps);
            REQUIRE(std::fabs(p[2] - (d == n ? zn : zf)) <= 16 * eps * (f / (f - n)));
        }
        const auto inf = perspective_infinite(degrees(fov), aspect, n, c);
        REQUIRE(std::fabs(transform_point(vec<T, 3>{0, 0, s * n}, inf)[2] - zn) <= 8 * eps);
        // Orthographic: the box's corners.
        const T l = -tx, r = tx * 2, b = -ty, t = ty;
        const auto o = orthographic_clip(l, r, b, t, n, f, c);
        const auto lo = transform_point(vec<T, 3>{l, b, s * n}, o), hi = transform_point(vec<T, 3>{r, t, s * f}, o);
        REQUIRE(within_abs(lo, vec<T, 3>{-1, -1, zn}, 16 * eps));
        REQUIRE(within_abs(hi, vec<T, 3>{1, 1, zf}, 16 * eps));
    }
}
}  // namespace

TEST_CASE("perspective and orthographic clip matrices in every convention", "[perspective]") {
    for (const auto c : {opengl, direct3d, vulkan, reversed(opengl), reversed(direct3d), reversed(vulkan)}) {
        check_convention<double>(c);
        check_convention<float>(c);
    }
}

TEST_CASE("look-at: orthonormal, eye to the origin, target on the view axis", "[perspective]") {
    auto rng = cxform_test::make_rng(43);
    std::uniform_real_distribution<double> u(-100, 100);
    for (int i = 0; i < 5000; ++i) {
        const vec3d eye{opaque(u(rng)), opaque(u(rng)), opaque(u(rng))}, target{opaque(u(rng)), opaque(u(rng)), opaque(u(rng))};
        const vec3d up = cxform_test::random_unit<double, 3>(rng);
        for (const auto h : {handedness::left, handedness::right}) {
            const auto v = try_look_at(eye, target, up, h);
            if (!v) continue;  // up ∥ forward: rare
            REQUIRE(is_rigid(*v));
            REQUIRE(!flips_handedness(v->linear));
            REQUIRE(within_abs(transform_point(eye, *v), vec3d{0, 0, 0}, 1e-13));
            const auto t = transform_point(target, *v);
            const double dist = length(target - eye);
            REQUIRE(within_abs(t, vec3d{0, 0, h == handedness::left ? dist : -dist}, 1e-12));
            // The up hint stays in the upper half of the image plane.
            REQUIRE(transform_direction(up, *v)[1] >= -1e-12);
        }
    }
}

TEST_CASE("bad view volumes and cameras: checked preconditions", "[perspective]") {
    using namespace cxform::literals;
    CHECK(cxform_test::violates_precondition([] { (void)perspective(60_deg, 1.0, opaque(0.0), 10.0); }));
    CHECK(cxform_test::violates_precondition([] { (void)perspective(60_deg, opaque(0.0), 1.0, 10.0); }));
    CHECK(cxform_test::violates_precondition([] { (void)perspective(60_deg, 1.0, 1.0, opaque(1.0)); }));
    CHECK(cxform_test::violates_precondition([] {
        (void)look_at_rh(vec3d{opaque(1.0), 2, 3}, vec3d{1, 2, 3}, vec3d{0, 1, 0});
    }));
    CHECK(cxform_test::violates_precondition([] {
        (void)look_at_lh(vec3d{0, 0, 0}, vec3d{0, opaque(3.0), 0}, vec3d{0, 1, 0});
    }));
    CHECK(!try_perspective(60_deg, 1.0, opaque(-1.0), 10.0).has_value());
    CHECK(!try_from_homogeneous(vec4d{1, 2, 3, opaque(0.0)}).has_value());
}
