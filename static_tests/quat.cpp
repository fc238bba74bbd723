// static_assert suite for <cxform/quat.hpp>: quaternions (book §8.5) and their conversions
// (§8.7.3, §8.7.4), exact cases first.
#include <numbers>

#include <cxform/approx.hpp>
#include <cxform/quat.hpp>
#include <cxform/rotation.hpp>

namespace {
using namespace cxform;
using namespace cxform::literals;

// Quarter and half turns about the cardinal axes: exact matrices, bit-for-bit round trips, for
// float, double and long double; composition in the row-vector order.
template <class T>
constexpr bool cardinal_turns_exact() {
    const vec<T, 3> ex{T(1), T(0), T(0)}, ey{T(0), T(1), T(0)}, ez{T(0), T(0), T(1)};
    const vec<T, 3> axes[3] = {ex, ey, ez};
    for (int a = 0; a < 3; ++a)
        for (int k = -4; k <= 4; ++k) {
            const angle<T> th = degrees(T(90 * k));
            const auto q = to_quat(axes[a], th);
            const mat<T, 3, 3> r = a == 0 ? dense(rotation_x(th))
                                   : a == 1 ? dense(rotation_y(th))
                                            : dense(rotation_z(th));
            if (!(to_matrix(q) == r)) return false;          // exact 0 and ±1
            if (!(to_matrix(-q) == r)) return false;         // q and −q: the same matrix
            const auto back = to_quat(r);
            if (!(back == q || back == -q)) return false;    // bit for bit, up to sign
            if (back.w < T(0)) return false;                 // canonical sign
        }
    // x then y (row vectors: Rx * Ry) is the quaternion qy * qx, still exact.
    const auto qx = to_quat(ex, degrees(T(90))), qy = to_quat(ey, degrees(T(90)));
    if (!(to_matrix(then(qx, qy)) == dense(rotation_x(degrees(T(90))) * rotation_y(degrees(T(90))))))
        return false;
    return true;
}
static_assert(cardinal_turns_exact<float>());
static_assert(cardinal_turns_exact<double>());
static_assert(cardinal_turns_exact<long double>());

// Exact values: the half turn about x is [0, x̂]; the quarter turn has w == z == √½ rounded.
static_assert(to_quat(vec3d{1, 0, 0}, 180_deg) == quatd{0, 1, 0, 0});
static_assert(to_quat(vec3d{0, 0, 1}, 90_deg) == quatd{std::numbers::sqrt2 / 2, 0, 0, std::numbers::sqrt2 / 2});
static_assert(to_quat(vec3d{0, 1, 0}, 60_deg).w == std::numbers::sqrt3 / 2);  // cos 30°
static_assert(to_quat(vec3d{0, 1, 0}, 60_deg).y == 0.5);                       // sin 30° exactly
static_assert(to_quat(identity<double, 3>()) == quat_identity<double>());
static_assert(to_matrix(quat_identity<double>()) == identity<double, 3>());

// Product, conjugate, inverse, identity.
constexpr quatd i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1};
static_assert(i * j == k && j * k == i && k * i == j);       // Hamilton: ij = k
static_assert(j * i == -k);
static_assert(i * i == quatd{-1, 0, 0, 0});
static_assert(conjugate(quatd{1, 2, 3, 4}) == quatd{1, -2, -3, -4});
static_assert(inverse(quatd{0, 0, 2, 0}) == quatd{0, 0, -0.5, 0});
static_assert(quatd{1, 2, 3, 4} * inverse(quatd{1, 2, 3, 4}) == quat_identity<double>() ||
              within_abs(to_vec(quatd{1, 2, 3, 4} * inverse(quatd{1, 2, 3, 4})), vec4d{1, 0, 0, 0}, 4e-16));
static_assert(magnitude(quatd{1, 2, 2, 4}) == 5.0);
static_assert(dot(quatd{1, 2, 3, 4}, quatd{5, 6, 7, 8}) == 70.0);
static_assert(normalize(quatd{0, 3, 0, 4}) == quatd{0, 0.6, 0, 0.8});
static_assert(!try_normalize(quatd{0, 0, 0, 0}).has_value());
static_assert(is_unit(quatd{0.5, 0.5, 0.5, 0.5}) && !is_unit(quatd{1, 1, 0, 0}));

