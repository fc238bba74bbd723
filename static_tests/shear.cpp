// static_assert suite for <cxform/shear.hpp>: shearing (book §5.5).
#include <type_traits>
#include <cxform/approx.hpp>
#include <cxform/classify.hpp>
#include <cxform/shear.hpp>

namespace {
using namespace cxform;

// The book's H_x(s), H_y(s), H_xy(s, t), H_xz(s, t), H_yz(s, t) for row vectors.
static_assert(shear_x(0.5) == mat2d{{{1, 0}, {0.5, 1}}});
static_assert(shear_y(0.5f) == mat2f{{{1, 0.5f}, {0, 1}}});
static_assert(shear_xy(2.0, 3.0) == mat3d{{{1, 0, 0}, {0, 1, 0}, {2, 3, 1}}});
static_assert(shear_xz(2.0, 3.0) == mat3d{{{1, 0, 0}, {2, 1, 3}, {0, 0, 1}}});
static_assert(shear_yz(2.0, 3.0) == mat3d{{{1, 2, 3}, {0, 1, 0}, {0, 0, 1}}});
static_assert(decltype(shear_xy(2.0, 3.0))::stored_count == 2);

// What they do: x' = x + s y (H_x); x' = x + s z, y' = y + t z (H_xy); ...
static_assert(vec2d{1, 2} * shear_x(0.5) == vec2d{2, 2});
static_assert(vec2d{1, 2} * shear_y(0.5) == vec2d{1, 2.5});
static_assert(vec3d{1, 2, 4} * shear_xy(2.0, 3.0) == vec3d{9, 14, 4});
static_assert(vec3d{1, 2, 4} * shear_xz(2.0, 3.0) == vec3d{5, 2, 10});
static_assert(vec3d{1, 2, 4} * shear_yz(2.0, 3.0) == vec3d{1, 4, 7});

// det 1 (area/volume preserved), not orthogonal, inverse is the opposite shear.
static_assert(determinant(shear_x(0.75)) == 1.0 && determinant(shear_yz(-2.0, 5.0)) == 1.0);
static_assert(determinant(shear_xy(0.1f, 0.2f)) == 1.0f && determinant(shear_xz(3.0L, 4.0L)) == 1.0L);
static_assert(!is_orthogonal(shear_x(0.5)));
static_assert(inverse(shear_xy(2.0, 3.0)) == shear_xy(-2.0, -3.0));
static_assert(inverse(shear_y(0.25)) == shear_y(-0.25));
static_assert(shear_yz(1.0, 2.0) * shear_yz(3.0, 4.0) == shear_yz(4.0, 6.0));
// Generic over scalar (integers here; fixed-point later).
static_assert(shear_xz(2, 3) * shear_xz(-2, -3) == identity<int, 3>());
}  // namespace

// Fixed point (issue 6): the cardinal structured transforms need no trig, so they work for Q formats.
#include <cxform/fixed.hpp>
#include <cxform/reflection.hpp>
#include <cxform/scale.hpp>
namespace {
using cxform::q15;
using cxform::q16_16;
constexpr cxform::vec<q16_16, 2> fv{q16_16(1), q16_16(2)};
static_assert(fv * cxform::shear_x(q16_16(0.5)) == cxform::vec<q16_16, 2>{q16_16(2), q16_16(2)});
static_assert(fv * cxform::scale(q16_16(3), q16_16(-0.25)) == cxform::vec<q16_16, 2>{q16_16(3), q16_16(-0.5)});
static_assert(cxform::reflection_x<q15>()[1][1] == q15::lowest());  // exactly −1 in Q15
static_assert(fv * cxform::reflection_y<q16_16>() == cxform::vec<q16_16, 2>{q16_16(-1), q16_16(2)});
}  // namespace

// The type aliases name what the cardinal shears return (as rotation_z_mat and scale3_mat do).
static_assert(std::is_same_v<decltype(cxform::shear_xz(0.5f, 0.25f)), cxform::shear_xz_mat<float>>);
