// static_assert suite for <cxform/affine.hpp>. Reference values are exact: integer and
// dyadic-rational matrices whose products are computed by hand in the comments.
#include <cxform/affine.hpp>
#include <cxform/approx.hpp>
#include <cxform/projection.hpp>
#include <cxform/reflection.hpp>
#include <cxform/scale.hpp>
#include <cxform/shear.hpp>
#include <cxform/structure.hpp>

#include <limits>

namespace {
using namespace cxform;

static_assert(std::is_aggregate_v<affine3d>);
static_assert(matrix_like<affine3d> && matrix_like<affine2f>);
static_assert(affine3d::row_count == 4 && affine2d::col_count == 3);

// A quarter turn about z (row vectors: x -> y, y -> -x), a non-uniform scale, a translation.
constexpr mat3d rz90{{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}};
constexpr mat3d s234{{{2, 0, 0}, {0, 3, 0}, {0, 0, 4}}};
constexpr affine3d t123 = translation(vec3d{1, 2, 3});
constexpr vec3d p{1.0, -1.0, 2.0};

// Translation moves points, never directions; translation(x, y, z) spells the same.
static_assert(transform_point(p, t123) == vec3d{2, 1, 5});
static_assert(transform_direction(p, t123) == p);
static_assert(translation(1.0, 2.0, 3.0) == t123);
static_assert(translation(0.5f, -1.0f) == affine2f{identity<float, 2>(), {0.5f, -1.0f}});

// Homogeneous form: translation in the bottom row, last column (0, 0, 0, 1); a homogeneous row
// vector (p, 1) times it gives (p', 1).
static_assert(t123.dense() == mat4d{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {1, 2, 3, 1}}});
static_assert(vec4d{1.0, -1.0, 2.0, 1.0} * t123 == vec4d{2, 1, 5, 1});
static_assert(vec4d{1.0, -1.0, 2.0, 0.0} * t123 == vec4d{1, -1, 2, 0});  // w = 0: a direction
static_assert(affine_from_homogeneous(t123.dense()) == t123);
static_assert(!try_affine_from_homogeneous(
    mat4d{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 1}, {0, 0, 0, 0}}}).has_value());  // perspective

// Composition order: v * (A * B) == (v * A) * B. Translate then rotate: (1,-1,2)+(1,2,3) =
// (2,1,5), rotated: (-1, 2, 5). Rotate then translate: (1,1,2) + (1,2,3) = (2,3,5).
static_assert(transform_point(p, t123 * rz90) == vec3d{-1, 2, 5});
static_assert(transform_point(p, rz90 * t123) == vec3d{2, 3, 5});
static_assert(transform_point(p, t123 * rz90) == transform_point(transform_point(p, t123), to_affine(rz90)));
static_assert(t123 * s234 * rz90 == t123 * (s234 * rz90));  // associativity with dense mats
static_assert((t123 * to_affine(s234)).dense() == t123.dense() * to_affine(s234).dense());
static_assert((rz90 * t123 * s234).dense() == to_affine(rz90).dense() * t123.dense() * to_affine(s234).dense());

// Composition with a structured matrix (any matrix_like) equals composition with its dense value.
constexpr auto rz_struct = make_structured<pattern_from<3, 3>("gg0 gg0 001")>(rz90);
static_assert(t123 * rz_struct == t123 * rz90);
static_assert(rz_struct * t123 == rz90 * t123);

// Composition with the chapter-5 transforms themselves (structured or dense results), exact:
// p = (1, -1, 2); translate by (1, 2, 3) first -> (2, 1, 5), then the transform.
static_assert(transform_point(p, t123 * scale(2.0, 3.0, 4.0)) == vec3d{4, 3, 20});
static_assert(transform_point(p, scale(2.0, 3.0, 4.0) * t123) == vec3d{3, -1, 11});
static_assert(transform_point(p, t123 * shear_xy(0.5, 0.25)) == vec3d{4.5, 2.25, 5});  // x += s z, y += t z
static_assert(transform_point(p, t123 * reflection_xy<double>()) == vec3d{2, 1, -5});
static_assert(transform_point(p, t123 * projection(vec3d{0, 0, 1})) == vec3d{2, 1, 0});
static_assert(transform_point(p, t123 * reflection(vec3d{1, 0, 0})) == vec3d{-2, 1, 5});
static_assert(transform_point(p, t123 * scale(vec3d{0, 1, 0}, 3.0)) == vec3d{2, 3, 5});
static_assert(t123 * scale(2.0, 3.0, 4.0) == t123 * mat3d{{{2, 0, 0}, {0, 3, 0}, {0, 0, 4}}});
static_assert(!try_inverse(t123 * projection_xy<double>()).has_value());

