// cxform's quaternions, Euler angles, clip matrices and look-at against Eigen 3.4 and GLM.
//
// Convention mapping (written out once):
// - cxform: row vectors, v' = v M, "A then B" is A * B. Eigen and GLM: column vectors, v' = M v,
//   "A then B" is B * A. The same rotation has M_cxform = transpose(M_eigen) = transpose(M_glm).
//   In memory cxform's row-major M has the bytes of GLM's column-major matrix, so
//   glm::make_mat4(&m[0][0]) is GLM's matrix itself.
// - Quaternions: all three use the Hamilton product and q = [cos θ/2, n sin θ/2]; Eigen's
//   Quaterniond(w, x, y, z) constructor takes w first (storage is x, y, z, w), glm::dquat(w, x,
//   y, z) too. q1 * q2 rotates by q2 first in all three, so quaternion products agree directly.
// - Euler: Eigen's AngleAxis(a, X) * AngleAxis(b, Y) * AngleAxis(c, Z) and eulerAngles(0, 1, 2)
//   are cxform's euler_angles<T, intrinsic_xyz>{a, b, c}; glm::eulerAngleYXZ(y, x, z) is
//   intrinsic_yxz{y, x, z} (the book's heading-pitch-bank). Eigen's eulerAngles returns the first
//   angle in [0, π]; cxform's canonical middle angle is in [−π/2, π/2]: compare matrices.
// - Clip matrices: glm::perspectiveRH_NO = perspective(..., opengl), perspectiveLH_ZO =
//   perspective(..., direct3d), perspectiveRH_ZO = perspective(..., vulkan); frustumRH_NO,
//   orthoRH_NO, orthoLH_ZO likewise (GLM's off-centre frustumLH_* differ: see below); infinitePerspectiveRH = perspective_infinite(..., opengl);
//   glm::lookAtRH / lookAtLH = to_homogeneous(look_at_rh / look_at_lh).
#include "catch.hpp"
#include "runtime_input.hpp"
#include "transform_testing.hpp"

#include <cxform/approx.hpp>
#include <cxform/euler.hpp>
#include <cxform/homogeneous.hpp>
#include <cxform/perspective.hpp>
#include <cxform/quat.hpp>
#include <cxform/view.hpp>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/euler_angles.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

using namespace cxform;
using cxform_test::opaque;

namespace {
constexpr double eps = std::numeric_limits<double>::epsilon();

quatd random_quat(std::mt19937_64& rng) {
    const auto v = cxform_test::random_unit<double, 4>(rng);
    return {v[0], v[1], v[2], v[3]};
}
// |cxform M − transpose(Eigen E)|, max over entries.
double diff_t(const mat3d& m, const Eigen::Matrix3d& e) {
    double d = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) d = std::fmax(d, std::fabs(m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] - e(j, i)));
    return d;
}
// |cxform M − GLM G| where G is column-major: G[c][r] must equal M[c][r] (the same bytes).
template <class G, std::size_t N>
double diff_glm(const mat<double, N, N>& m, const G& g) {
    double d = 0;
    for (std::size_t c = 0; c < N; ++c)
        for (std::size_t r = 0; r < N; ++r)
            d = std::fmax(d, std::fabs(m[c][r] - g[static_cast<int>(c)][static_cast<int>(r)]));
    return d;
}
}  // namespace

