// Runtime tests for <cxform/rotation.hpp>: the static suite's properties on inputs the compiler
// cannot fold, over thousands of random axes and angles, against a long-double evaluation of the
// book's closed form R(n, θ)_ij = n_i n_j (1 − cos θ) + δ_ij cos θ + (sin θ)·(±n_k).
#include "catch.hpp"
#include "runtime_input.hpp"
#include "transform_testing.hpp"

#include <cxform/angle.hpp>
#include <cxform/approx.hpp>
#include <cxform/classify.hpp>
#include <cxform/rotation.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

using namespace cxform;
using namespace cxform::literals;
using cxform_test::dies;
using cxform_test::violates_precondition;
using cxform_test::max_error_eps;
using cxform_test::opaque;
using cxform_test::random_unit;

namespace {
// The book's closed form in long double, from the same n and the exact angle (degrees converted
// in long double: its error, ~1e-19 relative, is far below double's ε).
template <class T>
mat<long double, 3, 3> reference_rotation(const vec<T, 3>& nt, long double theta_rad) {
    const long double c = std::cos(theta_rad), s = std::sin(theta_rad), t = 1.0L - c;
    const long double x = nt[0], y = nt[1], z = nt[2];
    return {{{x * x * t + c, x * y * t + z * s, x * z * t - y * s},
             {x * y * t - z * s, y * y * t + c, y * z * t + x * s},
             {x * z * t + y * s, y * z * t - x * s, z * z * t + c}}};
}

// π to 36 digits, rounded by the compiler to long double (libc++ 14's std::numbers::pi_v<long
// double> is only the double value 3.141592653589793116: a reference 2 ε off in degrees).
constexpr long double pi_l = 3.14159265358979323846264338327950288L;

// Error analysis (rotation.hpp): with sin/cos within 1 ulp, each entry of R(n, θ) is within 4 ε
// of the exact matrix for the given n. Products of two such matrices: each entry within
// 2·√3·4 ε + 3 ε < 18 ε of the exact product; we check 24 ε (orthogonal_tolerance for N = 3).
template <class T>
void check_random_rotations(int trials) {
    auto rng = cxform_test::make_rng();
    std::uniform_real_distribution<double> deg(-720.0, 720.0);
    const T eps = std::numeric_limits<T>::epsilon();
    long double worst = 0;
    for (int trial = 0; trial < trials; ++trial) {
        const auto n = random_unit<T, 3>(rng);
        // Multiples of 1/1024 degree: sums and negations of angles stay exact.
        const T a = opaque(static_cast<T>(std::round(deg(rng) * 1024) / 1024));
        const T b = opaque(static_cast<T>(std::round(deg(rng) * 1024) / 1024));
        const auto r = rotation(n, degrees(a));
        const long double err = max_error_eps(r, reference_rotation(n, static_cast<long double>(a) * pi_l / 180));
        worst = std::fmax(worst, err);
        REQUIRE(err <= 4);
        CHECK(is_rotation(r));
        CHECK(within_abs(determinant(r), T(1), 24 * eps));
        CHECK(within_abs(r * rotation(n, degrees(-a)), identity<T, 3>(), 24 * eps));
        CHECK(within_abs(rotation(n, degrees(a)) * rotation(n, degrees(b)), rotation(n, degrees(a + b)), 28 * eps));
        CHECK(within_abs(transpose(r), rotation(n, degrees(-a)), 8 * eps));
        CHECK(within_abs(n * r, n, 8 * eps));
        // Vector form agrees with the matrix (both within ~10 ε |v| of the exact image).
        const vec<T, 3> v{opaque(T(3)), T(-1), T(2)};
        CHECK(within_abs(rotate(v, n, degrees(a)), v * r, 20 * eps * length(v)));
        // Radians too: the same closed form.
        const T rad = opaque(static_cast<T>(deg(rng) / 100));
        REQUIRE(max_error_eps(rotation(n, radians(rad)), reference_rotation(n, static_cast<long double>(rad))) <= 4);
        // 2D.
        const auto r2 = rotation(degrees(a));
        const long double c = std::cos(static_cast<long double>(a) * pi_l / 180), s = std::sin(static_cast<long double>(a) * pi_l / 180);
        REQUIRE(max_error_eps(r2, mat<long double, 2, 2>{{{c, s}, {-s, c}}}) <= 1);
        CHECK(within_abs(r2 * rotation(degrees(b)), rotation(degrees(a + b)), 8 * eps));
    }
    INFO("worst entry error of rotation(n, θ): " << static_cast<double>(worst) << " eps");
    CHECK(worst <= 4);
}
}  // namespace

TEST_CASE("rotation(n, θ) over random axes and angles against the long-double closed form",
          "[rotation]") {
    check_random_rotations<double>(5000);
    check_random_rotations<float>(5000);
}

