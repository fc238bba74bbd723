// Runtime tests for <cxform/kind.hpp>: kind_of on run-time transforms (random angles, scales,
// shears, axes) names what was built, within the tolerances of classify.hpp.
#include "catch.hpp"
#include "runtime_input.hpp"

#include <cxform/affine.hpp>
#include <cxform/kind.hpp>
#include <cxform/projection.hpp>
#include <cxform/reflection.hpp>
#include <cxform/rotation.hpp>
#include <cxform/scale.hpp>
#include <cxform/shear.hpp>

#include <random>

using namespace cxform;
using cxform_test::opaque;

TEMPLATE_TEST_CASE("kind_of names run-time transforms", "[kind]", float, double) {
    using T = TestType;
    auto rng = cxform_test::make_rng(16);
    std::uniform_real_distribution<T> ang(T(1), T(359)), k(T(1.5), T(4)), s(T(0.1), T(2)),
        c(T(-1), T(1));
    for (int trial = 0; trial < 500; ++trial) {
        const vec<T, 3> axis = normalize(vec<T, 3>{opaque(c(rng)), opaque(c(rng)), T(1)});
        CHECK(kind_of(rotation(axis, degrees(opaque(ang(rng))))) == transform_kind::rotation);
        CHECK(kind_of(rotation_y(degrees(opaque(ang(rng))))) == transform_kind::rotation);
        CHECK(kind_of(reflection(axis)) == transform_kind::reflection);
        CHECK(kind_of(dense(rotation_x(degrees(opaque(ang(rng))))) * reflection_xy<T>()) ==
              transform_kind::reflection);
        CHECK(kind_of(projection(axis)) == transform_kind::projection);
        CHECK(kind_of(scale(opaque(k(rng)), opaque(k(rng)), opaque(k(rng)))) == transform_kind::scale);
        CHECK(kind_of(shear_xy(opaque(s(rng)), opaque(s(rng)))) == transform_kind::shear);
        CHECK(kind_of(dense(shear_xy(opaque(s(rng)), T(0))) * shear_yz(opaque(s(rng)), T(0))) ==
              transform_kind::general);
        const vec<T, 3> t{opaque(c(rng)), opaque(k(rng)), T(0)};
        CHECK(kind_of(translation(t)) == transform_kind::translation);
        CHECK(kind_of(affine<T, 3>{dense(scale(opaque(k(rng)), T(1), T(1))), t}) ==
              transform_kind::general);
    }
    CHECK(kind_of(identity<T, 3>()) == transform_kind::identity);
    CHECK(kind_of(to_affine(identity<T, 2>())) == transform_kind::identity);
}