TEST_CASE("quaternions agree with Eigen's and GLM's", "[orientation_crosscheck]") {
    auto rng = cxform_test::make_rng(61);
    std::uniform_real_distribution<double> td(0, 1);
    for (int i = 0; i < 5000; ++i) {
        const quatd q = random_quat(rng), p = random_quat(rng);
        const Eigen::Quaterniond eq(q.w, q.x, q.y, q.z), ep(p.w, p.x, p.y, p.z);
        REQUIRE(diff_t(to_matrix(q), eq.toRotationMatrix()) <= 4 * eps);
        // Products: the same Hamilton product.
        const Eigen::Quaterniond eqp = eq * ep;
        const quatd qp = q * p;
        REQUIRE(std::fabs(qp.w - eqp.w()) + std::fabs(qp.x - eqp.x()) + std::fabs(qp.y - eqp.y()) +
                    std::fabs(qp.z - eqp.z()) <= 16 * eps);
        // Matrix -> quaternion, up to sign.
        const Eigen::Quaterniond back(eq.toRotationMatrix());
        REQUIRE(same_rotation(to_quat(to_matrix(q)), quatd{back.w(), back.x(), back.y(), back.z()}, 8 * eps));
        // slerp: Eigen's also takes the shorter arc.
        const double t = opaque(td(rng));
        const Eigen::Quaterniond es = eq.slerp(t, ep);
        const quatd s = slerp(q, p, t);
        REQUIRE(same_rotation(s, quatd{es.w(), es.x(), es.y(), es.z()}, 1e-13));
        // GLM: the matrix bytes are glm::mat3_cast's.
        const glm::dquat gq(q.w, q.x, q.y, q.z);
        REQUIRE(diff_glm(to_matrix(q), glm::mat3_cast(gq)) <= 4 * eps);
        // Rotating a vector.
        const vec3d v{opaque(1.0), -2.0, 0.5};
        const Eigen::Vector3d ev = eq * Eigen::Vector3d(v[0], v[1], v[2]);
        REQUIRE(within_abs(rotate(v, q), vec3d{ev(0), ev(1), ev(2)}, 16 * eps));
        REQUIRE(within_abs(v * to_matrix(q), vec3d{ev(0), ev(1), ev(2)}, 16 * eps));
    }
}

TEST_CASE("Euler angles agree with Eigen's AngleAxis products and glm::eulerAngleYXZ", "[orientation_crosscheck]") {
    auto rng = cxform_test::make_rng(62);
    const double pi = std::numbers::pi;
    std::uniform_real_distribution<double> a(-pi, pi);
    using AA = Eigen::AngleAxisd;
    const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
    for (int i = 0; i < 5000; ++i) {
        const double x = opaque(a(rng)), y = opaque(a(rng)), z = opaque(a(rng));
        const Eigen::Matrix3d exyz = (AA(x, X) * AA(y, Y) * AA(z, Z)).toRotationMatrix();
        REQUIRE(diff_t(to_matrix(euler_angles<double, intrinsic_xyz>{radians(x), radians(y), radians(z)}), exyz) <= 8 * eps);
        REQUIRE(diff_t(to_matrix(euler_angles<double, extrinsic_zyx>{radians(z), radians(y), radians(x)}), exyz) <= 8 * eps);
        const Eigen::Matrix3d ezxz = (AA(z, Z) * AA(x, X) * AA(y, Z)).toRotationMatrix();
        REQUIRE(diff_t(to_matrix(euler_angles<double, intrinsic_zxz>{radians(z), radians(x), radians(y)}), ezxz) <= 8 * eps);
        // Eigen's decomposition and cxform's describe the same matrix (different canonical ranges).
        const Eigen::Vector3d ea = exyz.eulerAngles(0, 1, 2);
        const mat3d m = to_matrix(euler_angles<double, intrinsic_xyz>{radians(ea(0)), radians(ea(1)), radians(ea(2))});
        REQUIRE(diff_t(m, exyz) <= 16 * eps);
        mat3d mc{};
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) mc[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = exyz(c, r);
        REQUIRE(diff_t(to_matrix(to_euler<intrinsic_xyz>(mc)), exyz) <= 16 * eps);
        // GLM's yaw-pitch-roll: the book's heading-pitch-bank.
        const glm::dmat4 g = glm::eulerAngleYXZ(y, x, z);
        REQUIRE(diff_glm(to_homogeneous(object_to_upright(heading_pitch_bank<double>{radians(y), radians(x), radians(z)})), g) <= 8 * eps);
    }
}

