// Runtime tests for <cxform/euler.hpp>: random angles in all 12 orders, intrinsic and extrinsic,
// round trip through the matrix and the quaternion; neighbourhoods of gimbal lock; the book's
// heading-pitch-bank against its closed form. Inputs laundered (runtime_input.hpp).
#include "catch.hpp"
#include "runtime_input.hpp"
#include "transform_testing.hpp"

#include <cxform/approx.hpp>
#include <cxform/euler.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

using namespace cxform;
using cxform_test::opaque;

namespace {
template <class T>
mat<long double, 3, 3> widen(const mat<T, 3, 3>& m) {
    mat<long double, 3, 3> r{};
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j) r[i][j] = m[i][j];
    return r;
}

template <class T, euler_order O>
void order_round_trips(int trials, long double& worst_matrix, long double& worst_angle, long double& worst_quat) {
    auto rng = cxform_test::make_rng(31 + static_cast<int>(O.first) * 9 + static_cast<int>(O.second) * 3 +
                                     static_cast<int>(O.third) + (O.frame == euler_frame::extrinsic ? 100 : 0));
    const double pi = std::numbers::pi;
    std::uniform_real_distribution<double> full(-pi, pi), half(-pi / 2, pi / 2), upper(0.0, pi);
    std::uniform_real_distribution<double> near_lock(-30, -1);
    const long double eps = static_cast<long double>(std::numeric_limits<T>::epsilon());
    for (int i = 0; i < trials; ++i) {
        double mid = is_proper_euler(O) ? upper(rng) : half(rng);
        if (i % 8 == 0) {  // within 2^-1 .. 2^-30 radians of gimbal lock
            const double off = std::ldexp(1.0, static_cast<int>(near_lock(rng)));
            mid = is_proper_euler(O) ? (i % 16 == 0 ? off : pi - off) : (i % 16 == 0 ? pi / 2 - off : off - pi / 2);
        }
        const euler_angles<T, O> e{radians(opaque(static_cast<T>(full(rng)))), radians(opaque(static_cast<T>(mid))),
                                   radians(opaque(static_cast<T>(full(rng))))};
        const auto m = to_matrix(e);
        const auto r = to_euler<O>(m);
        const long double em = cxform_test::max_error_eps(to_matrix(r), widen(m));
        worst_matrix = std::fmax(worst_matrix, em);
        REQUIRE(em <= 8);
        // Canonical ranges.
        REQUIRE(std::fabs(static_cast<double>(r.first.radians())) <= pi + 1e-15);
        REQUIRE(std::fabs(static_cast<double>(r.third.radians())) <= pi + 1e-15);
        if (is_proper_euler(O)) REQUIRE((r.second.radians() >= T(0) && r.second.radians() <= T(pi) + T(1e-6)));
        else REQUIRE(std::fabs(static_cast<double>(r.second.radians())) <= pi / 2 + 1e-6);
        // Away from lock the angles themselves come back.
        const double lock_dist = is_proper_euler(O) ? std::sin(mid) : std::cos(mid);
        if (std::fabs(lock_dist) > 1e-2) {
            const long double da = std::fmax(std::fabs(static_cast<long double>(r.first.radians() - e.first.radians())),
                                             std::fmax(std::fabs(static_cast<long double>(r.second.radians() - e.second.radians())),
                                                       std::fabs(static_cast<long double>(r.third.radians() - e.third.radians()))));
            worst_angle = std::fmax(worst_angle, da * std::fabs(lock_dist) / eps);
            REQUIRE(da * std::fabs(lock_dist) / eps <= 16);
        }
        const long double eq = cxform_test::max_error_eps(to_matrix(to_quat(e)), widen(m));
        worst_quat = std::fmax(worst_quat, eq);
        REQUIRE(eq <= 16);
        REQUIRE(cxform_test::max_error_eps(to_matrix(to_euler<O>(to_quat(e))), widen(m)) <= 24);
    }
}

template <class T>
void all_orders(int trials) {
    long double wm = 0, wa = 0, wq = 0;
#define CXFORM_TEST_ORDER(a, b, c)                                          \
    order_round_trips<T, intrinsic_##a##b##c>(trials, wm, wa, wq);          \
    order_round_trips<T, extrinsic_##a##b##c>(trials, wm, wa, wq);
    CXFORM_TEST_ORDER(x, y, z)
    CXFORM_TEST_ORDER(x, z, y)
    CXFORM_TEST_ORDER(y, x, z)
    CXFORM_TEST_ORDER(y, z, x)
    CXFORM_TEST_ORDER(z, x, y)
    CXFORM_TEST_ORDER(z, y, x)
    CXFORM_TEST_ORDER(x, y, x)
    CXFORM_TEST_ORDER(x, z, x)
    CXFORM_TEST_ORDER(y, x, y)
    CXFORM_TEST_ORDER(y, z, y)
    CXFORM_TEST_ORDER(z, x, z)
    CXFORM_TEST_ORDER(z, y, z)
#undef CXFORM_TEST_ORDER
    std::printf("measured: %s euler->matrix->euler->matrix %.2Lf eps, angles x |cos or sin of middle| %.2Lf eps, "
                "euler->quat->matrix %.2Lf eps (24 orders x %d trials, 1/8 near gimbal lock)\n",
                sizeof(T) == 4 ? "float" : "double", wm, wa, wq, trials);
}
}  // namespace

TEST_CASE("Euler angles: all 24 orders round-trip through matrix and quaternion", "[euler]") {
    all_orders<double>(2000);
    all_orders<float>(2000);
}

TEST_CASE("heading-pitch-bank: the book's closed form, both directions", "[euler]") {
    auto rng = cxform_test::make_rng(37);
    const double pi = std::numbers::pi;
    std::uniform_real_distribution<double> full(-pi, pi), half(-pi / 2, pi / 2);
    for (int i = 0; i < 5000; ++i) {
        const double h = opaque(full(rng)), p = opaque(half(rng)), b = opaque(full(rng));
        const long double ch = std::cos(static_cast<long double>(h)), sh = std::sin(static_cast<long double>(h)),
                          cp = std::cos(static_cast<long double>(p)), sp = std::sin(static_cast<long double>(p)),
                          cb = std::cos(static_cast<long double>(b)), sb = std::sin(static_cast<long double>(b));
        const mat<long double, 3, 3> book{{{ch * cb + sh * sp * sb, sb * cp, -sh * cb + ch * sp * sb},
                                           {-ch * sb + sh * sp * cb, cb * cp, sb * sh + ch * sp * cb},
                                           {sh * cp, -sp, ch * cp}}};
        const heading_pitch_bank<double> e{radians(h), radians(p), radians(b)};
        REQUIRE(cxform_test::max_error_eps(object_to_upright(e), book) <= 8);
        REQUIRE(cxform_test::max_error_eps(transpose(upright_to_object(e)), book) <= 8);
        REQUIRE(cxform_test::max_error_eps(to_matrix(object_to_upright_quat(e)), book) <= 8);
        const auto r = heading_pitch_bank_from_object_to_upright(object_to_upright(e));
        REQUIRE(std::fabs(r.pitch.radians() - p) <= 16 * std::numeric_limits<double>::epsilon() / std::cos(p));
        const auto r2 = heading_pitch_bank_from_upright_to_object(upright_to_object_quat(e));
        REQUIRE(cxform_test::max_error_eps(object_to_upright(r2), book) <= 16);
    }
}
