// static_assert suite: Hana pipelines (<cxform/pipeline.hpp>) with the orientation and
// homogeneous kinds — quaternions and Euler angles as 3×3 steps, 4×4 affine and clip matrices.
#include <cxform/affine.hpp>
#include <cxform/approx.hpp>
#include <cxform/euler.hpp>
#include <cxform/homogeneous.hpp>
#include <cxform/perspective.hpp>
#include <cxform/pipeline.hpp>
#include <cxform/quat.hpp>
#include <cxform/rotation.hpp>
#include <cxform/scale.hpp>
#include <cxform/view.hpp>

namespace {
using namespace cxform;
using namespace cxform::literals;

constexpr auto qz = to_quat(vec3d{0, 0, 1}, 90_deg);
static_assert(matrix_like<quatd> && matrix_like<euler_angles<double, intrinsic_zyx>>);
static_assert(vec3d{1, 0, 0} * qz == vec3d{0, 1, 0});          // v * q: the row-vector product
static_assert(qz * qz == to_quat(vec3d{0, 0, 1}, 180_deg) ||
              within_abs(to_vec(qz * qz), to_vec(to_quat(vec3d{0, 0, 1}, 180_deg)), 4e-16));  // Hamilton
constexpr auto p = pipeline(scale(2.0, 1.0, 1.0), qz, euler_angles<double, intrinsic_xyz>{90_deg, 0_deg, 0_deg});
static_assert(p(vec3d{1, 0, 0}) == vec3d{0, 0, 2});
static_assert(compose(p) == dense(scale(2.0, 1.0, 1.0)) * to_matrix(qz) * dense(rotation_x(90_deg)));
// 4×4: world -> camera -> clip as a pipeline of homogeneous steps.
constexpr auto view = to_homogeneous(look_at_lh(vec3d{0, 0, -5}, vec3d{0, 0, 0}, vec3d{0, 1, 0}));
constexpr auto clip = pipeline(to_homogeneous(qz), view, perspective(90_deg, 1.0, 1.0, 9.0, direct3d));
static_assert(from_homogeneous(clip(vec4d{0, 0, 0, 1})) == vec3d{0, 0, 9.0 / 8.0 * (1.0 - 1.0 / 5.0)});
static_assert(within_abs(compose(clip), to_homogeneous(qz) * view * perspective(90_deg, 1.0, 1.0, 9.0, direct3d), 0.0));
}  // namespace