// General inverse: exact on this dyadic example. A = S(2,4,0.5) then T(1,2,3); A⁻¹ = T(-1,-2,-3)
// then S(1/2, 1/4, 2): translation (-1/2, -1/2, 6).
constexpr affine3d a_st = mat3d{{{2, 0, 0}, {0, 4, 0}, {0, 0, 0.5}}} * t123;
static_assert(inverse(a_st) == affine3d{{{{0.5, 0, 0}, {0, 0.25, 0}, {0, 0, 2}}}, {-0.5, -0.5, -6}});
static_assert(inverse(a_st) * a_st == affine_identity<double, 3>());
static_assert(a_st * inverse(a_st) == affine_identity<double, 3>());
static_assert(!try_inverse(affine3d{mat3d{{{1, 0, 0}, {0, 0, 0}, {0, 0, 1}}}, {0, 0, 0}}).has_value());
static_assert(within_abs(inverse(t123 * s234 * rz90) * (t123 * s234 * rz90), affine_identity<double, 3>(), 1e-15));

// Rigid inverse: transpose, no division; equals the general inverse on rigid transforms.
constexpr affine3d rigid = t123 * rz90 * translation(vec3d{-4, 0.5, 0});
static_assert(is_rigid(rigid) && !is_rigid(a_st));
static_assert(rigid_inverse(rigid) == inverse(rigid));
static_assert(rigid_inverse(rigid) * rigid == affine_identity<double, 3>());
static_assert(transform_point(transform_point(p, rigid), rigid_inverse(rigid)) == p);

// Determinant of the homogeneous form is that of the linear part.
static_assert(determinant(a_st) == 4.0 && determinant(t123) == 1.0);

// 2D: homogeneous 3×3.
constexpr affine2d r2 = mat2d{{{0, 1}, {-1, 0}}} * translation(vec2d{3, 4});
static_assert(transform_point(vec2d{1, 0}, r2) == vec2d{3, 5});
static_assert(r2.dense() == mat3d{{{0, 1, 0}, {-1, 0, 0}, {3, 4, 1}}});
static_assert(rigid_inverse(r2) == inverse(r2));

// The same properties for every IEEE element type (exact: dyadic entries).
template <class T>
constexpr bool affine_properties() {
    const affine<T, 3> a{mat<T, 3, 3>{{{T(2), T(0), T(0)}, {T(0), T(4), T(0)}, {T(0), T(0), T(0.5)}}},
                         vec<T, 3>{T(1), T(2), T(3)}};
    const affine<T, 3> r{mat<T, 3, 3>{{{T(0), T(1), T(0)}, {T(-1), T(0), T(0)}, {T(0), T(0), T(1)}}},
                         vec<T, 3>{T(-4), T(0.5), T(0)}};
    const vec<T, 3> q{T(1), T(-1), T(2)};
    return inverse(a) * a == affine_identity<T, 3>() &&
           transform_point(transform_point(q, a * r), inverse(a * r)) == q &&
           rigid_inverse(r) == inverse(r) && is_rigid(r) && !is_rigid(a) &&
           (a * r).dense() == a.dense() * r.dense() &&
           transform_point(q, a) == vec<T, 3>{T(3), T(-2), T(4)};
}
static_assert(affine_properties<float>());
static_assert(affine_properties<double>());
static_assert(affine_properties<long double>());

// What is not offered: a bare vec<T, N> times an affine (point or direction? use transform_point,
// transform_direction or the typed geometry of geometry.hpp); mixed element types.
template <class A, class B>
concept multipliable = requires(const A& a, const B& b) { a * b; };
static_assert(multipliable<vec4d, affine3d> && multipliable<affine3d, mat3d>);
static_assert(!multipliable<vec3d, affine3d>);
static_assert(!multipliable<affine3d, mat3f>);
static_assert(!multipliable<affine3d, mat2d>);
}  // namespace

// is_rigid is is_orthogonal of the linear part, with its one tolerance orthogonal_tolerance<T, N>
// (8·N ε per entry of L Lᵀ − I: 24 ε in 3D): (1 + 11 ε)² − 1 = 22 ε passes, (1 + 13 ε)² − 1 = 26 ε
// does not.
namespace rigid_tolerance {
using namespace cxform;
constexpr double e = std::numeric_limits<double>::epsilon();
constexpr mat3d near(double d) { return {{{1 + d, 0, 0}, {0, 1, 0}, {0, 0, 1}}}; }
static_assert(is_rigid(affine3d{near(11 * e), {1, 2, 3}}) && is_orthogonal(near(11 * e)));
static_assert(!is_rigid(affine3d{near(13 * e), {1, 2, 3}}) && !is_orthogonal(near(13 * e)));
static_assert(is_rigid(affine3d{near(13 * e), {}}, 32 * e) && is_orthogonal(near(13 * e), 32 * e));
static_assert(orthogonal_tolerance<double, 3> == 24 * e);
}  // namespace rigid_tolerance