TEST_CASE("clip matrices and look-at agree with GLM's", "[orientation_crosscheck]") {
    auto rng = cxform_test::make_rng(63);
    std::uniform_real_distribution<double> fovd(0.1, 3.0), asp(0.3, 4), nd(0.01, 5), fd(2, 1000), u(-50, 50);
    for (int i = 0; i < 5000; ++i) {
        const double fov = opaque(fovd(rng)), aspect = opaque(asp(rng)), n = opaque(nd(rng)), f = n * opaque(fd(rng));
        // Entries up to the zoom cot(fov/2) (/ aspect) and the depth terms ~ f/(f − n), 2n: a few
        // ulps of the largest.
        const double zoom = 1 / std::tan(fov / 2) * (1 + 1 / aspect);
        const double tol = 8 * eps * (f / (f - n) + zoom + n);
        REQUIRE(diff_glm(perspective(radians(fov), aspect, n, f, opengl), glm::perspectiveRH_NO(fov, aspect, n, f)) <= tol * 4);
        REQUIRE(diff_glm(perspective(radians(fov), aspect, n, f, direct3d), glm::perspectiveLH_ZO(fov, aspect, n, f)) <= tol * 4);
        REQUIRE(diff_glm(perspective(radians(fov), aspect, n, f, vulkan), glm::perspectiveRH_ZO(fov, aspect, n, f)) <= tol * 4);
        constexpr clip_convention lh_no{handedness::left, depth_range::negative_one_to_one, false};
        REQUIRE(diff_glm(perspective(radians(fov), aspect, n, f, lh_no), glm::perspectiveLH_NO(fov, aspect, n, f)) <= tol * 4);
        REQUIRE(diff_glm(perspective_infinite(radians(fov), aspect, n, opengl), glm::infinitePerspectiveRH(fov, aspect, n)) <= tol);
        const double l = -n * aspect, r = n * aspect * 0.5, b = -n, t = n * 2;
        REQUIRE(diff_glm(frustum(l, r, b, t, n, f, opengl), glm::frustumRH_NO(l, r, b, t, n, f)) <= tol * 4);
        // glm::frustumLH_ZO/NO (0.9.9.8) add +(r + l)/(r − l) z to x_c, which sends an off-centre
        // near window's corners to (3l + r)/(r − l) instead of −1; cxform has −(r + l)/(r − l), as
        // XMMatrixPerspectiveOffCenterLH ((l + r)/(l − r)). They agree for symmetric windows; the
        // off-centre LH case is checked on the corners.
        REQUIRE(diff_glm(frustum(-r, r, -t, t, n, f, direct3d), glm::frustumLH_ZO(-r, r, -t, t, n, f)) <= tol * 4);
        const auto lhf = frustum(l, r, b, t, n, f, direct3d);
        REQUIRE(within_abs(transform_point(vec3d{l, b, n}, lhf), vec3d{-1, -1, 0}, 16 * eps));
        REQUIRE(within_abs(transform_point(vec3d{r * f / n, t * f / n, f}, lhf), vec3d{1, 1, 1}, 64 * eps * f / (f - n)));
        REQUIRE(diff_glm(orthographic_clip(l, r, b, t, n, f, opengl), glm::orthoRH_NO(l, r, b, t, n, f)) <= tol * 4);
        REQUIRE(diff_glm(orthographic_clip(l, r, b, t, n, f, direct3d), glm::orthoLH_ZO(l, r, b, t, n, f)) <= tol * 4);
        const vec3d eye{u(rng), u(rng), u(rng)}, target{u(rng), u(rng), u(rng)}, up = cxform_test::random_unit<double, 3>(rng);
        const auto rh = try_look_at(eye, target, up, handedness::right), lh = try_look_at(eye, target, up, handedness::left);
        if (!rh || !lh) continue;
        const glm::dvec3 ge(eye[0], eye[1], eye[2]), gt(target[0], target[1], target[2]), gu(up[0], up[1], up[2]);
        REQUIRE(diff_glm(to_homogeneous(*rh), glm::lookAtRH(ge, gt, gu)) <= 1e-12);
        REQUIRE(diff_glm(to_homogeneous(*lh), glm::lookAtLH(ge, gt, gu)) <= 1e-12);
    }
}
