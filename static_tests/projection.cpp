// static_assert suite for <cxform/projection.hpp>: orthographic projection (book §5.3).
#include <type_traits>
#include <cxform/approx.hpp>
#include <cxform/classify.hpp>
#include <cxform/projection.hpp>

namespace {
using namespace cxform;

// The cardinal projections: constant matrices storing nothing.
static_assert(projection_x() == mat2d{{{1, 0}, {0, 0}}});
static_assert(projection_y<float>() == mat2f{{{0, 0}, {0, 1}}});
static_assert(projection_xy() == mat3d{{{1, 0, 0}, {0, 1, 0}, {0, 0, 0}}});
static_assert(projection_xz() == mat3d{{{1, 0, 0}, {0, 0, 0}, {0, 0, 1}}});
static_assert(projection_yz<long double>() ==
              mat<long double, 3, 3>{{{0, 0, 0}, {0, 1, 0}, {0, 0, 1}}});
static_assert(decltype(projection_xy())::stored_count == 0);
static_assert(vec3d{1, 2, 3} * projection_xz() == vec3d{1, 0, 3});
static_assert(projection_xy<int>() * projection_xy<int>() == projection_xy<int>());

// P(n) for a cardinal normal equals the cardinal projection, bit for bit: P(n) = S(n, 0).
static_assert(projection(vec3d{0, 0, 1}) == projection_xy());
static_assert(projection(vec3d{0, -1, 0}) == projection_xz());
static_assert(projection(vec3d{1, 0, 0}) == projection_yz());
static_assert(projection(vec2d{0, 1}) == projection_x());
static_assert(projection(vec2f{1, 0}) == projection_y<float>());
static_assert(projection(vec3d{0.6, 0.0, 0.8}) == scale(vec3d{0.6, 0.0, 0.8}, 0.0));

// Idempotent and singular; n ↦ 0; vectors in the plane unchanged.
constexpr vec3d n{2.0 / 3.0, 2.0 / 3.0, -1.0 / 3.0};
constexpr auto p = projection(n);
static_assert(within_abs(p * p, p, 4e-16));
static_assert(within_abs(determinant(p), 0.0, 2e-16));
static_assert(within_abs(n * p, vec3d{0, 0, 0}, 4e-16));
constexpr vec3d in_plane{1.0, -1.0, 0.0};
static_assert(within_abs(in_plane * p, in_plane, 4e-16));
static_assert(transpose(p) == p);
static_assert(!try_inverse(projection_xy()));
constexpr auto p2 = projection(vec2d{0.6, 0.8});
static_assert(within_abs(p2 * p2, p2, 4e-16) && within_abs(determinant(p2), 0.0, 2e-16));
static_assert(within_abs(vec2d{0.6, 0.8} * p2, vec2d{0, 0}, 2e-16));

// try_projection normalises; rejects zero / non-finite normals.
static_assert(try_projection(vec3d{0, 0, -3}).value() == projection_xy());
static_assert(!try_projection(vec3d{0, 0, 0}));
static_assert(!try_projection(vec2d{0, std::numeric_limits<double>::infinity()}));
}  // namespace

// The type aliases name what the cardinal projections return (as rotation_z_mat and scale3_mat do).
static_assert(std::is_same_v<decltype(cxform::projection_xz<float>()), cxform::projection_xz_mat<float>>);
