// static_assert suite for <cxform/euler.hpp>: heading-pitch-bank (book §8.3) and the 12 axis
// orders, intrinsic and extrinsic; exact quarter turns, gimbal lock, round trips.
#include <numbers>

#include <cxform/approx.hpp>
#include <cxform/euler.hpp>

namespace {
using namespace cxform;
using namespace cxform::literals;

template <euler_order O>
using ead = euler_angles<double, O>;

// The book's object-to-upright matrix, term by term (§8.7.1), for h = 30°, p = −60°, b = 45°.
constexpr heading_pitch_bank<double> hpb{30_deg, -60_deg, 45_deg};
constexpr double ch = std::numbers::sqrt3 / 2, sh = 0.5, cp = 0.5, sp = -std::numbers::sqrt3 / 2,
                 cb = std::numbers::sqrt2 / 2, sb = std::numbers::sqrt2 / 2;
constexpr mat3d book{{{ch * cb + sh * sp * sb, sb * cp, -sh * cb + ch * sp * sb},
                      {-ch * sb + sh * sp * cb, cb * cp, sb * sh + ch * sp * cb},
                      {sh * cp, -sp, ch * cp}}};
static_assert(within_abs(object_to_upright(hpb), book, 4e-16));
static_assert(within_abs(upright_to_object(hpb), transpose(book), 4e-16));
static_assert(within_abs(to_matrix(object_to_upright_quat(hpb)), book, 8e-16));
static_assert(within_abs(to_matrix(upright_to_object_quat(hpb)), transpose(book), 8e-16));
constexpr auto back = heading_pitch_bank_from_object_to_upright(book);
static_assert(within_abs(back.heading.radians(), std::numbers::pi / 6, 4e-16));
static_assert(within_abs(back.pitch.radians(), -std::numbers::pi / 3, 4e-16));
static_assert(within_abs(back.bank.radians(), std::numbers::pi / 4, 4e-16));
constexpr auto back2 = heading_pitch_bank_from_upright_to_object(upright_to_object_quat(hpb));
static_assert(within_abs(back2.heading.radians(), std::numbers::pi / 6, 8e-16));

// Multiples of 90°: exact matrices, and the angles come back exactly (in degrees).
template <euler_order O>
constexpr bool quarter_turns_exact() {
    for (int a = -1; a <= 2; ++a)
        for (int b = -1; b <= 1; ++b)
            for (int c = -1; c <= 2; ++c) {
                const ead<O> e{degrees(90.0 * a), degrees(90.0 * b), degrees(90.0 * c)};
                const mat3d m = to_matrix(e);
                for (const auto& row : m.rows)
                    for (double x : row)
                        if (!(x == 0.0 || x == 1.0 || x == -1.0)) return false;
                const auto r = to_euler<O>(m);
                if (!(to_matrix(r) == m)) return false;  // bit for bit
                if (r.first.unit != angle_unit::degrees || r.second.unit != angle_unit::degrees ||
                    r.third.unit != angle_unit::degrees)
                    return false;
                if (!within_abs(to_matrix(to_quat(e)), m, 4e-16)) return false;
            }
    return true;
}
static_assert(quarter_turns_exact<intrinsic_xyz>() && quarter_turns_exact<extrinsic_xyz>());
static_assert(quarter_turns_exact<intrinsic_xzy>() && quarter_turns_exact<extrinsic_zyx>());
static_assert(quarter_turns_exact<intrinsic_yxz>() && quarter_turns_exact<intrinsic_zyx>());
static_assert(quarter_turns_exact<intrinsic_zxz>() && quarter_turns_exact<extrinsic_xzx>());
static_assert(quarter_turns_exact<intrinsic_yzy>() && quarter_turns_exact<extrinsic_zyz>());

// Round trips at general angles for every order and both frames; canonical ranges.
template <euler_order O>
constexpr bool round_trips() {
    const bool proper = is_proper_euler(O);
    const ead<O> e{degrees(37.0), degrees(proper ? 71.0 : -23.0), degrees(-128.0)};
    const auto m = to_matrix(e);
    const auto r = to_euler<O>(m);
    const double tol = 2e-15;
    if (!within_abs(r.first.radians(), e.first.radians(), tol)) return false;
    if (!within_abs(r.second.radians(), e.second.radians(), tol)) return false;
    if (!within_abs(r.third.radians(), e.third.radians(), tol)) return false;
    if (!within_abs(to_matrix(to_quat(e)), m, 1e-15)) return false;
    const auto rq = to_euler<O>(to_quat(e));
    return within_abs(to_matrix(rq), m, 2e-15);
}
#define CXFORM_TEST_ORDER(a, b, c) \
    static_assert(round_trips<intrinsic_##a##b##c>() && round_trips<extrinsic_##a##b##c>());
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

// Intrinsic (a, b, c) is extrinsic (c, b, a) with the angles reversed.
static_assert(to_matrix(ead<intrinsic_zyx>{10_deg, 20_deg, 30_deg}) ==
              to_matrix(ead<extrinsic_xyz>{30_deg, 20_deg, 10_deg}));
// Gimbal lock: pitch = 90°; the canonical answer puts the whole turn in heading, bank = 0.
constexpr auto lock = heading_pitch_bank_from_object_to_upright(
    object_to_upright(heading_pitch_bank<double>{20_deg, 90_deg, 15_deg}));
static_assert(lock.pitch.value == 90.0 && lock.pitch.unit == angle_unit::degrees);
static_assert(lock.bank.value == 0.0);
static_assert(within_abs(object_to_upright(lock), object_to_upright(heading_pitch_bank<double>{20_deg, 90_deg, 15_deg}), 4e-16));
static_assert(within_abs(lock.heading.radians(), std::numbers::pi * (20.0 - 15.0) / 180.0, 4e-16) ||
              within_abs(lock.heading.radians(), std::numbers::pi * (20.0 + 15.0) / 180.0, 4e-16));
// Canonical ranges: a pitch beyond 90° comes back as heading + 180°, 180° − pitch, bank + 180°.
constexpr auto wrapped = heading_pitch_bank_from_object_to_upright(
    object_to_upright(heading_pitch_bank<double>{10_deg, 100_deg, 0_deg}));
static_assert(within_abs(wrapped.pitch.radians(), 80 * std::numbers::pi / 180, 4e-16));
static_assert(within_abs(wrapped.heading.radians(), -170 * std::numbers::pi / 180, 4e-16));
static_assert(within_abs(wrapped.bank.degrees(), 180.0, 1e-13));
// Not a rotation: try_ says no.
static_assert(!try_to_euler<intrinsic_xyz>(mat3d{{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}).has_value());
template <euler_order O>
concept makes_angles = requires { typename euler_angles<double, O>; };
static_assert(makes_angles<intrinsic_zxz> &&
              !makes_angles<euler_order{euler_axis::x, euler_axis::x, euler_axis::y, euler_frame::intrinsic}>);
}  // namespace
