// static_assert suite for <cxform/reflection.hpp>: reflection (book §5.4).
#include <type_traits>
#include <cxform/approx.hpp>
#include <cxform/classify.hpp>
#include <cxform/reflection.hpp>

namespace {
using namespace cxform;

// The cardinal reflections.
static_assert(reflection_x() == mat2d{{{1, 0}, {0, -1}}});
static_assert(reflection_y<float>() == mat2f{{{-1, 0}, {0, 1}}});
static_assert(reflection_xy() == mat3d{{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}});
static_assert(reflection_xz() == mat3d{{{1, 0, 0}, {0, -1, 0}, {0, 0, 1}}});
static_assert(reflection_yz() == mat3d{{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}});
static_assert(decltype(reflection_yz())::stored_count == 1);
static_assert(vec3d{1, 2, 3} * reflection_xz() == vec3d{1, -2, 3});
static_assert(reflection_xy<int>() * reflection_xy<int>() == identity<int, 3>());
static_assert(determinant(reflection_yz()) == -1.0 && flips_handedness(reflection_yz()));
static_assert(is_orthogonal(reflection_x()) && !is_rotation(reflection_x()));

// S(n, −1) for cardinal normals equals the cardinal reflections, bit for bit.
static_assert(reflection(vec3d{0, 0, 1}) == reflection_xy());
static_assert(reflection(vec3d{0, 1, 0}) == reflection_xz());
static_assert(reflection(vec3d{-1, 0, 0}) == reflection_yz());
static_assert(reflection(vec2d{0, 1}) == reflection_x());
static_assert(reflection(vec2d{1, 0}) == reflection_y());

// Involutive, orthogonal, det −1, n ↦ −n, plane vectors unchanged.
constexpr vec3d n{-2.0 / 3.0, 1.0 / 3.0, 2.0 / 3.0};
constexpr auto r = reflection(n);
static_assert(within_abs(r * r, identity<double, 3>(), 8e-16));
static_assert(within_abs(determinant(r), -1.0, 4e-15));
static_assert(is_orthogonal(r) && flips_handedness(r) && !is_rotation(r));
static_assert(within_abs(n * r, -n, 4e-16));
static_assert(within_abs(vec3d{1, 2, 0} * r, vec3d{1, 2, 0}, 8e-16));
static_assert(within_abs(inverse(r), r, 8e-16));
constexpr auto r2 = reflection(vec2d{0.6, -0.8});
static_assert(within_abs(r2 * r2, identity<double, 2>(), 4e-16));
static_assert(within_abs(determinant(r2), -1.0, 2e-15));
// Two reflections make a rotation (about the line where the planes meet).
static_assert(is_rotation(reflection_xy() * reflection_yz()));

static_assert(try_reflection(vec2d{0, 0.5}).value() == reflection_x());
static_assert(!try_reflection(vec3d{0, 0, 0}));
static_assert(!try_reflection(vec3d{std::numeric_limits<double>::quiet_NaN(), 0, 1}));
}  // namespace

// The type aliases name what the cardinal reflections return (as rotation_z_mat and scale3_mat do).
static_assert(std::is_same_v<decltype(cxform::reflection_xz<float>()), cxform::reflection_xz_mat<float>>);
