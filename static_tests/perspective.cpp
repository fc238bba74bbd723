// static_assert suite for <cxform/perspective.hpp>: perspective and orthographic view volumes
// (book §6.5, §10.3.2), every convention, exact cases.
#include <limits>

#include <cxform/approx.hpp>
#include <cxform/homogeneous.hpp>
#include <cxform/perspective.hpp>

namespace {
using namespace cxform;
using namespace cxform::literals;

// Depth of a camera-space point at distance d in front, after the divide.
template <class T>
constexpr T ndc_depth(const mat<T, 4, 4>& m, T d, const clip_convention& c) {
    const T z = c.hand == handedness::left ? d : -d;
    return transform_point(vec<T, 3>{T(0), T(0), z}, m)[2];
}
template <class T>
constexpr bool depth_ends(const clip_convention& c, T near_want, T far_want) {
    const auto m = perspective(degrees(T(90)), T(2), T(1), T(3), c);
    return ndc_depth(m, T(1), c) == near_want && ndc_depth(m, T(3), c) == far_want;
}
// With n = 1, f = 3 every depth coefficient is a dyadic fraction: the ends come out exact.
static_assert(depth_ends<double>(opengl, -1.0, 1.0));
static_assert(depth_ends<double>(direct3d, 0.0, 1.0));
static_assert(depth_ends<double>(vulkan, 0.0, 1.0));
static_assert(depth_ends<double>(reversed(vulkan), 1.0, 0.0));
static_assert(depth_ends<double>(reversed(direct3d), 1.0, 0.0));
static_assert(depth_ends<double>(reversed(opengl), 1.0, -1.0));
static_assert(depth_ends<float>(opengl, -1.0f, 1.0f) && depth_ends<long double>(direct3d, 0.0L, 1.0L));

// The D3D matrix (XMMatrixPerspectiveFovLH) and the OpenGL one (gluPerspective, transposed).
static_assert(perspective(90_deg, 2.0, 1.0, 4.0, direct3d) ==
              mat4d{{{0.5, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 4.0 / 3.0, 1}, {0, 0, -4.0 / 3.0, 0}}});
static_assert(perspective(90_deg, 2.0, 1.0, 4.0, opengl) ==
              mat4d{{{0.5, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, -5.0 / 3.0, -1}, {0, 0, -8.0 / 3.0, 0}}});
// 60° vertical fov: zoom cot 30° = √3 within an ulp.
static_assert(within_ulps(perspective(60_deg, 1.0, 0.1, 100.0)[1][1], 1.7320508075688772, 1));

// The far plane at infinity: the limit of perspective.
static_assert(perspective_infinite(90_deg, 1.0, 0.5, direct3d) ==
              mat4d{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 1}, {0, 0, -0.5, 0}}});
static_assert(perspective_infinite(90_deg, 1.0, 0.5, reversed(direct3d)) ==
              mat4d{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 0, 1}, {0, 0, 0.5, 0}}});
static_assert(ndc_depth(perspective_infinite(90_deg, 1.0, 0.5, reversed(vulkan)), 0.5, reversed(vulkan)) == 1.0);
static_assert(ndc_depth(perspective_infinite(90_deg, 1.0, 0.5, opengl), 0.5, opengl) == -1.0);

// A symmetric frustum is the fov form; an off-centre one shifts x.
static_assert(frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 4.0, direct3d) == perspective(90_deg, 1.0, 1.0, 4.0, direct3d));
static_assert(transform_point(vec3d{2, 0, -1}, frustum(0.0, 2.0, -1.0, 1.0, 1.0, 4.0, opengl))[0] == 1.0);
static_assert(transform_point(vec3d{0, 0, 1}, frustum(0.0, 2.0, -1.0, 1.0, 1.0, 4.0, direct3d))[0] == -1.0);

// Orthographic view volume: the box's corners go to the canonical volume's.
static_assert(transform_point(vec3d{-2, -1, -1}, orthographic_clip(-2.0, 2.0, -1.0, 1.0, 1.0, 5.0, opengl)) == vec3d{-1, -1, -1});
static_assert(transform_point(vec3d{2, 1, -5}, orthographic_clip(-2.0, 2.0, -1.0, 1.0, 1.0, 5.0, opengl)) == vec3d{1, 1, 1});
static_assert(transform_point(vec3d{2, 1, 5}, orthographic_clip(-2.0, 2.0, -1.0, 1.0, 1.0, 5.0, direct3d)) == vec3d{1, 1, 1});
static_assert(transform_point(vec3d{2, 1, 1}, orthographic_clip(-2.0, 2.0, -1.0, 1.0, 1.0, 5.0, reversed(direct3d))) == vec3d{1, 1, 1});
static_assert(transform_point(vec3d{0, 0, 0}, orthographic_clip(-2.0, 2.0, -1.0, 1.0, -1.0, 1.0, vulkan))[2] == 0.5);

// Invalid view volumes: try_ forms say no.
static_assert(!try_perspective(90_deg, 1.0, 0.0, 10.0).has_value());    // near = 0
static_assert(!try_perspective(90_deg, 1.0, -1.0, 10.0).has_value());   // near < 0
static_assert(!try_perspective(90_deg, 1.0, 1.0, 1.0).has_value());     // near = far
static_assert(!try_perspective(90_deg, 0.0, 1.0, 10.0).has_value());    // aspect 0
static_assert(!try_perspective(180_deg, 1.0, 1.0, 10.0).has_value());   // fov 180°
static_assert(!try_perspective(0_deg, 1.0, 1.0, 10.0).has_value());
static_assert(!try_perspective(90_deg, std::numeric_limits<double>::quiet_NaN(), 1.0, 10.0).has_value());
static_assert(!try_perspective_infinite(90_deg, 1.0, 0.0).has_value());
static_assert(try_perspective(90_deg, 1.0, 1.0, 4.0, direct3d) == perspective(90_deg, 1.0, 1.0, 4.0, direct3d));
}  // namespace
