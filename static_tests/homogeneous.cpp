// static_assert suite for <cxform/homogeneous.hpp>: 4×4 embedding (book §6.4), points vs
// directions.
#include <cxform/affine.hpp>
#include <cxform/homogeneous.hpp>
#include <cxform/rotation.hpp>
#include <cxform/scale.hpp>

namespace {
using namespace cxform;
using namespace cxform::literals;

static_assert(to_homogeneous(rotation_z(90_deg)) ==
              mat4d{{{0, 1, 0, 0}, {-1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}});
static_assert(to_homogeneous(scale(2.0, 3.0)) == mat3d{{{2, 0, 0}, {0, 3, 0}, {0, 0, 1}}});
constexpr affine3d a = translation(1.0, 2.0, 3.0) * rotation_z(90_deg);
static_assert(to_homogeneous(a) == mat4d{{{0, 1, 0, 0}, {-1, 0, 0, 0}, {0, 0, 1, 0}, {-2, 1, 3, 1}}});
static_assert(homogeneous_point(vec3d{1, 2, 3}) == vec4d{1, 2, 3, 1});
static_assert(homogeneous_direction(vec3d{1, 2, 3}) == vec4d{1, 2, 3, 0});
// A point moves with the translation, a direction does not.
static_assert(transform_point(vec3d{1, 0, 0}, to_homogeneous(a)) == transform_point(vec3d{1, 0, 0}, a));
static_assert(transform_point(vec3d{1, 0, 0}, to_homogeneous(a)) == vec3d{-2, 2, 3});
static_assert(transform_direction(vec3d{1, 0, 0}, to_homogeneous(a)) == vec3d{0, 1, 0});
static_assert(homogeneous_point(vec3d{1, 0, 0}) * to_homogeneous(a) == vec4d{-2, 2, 3, 1});
// Division by w.
static_assert(from_homogeneous(vec4d{2, 4, 6, 2}) == vec3d{1, 2, 3});
static_assert(from_homogeneous(vec4d{2, 4, 6, 1}) == vec3d{2, 4, 6});
static_assert(!try_from_homogeneous(vec4d{1, 2, 3, 0}).has_value());
static_assert(try_from_homogeneous(vec4d{1, 2, 3, -1}) == vec3d{-1, -2, -3});
// Composition of embeddings is the embedding of the composition.
static_assert(to_homogeneous(rotation_x(30_deg)) * to_homogeneous(rotation_y(45_deg)) ==
              to_homogeneous(rotation_x(30_deg) * rotation_y(45_deg)));
}  // namespace
