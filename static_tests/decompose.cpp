// static_assert suite for <cxform/decompose.hpp>: affine -> translation, rotation, scale, shear.
#include <cxform/affine.hpp>
#include <cxform/approx.hpp>
#include <cxform/decompose.hpp>
#include <cxform/rotation.hpp>
#include <cxform/scale.hpp>
#include <cxform/shear.hpp>

namespace {
using namespace cxform;
using namespace cxform::literals;

// scale, then rotate, then translate: recovered exactly for a quarter turn.
constexpr affine3d a = scale(2.0, 3.0, 4.0) * (rotation_z(90_deg) * translation(1.0, 2.0, 3.0));
constexpr auto d = decompose(a);
static_assert(d.translation == vec3d{1, 2, 3} && d.scale == vec3d{2, 3, 4});
static_assert(d.rotation == to_quat(vec3d{0, 0, 1}, 90_deg));
static_assert(to_affine(d) == a);
// General rotation and scale: the round trip within a few ε.
constexpr vec3d n{2.0 / 3.0, -1.0 / 3.0, 2.0 / 3.0};
constexpr affine3d g = scale(0.5, 7.0, 1.25) * (rotation(n, 100_deg) * translation(-4.0, 0.5, 9.0));
static_assert(within_abs(dense(to_affine(decompose(g))), dense(g), 1e-14));
static_assert(within_abs(decompose(g).scale, vec3d{0.5, 7.0, 1.25}, 1e-14));
static_assert(same_rotation(decompose(g).rotation, to_quat(n, 100_deg)));
// Shear: decompose_shear recovers it, decompose drops it.
constexpr affine3d sh = shear_yz(0.25, 0.5) * (scale(2.0, 3.0, 4.0) * to_affine(rotation(n, 30_deg)));
static_assert(within_abs(dense(to_affine(decompose_shear(sh))), dense(sh), 1e-14));
// A reflection: an error unless allowed, then a negative z scale.
constexpr affine3d mirror = to_affine(scale(1.0, 1.0, -2.0));
static_assert(!try_decompose(mirror).has_value());
static_assert(try_decompose(mirror, reflections::allow)->scale == vec3d{1, 1, -2});
static_assert(to_affine(*try_decompose(mirror, reflections::allow)) == mirror);
// Singular.
static_assert(!try_decompose(to_affine(scale(1.0, 0.0, 1.0))).has_value());
// The inverse of a TRS composition.
constexpr trs<double> t{{1, 2, 3}, to_quat(n, 40_deg), {2, 4, 0.5}};
static_assert(within_abs(dense(to_affine(t) * inverse(t)), identity<double, 4>(), 4e-15));
}  // namespace
