// static_assert suite for <cxform/view.hpp>: look-at, left- and right-handed.
#include <cxform/affine.hpp>
#include <cxform/approx.hpp>
#include <cxform/classify.hpp>
#include <cxform/homogeneous.hpp>
#include <cxform/perspective.hpp>
#include <cxform/view.hpp>

namespace {
using namespace cxform;
using namespace cxform::literals;

constexpr vec3d eye{1, 2, 3}, target{1, 2, 10}, up{0, 1, 0};
// Looking along world +z from (1, 2, 3): left-handed camera space is world shifted (exact).
static_assert(look_at_lh(eye, target, up) == affine3d{identity<double, 3>(), {-1, -2, -3}});
// Right-handed: camera −z is forward, so x and z flip.
static_assert(look_at_rh(eye, target, up) ==
              affine3d{mat3d{{{-1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}, {1, -2, 3}});
static_assert(transform_point(target, look_at_lh(eye, target, up)) == vec3d{0, 0, 7});
static_assert(transform_point(target, look_at_rh(eye, target, up)) == vec3d{0, 0, -7});
static_assert(transform_point(eye, look_at_rh(eye, target, up)) == vec3d{0, 0, 0});
// An up hint that is not perpendicular and not unit works; the frame is orthonormal.
constexpr auto v = look_at_rh(vec3d{3, 4, 5}, vec3d{0, 0, 0}, vec3d{0, 0, 2});
static_assert(is_rigid(v) && !flips_handedness(v.linear));
static_assert(within_abs(transform_point(vec3d{0, 0, 0}, v), vec3d{0, 0, -length(vec3d{3, 4, 5})}, 4e-15));
// camera_to_world and world_to_camera are inverses.
constexpr auto fr = look_at_frame(vec3d{3, 4, 5}, vec3d{0, 0, 0}, vec3d{0, 0, 2}, handedness::left);
static_assert(within_abs(dense(camera_to_world(fr, handedness::left) * world_to_camera(fr, handedness::left)),
                         identity<double, 4>(), 8e-15));
// World to clip: the target lands on the centre of the screen, at depth inside [0, 1].
constexpr auto clip = look_at(vec3d{3, 4, 5}, vec3d{0, 0, 0}, vec3d{0, 0, 1}, direct3d) *
                      perspective(60_deg, 1.5, 1.0, 100.0, direct3d);
static_assert(within_abs(transform_point(vec3d{0, 0, 0}, clip)[0], 0.0, 1e-15));
static_assert(transform_point(vec3d{0, 0, 0}, clip)[2] > 0.0 && transform_point(vec3d{0, 0, 0}, clip)[2] < 1.0);
// Degenerate cameras.
static_assert(!try_look_at(eye, eye, up, handedness::left).has_value());
static_assert(!try_look_at(eye, target, vec3d{0, 0, 1}, handedness::right).has_value());  // up ∥ forward
static_assert(!try_look_at(eye, target, vec3d{0, 0, 0}, handedness::right).has_value());
static_assert(try_look_at(eye, target, up, handedness::left) == look_at_lh(eye, target, up));
}  // namespace
