// Instantiates the public API of the umbrella header for float, double and long double (and the
// fixed-point types), so that the hygiene cases check the bodies of cxform's templates, not only
// their declarations: a warning, a macro clash or an unqualified call inside a template shows
// only when it is instantiated. Run-time calls, never executed (the TUs are -fsyntax-only), so
// nothing here costs constant-evaluation steps.
#pragma once

#include <cstdint>

#include <cxform/cxform.hpp>

namespace hygiene {

template <class T>
void use_scalar_math(T x, T y) {
    [[maybe_unused]] volatile bool b = cxform::signbit(x) || cxform::is_nan(x) || cxform::is_finite(x);
    [[maybe_unused]] volatile T r = cxform::abs(x) + cxform::copysign(x, y) + cxform::ldexp(x, 3) +
                                    cxform::frexp(x).mantissa + cxform::trunc(x) + cxform::floor(x) +
                                    cxform::ceil(x) + cxform::round(x) + cxform::fmod(x, y) +
                                    cxform::remainder(x, y) + cxform::sqrt(x) + cxform::sin(x) +
                                    cxform::cos(x) + cxform::tan(x) + cxform::sincos(x).sin +
                                    cxform::atan(x) + cxform::atan2(y, x) + cxform::asin(x) +
                                    cxform::acos(x);
    const cxform::angle<T> a = cxform::degrees(x), t = cxform::turns(y), rad = cxform::radians(x);
    [[maybe_unused]] volatile T s = cxform::sin(a) + cxform::cos(t) + cxform::tan(a) +
                                    cxform::sincos(t).cos + cxform::sin(rad) + (a / t) +
                                    (a + t).radians() + (a - t).degrees() + (a * x).value +
                                    cxform::to_radians(a);
    [[maybe_unused]] volatile bool c = a == t || a < t;
    [[maybe_unused]] volatile std::uint64_t u = cxform::ulp_distance(x, y);
    [[maybe_unused]] volatile bool w = cxform::within_ulps(x, y, 4) || cxform::within_abs(x, y, y);
}

template <class T>
void use_transforms(T x, T y, T z) {
    using namespace cxform;
    const vec<T, 3> v{x, y, z}, n{T(0), T(0), T(1)};
    const vec<T, 2> v2{x, y}, n2{T(0), T(1)};
    const angle<T> a = degrees(x);
    [[maybe_unused]] volatile T l = length(v) + length_squared(v) + dot(v, n) + cross(v2, n2);
    [[maybe_unused]] volatile bool f = is_finite(v) || v == n || is_unit_length(v);
    const vec<T, 3> nv = normalize(v) + *try_normalize(v) + cross(v, n) + zero_vec<T, 3>() +
                         unit_vec<T, 3>(0) - v * T(2) / T(3);
    const mat<T, 3, 3> r = rotation(n, a), rz = rotation_z(a);
    const mat<T, 2, 2> r2 = rotation(a);
    const auto sx = rotation_x(a) * rotation_y(a) * rotation_z(a) * scale(x, y, z);
    const mat<T, 3, 3> m = r * rz + sx - transpose(r) * determinant(r) + identity<T, 3>() +
                           inverse(r) + *try_inverse(r) + outer(v, n) + scale(n, x) +
                           *try_scale(n, x) + projection(n) + *try_projection(n) +
                           reflection(n) + *try_reflection(n) + shear_xy(x, y) +
                           *try_rotation(v, a) + projection_xy<T>() + reflection_xz<T>() +
                           uniform_scale<3>(x) + dense(sx) + zero_mat<T, 3, 3>();
    const mat<T, 2, 2> m2 = r2 * scale(x, y) + reflection(n2) + projection(n2) + shear_x(x);
    [[maybe_unused]] const vec<T, 3> out = v * m + m * v + rotate(v, n, a) + column(m, 1) +
                                           v * rz + rz * v + nv;
    [[maybe_unused]] const vec<T, 2> out2 = v2 * m2 + rotate(v2, a);
    [[maybe_unused]] volatile T tr = trace(m) + rotation_angle(m2).value + to_axis_angle(m).angle.value;
    [[maybe_unused]] volatile bool k = is_orthogonal(m) || is_rotation(m) || flips_handedness(m) ||
                                       within_ulps(m, r, 4) || within_abs(m, r, x) || sx == m ||
                                       within_ulps(v, n, 4) || within_abs(v, n, x);
    const affine<T, 3> af = translation(v) * to_affine(m), ai = inverse(af), ri = rigid_inverse(af);
    [[maybe_unused]] const vec<T, 3> p = transform_point(v, af * ai * ri) + transform_direction(v, af);
    [[maybe_unused]] volatile bool rig = is_rigid(af) || try_inverse(af).has_value() ||
                                         try_affine_from_homogeneous(identity<T, 4>()).has_value();
    const point<T, 3> pt{x, y, z};
    const direction<T, 3> d{x, y, z};
    const normal<T, 3> nn{x, y, z};
    [[maybe_unused]] const auto g = (pt * af) - (pt + d * af);
    [[maybe_unused]] const auto tn = transform_normal(nn, af).coords +
                                     apply_normal_matrix(nn, normal_matrix(m)).coords;
    [[maybe_unused]] const auto fx = cast<q15>(m) * cast<q15>(v);
    [[maybe_unused]] const auto fv = cast<q31>(v) * cast<q31>(m) + cast<q31>(v) * cast<q31>(rotation_z(a));
    [[maybe_unused]] const auto dm = d * m;
    [[maybe_unused]] volatile T back = cast<T>(cast<q16_16>(x));
}

inline void use_everything() {
    use_scalar_math<float>(1.5f, 2.5f);
    use_scalar_math<double>(1.5, 2.5);
    use_scalar_math<long double>(1.5L, 2.5L);
    use_transforms<float>(1.0f, 2.0f, 3.0f);
    use_transforms<double>(1.0, 2.0, 3.0);
    use_transforms<long double>(1.0L, 2.0L, 3.0L);
}

}  // namespace hygiene
