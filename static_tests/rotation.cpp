// static_assert suite for <cxform/rotation.hpp>: rotation (book §5.1).
#include <cxform/approx.hpp>
#include <cxform/classify.hpp>
#include <cxform/rotation.hpp>

namespace {
using namespace cxform;
using namespace cxform::literals;

// Closed-form values (independent of cxform's trig), correctly rounded by the compiler.
constexpr double sqrt3_2 = 0.86602540378443864676372317075294;  // cos 30° = sin 60°
constexpr double sqrt2_2 = 0.70710678118654752440084436210485;  // cos 45° = sin 45°

// The book's matrices, exactly, at the quarter turns.
static_assert(rotation_z(90_deg) == mat3d{{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}});
static_assert(rotation_z(180_deg) == mat3d{{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}});
static_assert(rotation_z(-90_deg) == mat3d{{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}});
static_assert(rotation_z(0_deg) == identity<double, 3>());
static_assert(rotation_x(90_deg) == mat3d{{{1, 0, 0}, {0, 0, 1}, {0, -1, 0}}});
static_assert(rotation_y(90_deg) == mat3d{{{0, 0, -1}, {0, 1, 0}, {1, 0, 0}}});
static_assert(rotation_x(270_deg) == mat3d{{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}});
static_assert(rotation_y(-180_deg) == mat3d{{{-1, 0, 0}, {0, 1, 0}, {0, 0, -1}}});
static_assert(rotation(90_deg) == mat2d{{{0, 1}, {-1, 0}}});
static_assert(rotation(turns(0.5)) == mat2d{{{-1, 0}, {0, -1}}});
static_assert(rotation(vec3d{0, 0, 1}, 90_deg) == rotation_z(90_deg));
static_assert(rotation(vec3d{1, 0, 0}, turns(0.25)) == rotation_x(90_deg));
static_assert(rotation(vec3d{0, 1, 0}, degrees(-450.0)) == rotation_y(-90_deg));
// Basis images for +90° (the book's sense): x̂ ↦ ŷ about z, ŷ ↦ ẑ about x, ẑ ↦ x̂ about y.
static_assert(vec3d{1, 0, 0} * rotation_z(90_deg) == vec3d{0, 1, 0});
static_assert(vec3d{0, 1, 0} * rotation_x(90_deg) == vec3d{0, 0, 1});
static_assert(vec3d{0, 0, 1} * rotation_y(90_deg) == vec3d{1, 0, 0});

// The book's matrices at 30°, 45°, 60°, 120°: each entry within 1 ulp of the closed form.
static_assert(within_ulps(rotation_z(30_deg), mat3d{{{sqrt3_2, 0.5, 0}, {-0.5, sqrt3_2, 0}, {0, 0, 1}}}, 1));
static_assert(within_ulps(rotation_x(45_deg), mat3d{{{1, 0, 0}, {0, sqrt2_2, sqrt2_2}, {0, -sqrt2_2, sqrt2_2}}}, 1));
static_assert(within_ulps(rotation_y(60_deg), mat3d{{{0.5, 0, -sqrt3_2}, {0, 1, 0}, {sqrt3_2, 0, 0.5}}}, 1));
static_assert(within_ulps(rotation(120_deg), mat2d{{{-0.5, sqrt3_2}, {-sqrt3_2, -0.5}}}, 1));
static_assert(rotation_z(30_deg)[0][1] == 0.5 && rotation_y(60_deg)[0][0] == 0.5);

// Structure: the cardinal rotations store 4 entries.
static_assert(std::is_same_v<decltype(rotation_z(30_deg)), rotation_z_mat<double>>);
static_assert(rotation_x_mat<float>::stored_count == 4 && rotation_y_mat<double>::stored_count == 4);

// R(n, θ) equals R_x / R_y / R_z for the cardinal axes, bit for bit, at arbitrary angles.
static_assert(rotation(vec3d{1, 0, 0}, 37_deg) == rotation_x(37_deg));
static_assert(rotation(vec3d{0, 1, 0}, 1.25_rad) == rotation_y(1.25_rad));
static_assert(rotation(vec3d{0, 0, 1}, -200_deg) == rotation_z(-200_deg));
static_assert(rotation(vec3f{0, 0, 1}, degrees(33.0f)) == rotation_z(degrees(33.0f)));

// Orthogonal, det 1, R(θ) R(−θ) = I, inverse = transpose, composition adds angles.
constexpr vec3d n{2.0 / 3.0, -1.0 / 3.0, 2.0 / 3.0};
constexpr auto r = rotation(n, 40_deg);
static_assert(is_rotation(r) && !flips_handedness(r));
static_assert(within_abs(determinant(r), 1.0, 4e-16 * 4));
static_assert(within_abs(r * rotation(n, -40_deg), identity<double, 3>(), 8e-16));
static_assert(within_abs(inverse(r), transpose(r), 8e-16));
static_assert(within_abs(rotation(n, 15_deg) * rotation(n, 25_deg), r, 8e-16));
static_assert(within_abs(rotation_x(10_deg) * rotation_x(20_deg), rotation_x(30_deg), 4e-16));
static_assert(rotation_z(90_deg) * rotation_z(90_deg) == rotation_z(180_deg));
static_assert(within_abs(rotation(25_deg) * rotation(-25_deg), identity<double, 2>(), 4e-16));
static_assert(within_abs(rotation(25_deg) * rotation(35_deg), rotation(60_deg), 4e-16));
static_assert(is_rotation(rotation_y(degrees(77.0f))));
#if CXFORM_LONG_DOUBLE_MATH
static_assert(is_rotation(rotation(vec<long double, 3>{0, 0.6L, 0.8L}, degrees(1.0L))));
#endif
// The axis is fixed; the angle between v and v' about the axis is θ.
static_assert(within_abs(n * r, n, 4e-16));
constexpr vec3d perp = cross(n, vec3d{0, 0, 1});
static_assert(within_abs(dot(perp * r, perp) / dot(perp, perp), cos(40_deg), 4e-16));
// rotate (vector form) agrees with the matrix.
static_assert(within_abs(rotate(vec3d{1, 2, 3}, n, 40_deg), vec3d{1, 2, 3} * r, 2e-15));
static_assert(rotate(vec3d{1, 0, 0}, vec3d{0, 0, 1}, 90_deg) == vec3d{0, 1, 0});
static_assert(rotate(vec2d{1, 0}, 90_deg) == vec2d{0, 1});
static_assert(within_abs(rotate(vec2d{3, -1}, 50_deg), vec2d{3, -1} * rotation(50_deg), 1e-15));

// try_rotation normalises untrusted axes.
static_assert(try_rotation(vec3d{0, 0, 5}, 90_deg).value() == rotation_z(90_deg));
static_assert(within_abs(*try_rotation(vec3d{2, -1, 2}, 40_deg), r, 4e-16));
static_assert(!try_rotation(vec3d{0, 0, 0}, 90_deg));
static_assert(!try_rotation(vec3d{std::numeric_limits<double>::infinity(), 0, 0}, 90_deg));
}  // namespace

