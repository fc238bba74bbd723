// Static tests for <cxform/kind.hpp>: kind_of names each chapter-5 transform, for dense and
// structured matrices, float and double, 2D and 3D, and affine transforms; and it needs no Hana.
#include <cxform/kind.hpp>
#include <cxform/projection.hpp>
#include <cxform/reflection.hpp>
#include <cxform/rotation.hpp>
#include <cxform/scale.hpp>
#include <cxform/shear.hpp>

// kind.hpp is usable without Boost.Hana: had it included any Hana header, this would clash.
namespace boost::hana {
[[maybe_unused]] inline constexpr int tuple = 0;
}  // namespace boost::hana

using namespace cxform;
using namespace cxform::literals;

template <class T>
constexpr bool kinds_3d() {
    return kind_of(identity<T, 3>()) == transform_kind::identity &&
           kind_of(rotation_z(degrees(T(30)))) == transform_kind::rotation &&
           kind_of(dense(rotation_x(degrees(T(-75))))) == transform_kind::rotation &&
           kind_of(reflection_xy<T>()) == transform_kind::reflection &&
           kind_of(projection_xz<T>()) == transform_kind::projection &&
           kind_of(scale(T(2), T(3), T(1))) == transform_kind::scale &&
           kind_of(shear_xz(T(0.5), T(0.25))) == transform_kind::shear &&
           kind_of(mat<T, 3, 3>{{{1, 2, 0}, {0, 1, 0}, {3, 0, 1}}}) == transform_kind::general;
}
static_assert(kinds_3d<float>() && kinds_3d<double>());

// 2D, and a dense projection onto a line that is not cardinal.
static_assert(kind_of(rotation(30.0_deg)) == transform_kind::rotation);
static_assert(kind_of(reflection_x()) == transform_kind::reflection);
static_assert(kind_of(projection(vec2d{0.6, 0.8})) == transform_kind::projection);
static_assert(kind_of(shear_x(0.5)) == transform_kind::shear);

// Affine: a pure translation, a linear part that does not move, and both.
static_assert(kind_of(translation(1.0, 2.0, 3.0)) == transform_kind::translation);
static_assert(kind_of(to_affine(rotation_z(30.0_deg))) == transform_kind::rotation);
static_assert(kind_of(affine3d{dense(rotation_z(30.0_deg)), {1.0, 0.0, 0.0}}) == transform_kind::general);

int main() {}