TEST_CASE("cardinal rotations at run time: the book's matrices, exact quarter turns", "[rotation]") {
    const double q = opaque(90.0);
    CHECK(rotation_z(degrees(q)) == mat3d{{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}});
    CHECK(rotation_x(degrees(q)) == mat3d{{{1, 0, 0}, {0, 0, 1}, {0, -1, 0}}});
    CHECK(rotation_y(degrees(q)) == mat3d{{{0, 0, -1}, {0, 1, 0}, {1, 0, 0}}});
    CHECK(rotation(vec3d{opaque(0.0), 0.0, opaque(1.0)}, degrees(q)) == rotation_z(90_deg));
    CHECK(rotation(degrees(opaque(180.0))) == mat2d{{{-1, 0}, {0, -1}}});
    auto rng = cxform_test::make_rng(3);
    std::uniform_real_distribution<double> deg(-360.0, 360.0);
    for (int trial = 0; trial < 2000; ++trial) {
        const double a = opaque(deg(rng));
        CHECK(rotation(vec3d{opaque(1.0), 0.0, 0.0}, degrees(a)) == rotation_x(degrees(a)));
        CHECK(rotation(vec3d{0.0, opaque(1.0), 0.0}, degrees(a)) == rotation_y(degrees(a)));
        CHECK(rotation(vec3d{0.0, 0.0, opaque(1.0)}, degrees(a)) == rotation_z(degrees(a)));
        const long double t = static_cast<long double>(a) * pi_l / 180;
        const long double c = std::cos(t), s = std::sin(t);
        REQUIRE(max_error_eps(mat3d(rotation_z(degrees(a))), mat<long double, 3, 3>{{{c, s, 0}, {-s, c, 0}, {0, 0, 1}}}) <= 1);
        REQUIRE(max_error_eps(mat3d(rotation_y(degrees(a))), mat<long double, 3, 3>{{{c, 0, -s}, {0, 1, 0}, {s, 0, c}}}) <= 1);
        REQUIRE(max_error_eps(mat3d(rotation_x(degrees(a))), mat<long double, 3, 3>{{{1, 0, 0}, {0, c, s}, {0, -s, c}}}) <= 1);
    }
}

TEST_CASE("bad input: non-unit axis traps, try_rotation rejects, NaN angles give NaN", "[rotation]") {
    const vec3d bad{opaque(1.0), opaque(1.0), 0.0};
    CHECK(violates_precondition([&] { (void)opaque(rotation(bad, 30_deg)[0][0]); }));
    CHECK(violates_precondition([&] { (void)opaque(rotate(vec3d{1, 0, 0}, bad, 30_deg)[0]); }));
    CHECK_FALSE(dies([&] { (void)opaque(rotation(vec3d{opaque(0.6), 0.0, 0.8}, 30_deg)[0][0]); }));
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_FALSE(try_rotation(vec3d{opaque(0.0), 0.0, 0.0}, 30_deg).has_value());
    CHECK_FALSE(try_rotation(vec3d{opaque(inf), 0.0, 0.0}, 30_deg).has_value());
    CHECK_FALSE(try_rotation(vec3d{opaque(nan), 1.0, 0.0}, 30_deg).has_value());
    const auto ok = try_rotation(vec3d{opaque(0.0), opaque(0.0), opaque(-3.0)}, 30_deg);
    REQUIRE(ok.has_value());
    CHECK(*ok == rotation_z(-30_deg));
    // NaN and infinite angles: NaN matrices, no trap, no hang.
    for (const double a : {nan, inf, -inf}) {
        const auto r = rotation(vec3d{0.6, 0.0, opaque(0.8)}, radians(opaque(a)));
        CHECK(is_nan(r[0][0]));
        CHECK(is_nan(rotation_z(radians(opaque(a)))[0][0]));
        CHECK(is_nan(rotation(radians(opaque(a)))[1][1]));
        CHECK(is_nan(try_rotation(vec3d{opaque(1.0), 1.0, 0.0}, radians(opaque(a))).value()[2][2]));
    }
}

namespace {
constexpr vec3d det_axis(int i) {
    const double a = static_cast<double>(i % 8 - 4) / 4.0, b = static_cast<double>(i / 8 - 4) / 4.0;
    const double d = 1.0 + a * a + b * b;
    return {(1.0 - a * a - b * b) / d, (2.0 * a) / d, (2.0 * b) / d};
}
constexpr double det_angle(int i) { return static_cast<double>(i) * 0.37 - 11.0; }
constexpr auto baked = [] {
    std::array<mat3d, 64> t{};
    for (int i = 0; i < 64; ++i) t[static_cast<std::size_t>(i)] = rotation(det_axis(i), radians(det_angle(i)));
    return t;
}();
constexpr auto baked_rotate = [] {
    std::array<vec3d, 64> t{};
    for (int i = 0; i < 64; ++i) t[static_cast<std::size_t>(i)] = rotate(vec3d{1, -2, 3}, det_axis(i), degrees(det_angle(i) * 30));
    return t;
}();
}  // namespace

TEST_CASE("compile-time rotations equal run-time ones bit for bit", "[rotation]") {
    for (int i = 0; i < 64; ++i) {
        const int j = opaque(i);
        CHECK(rotation(det_axis(j), radians(opaque(det_angle(j)))) == baked[static_cast<std::size_t>(i)]);
        CHECK(rotate(vec3d{opaque(1.0), -2.0, 3.0}, det_axis(j), degrees(opaque(det_angle(j) * 30))) ==
              baked_rotate[static_cast<std::size_t>(i)]);
    }
}