// The same properties for every floating element type, with tolerances in that type's ε.
namespace {
template <class T>
constexpr bool rotation_properties() {
    using namespace cxform;
    constexpr T e = std::numeric_limits<T>::epsilon();
    const vec<T, 3> u{T(2) / T(3), T(-1) / T(3), T(2) / T(3)};
    const auto a = degrees(T(40)), b = degrees(T(-75));
    const auto m = rotation(u, a);
    return is_rotation(m) && within_abs(determinant(m), T(1), 24 * e) &&
           within_abs(m * rotation(u, -a), identity<T, 3>(), 24 * e) &&
           within_abs(m * rotation(u, b), rotation(u, degrees(T(-35))), 24 * e) &&
           within_abs(u * m, u, 8 * e) && within_abs(inverse(m), transpose(m), 24 * e) &&
           rotation(vec<T, 3>{0, 0, 1}, a) == rotation_z(a) &&
           rotation(vec<T, 3>{1, 0, 0}, b) == rotation_x(b) &&
           rotation(vec<T, 3>{0, -1, 0}, a) == rotation_y(-a) &&
           rotation_z(degrees(T(90))) == mat<T, 3, 3>{{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}} &&
           rotation(degrees(T(-90))) == mat<T, 2, 2>{{{0, -1}, {1, 0}}} &&
           within_abs(rotate(vec<T, 3>{1, 2, 3}, u, a), vec<T, 3>{1, 2, 3} * m, 32 * e);
}
static_assert(rotation_properties<float>());
static_assert(rotation_properties<double>());
#if CXFORM_LONG_DOUBLE_MATH
static_assert(rotation_properties<long double>());
#endif
}  // namespace

// Angles are typed: a bare number is not an angle, and a double angle does not silently narrow
// into a float rotation (use the float literals, e.g. 30_degf).
namespace {
using namespace cxform::literals;
template <class A>
constexpr bool rotation_z_accepts = requires(A a) { cxform::rotation_z(a); };
template <class V, class A>
constexpr bool rotation_accepts = requires(V v, A a) { cxform::rotation(v, a); };
static_assert(rotation_z_accepts<cxform::angle<double>> && !rotation_z_accepts<double>);
static_assert(rotation_accepts<cxform::vec3d, cxform::angle<double>>);
static_assert(!rotation_accepts<cxform::vec3d, double>);
static_assert(!rotation_accepts<cxform::vec3f, cxform::angle<double>>);
static_assert(cxform::rotation(cxform::vec3f{0, 0, 1}, 90_degf) == cxform::rotation_z(90_degf));
static_assert(cxform::rotation_z(30_degf)[0][1] == 0.5f);
// Integer element types have no rotation (trig needs floating point).
static_assert(!rotation_accepts<cxform::vec<int, 3>, cxform::angle<double>>);
}  // namespace