// The rotation sense matches rotation(n, θ) and the vector form.
constexpr vec3d n{2.0 / 3.0, -1.0 / 3.0, 2.0 / 3.0};
static_assert(within_abs(to_matrix(to_quat(n, 40_deg)), rotation(n, 40_deg), 4e-16));
static_assert(within_abs(rotate(vec3d{1, 2, 3}, to_quat(n, 40_deg)), vec3d{1, 2, 3} * rotation(n, 40_deg), 2e-15));
static_assert(rotate(vec3d{1, 0, 0}, to_quat(vec3d{0, 0, 1}, 90_deg)) == vec3d{0, 1, 0} ||
              within_abs(rotate(vec3d{1, 0, 0}, to_quat(vec3d{0, 0, 1}, 90_deg)), vec3d{0, 1, 0}, 4e-16));

// Difference: a, then difference(a, b), is b.
constexpr auto qa = to_quat(n, 40_deg), qb = to_quat(vec3d{0, 0, 1}, 75_deg);
static_assert(within_abs(to_matrix(qa) * to_matrix(difference(qa, qb)), to_matrix(qb), 1e-15));
static_assert(same_rotation(difference(qa, qb) * qa, qb));

// Axis-angle both ways.
static_assert(within_abs(to_axis_angle(to_quat(n, 40_deg)).angle.radians(), 40 * std::numbers::pi / 180, 4e-16));
static_assert(within_abs(to_axis_angle(to_quat(n, 40_deg)).axis, n, 4e-16));
static_assert(to_axis_angle(quat_identity<double>()).axis == vec3d{0, 0, 1});
static_assert(within_abs(to_axis_angle(-to_quat(n, 40_deg)).axis, n, 4e-16));  // −q: same rotation

// log, exp, pow.
static_assert(within_abs(to_vec(log(to_quat(n, 60_deg))), vec4d{0, n[0] * std::numbers::pi / 6,
                                                                 n[1] * std::numbers::pi / 6, n[2] * std::numbers::pi / 6}, 4e-16));
static_assert(within_abs(to_vec(exp(log(qa))), to_vec(qa), 4e-16));
static_assert(log(quat_identity<double>()) == quatd{0, 0, 0, 0});
static_assert(exp(quatd{0, 0, 0, 0}) == quat_identity<double>());
static_assert(within_abs(to_vec(pow(to_quat(n, 60_deg), 0.5)), to_vec(to_quat(n, 30_deg)), 4e-16));
static_assert(within_abs(to_vec(pow(qa, 1.0)), to_vec(qa), 4e-16));
static_assert(pow(qa, 0.0) == quat_identity<double>());

// slerp: exact endpoints, the shorter arc, constant speed, unit length.
static_assert(slerp(qa, qb, 0.0) == qa && slerp(qa, qb, 1.0) == qb);
static_assert(slerp(qa, -qb, 1.0) == qb);                          // shorter arc: ±b
static_assert(slerp(qa, qa, 0.5) == qa);
constexpr auto z0 = quat_identity<double>(), z90 = to_quat(vec3d{0, 0, 1}, 90_deg);
static_assert(within_abs(to_vec(slerp(z0, z90, 1.0 / 3)), to_vec(to_quat(vec3d{0, 0, 1}, 30_deg)), 4e-16));
static_assert(within_abs(to_vec(slerp(z0, to_quat(vec3d{0, 0, 1}, 180_deg), 0.5)), to_vec(z90), 4e-16));
static_assert(within_abs(to_vec(slerp(z0, to_quat(vec3d{0, 0, 1}, radians(1e-9)), 0.5)),
                         to_vec(to_quat(vec3d{0, 0, 1}, radians(5e-10))), 2e-16));
static_assert(is_unit(slerp(qa, qb, 0.3), 4 * std::numeric_limits<double>::epsilon()));
static_assert(nlerp(qa, qb, 0.0) == qa && nlerp(qa, qb, 1.0) == qb);
static_assert(same_rotation(nlerp(z0, to_quat(vec3d{0, 0, 1}, 180_deg), 0.5), z90));

// Untrusted input.
static_assert(!try_to_quat(mat3d{{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}).has_value());  // reflection
static_assert(!try_to_quat(mat3d{{{2, 0, 0}, {0, 1, 0}, {0, 0, 1}}}).has_value());   // scale
static_assert(!try_to_matrix(quatd{0, 0, 0, 0}).has_value());
static_assert(try_to_matrix(quatd{0, 0, 0, 2}) == to_matrix(quatd{0, 0, 0, 1}));
static_assert(!try_to_quat(vec3d{0, 0, 0}, 30_deg).has_value());

// A structural type: usable as a template argument (GCC 12, Clang 19; not Clang 14 for floats).
static_assert(std::is_aggregate_v<quatd> && std::is_trivially_copyable_v<quatd>);
}  // namespace
