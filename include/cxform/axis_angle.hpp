// cxform — recovering the angle (2D) and the axis and angle (3D) of a rotation matrix.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <concepts>
#include <type_traits>

#include "angle.hpp"
#include "config.hpp"
#include "mat.hpp"
#include "math/inverse_trig.hpp"
#include "math/sqrt.hpp"
#include "scalar.hpp"
#include "vec.hpp"

CXFORM_FP_BEGIN

namespace cxform {

/// A rotation as a unit axis and an angle in [0, π]: rotation(a.axis, a.angle) rebuilds it.
template <std::floating_point T>
struct axis_angle {
    vec<T, 3> axis;
    ::cxform::angle<T> angle;
};

/// The angle θ ∈ (−π, π] of a 2D rotation matrix R(θ) = [[cos θ, sin θ], [−sin θ, cos θ]]
/// (rotation(θ) round-trips), as atan2(m01 − m10, m00 + m11): both copies of sin and of cos
/// enter, so a matrix that is orthogonal only up to rounding still gives the nearest angle. Any
/// matrix_like 2×2 of floating T; for a matrix that is not a rotation the result means nothing.
template <square_matrix_like M>
    requires(M::row_count == 2 && std::floating_point<typename M::value_type>)
[[nodiscard]] constexpr ::cxform::angle<typename M::value_type> rotation_angle(const M& m) noexcept {
    using T = typename M::value_type;
    const auto d = dense(m);
    const T y = d.rows[0].elems[1] - d.rows[1].elems[0];
    // sin θ = −0 (e.g. from 180°) would give −π: the half-open range (−π, π] wants +π.
    return radians(cxform::atan2(detail::exactly_equal(y, T(0)) ? T(0) : y, d.rows[0].elems[0] + d.rows[1].elems[1]));
}

/// The axis and angle of a 3D rotation matrix in the book's row-vector convention, so that
/// rotation(r.axis, r.angle) ≈ m, with the angle in [0, π] (an angle above π comes back as the
/// opposite axis with 2π − θ). Via the unit quaternion by Shepperd's method: the largest of
/// trace, m00, m11, m22 picks which component to take a square root of, which keeps it accurate
/// near θ = 0 and θ = π alike; θ = 2 atan2(|q_v|, q_w). For the identity (θ = 0)
/// the axis is undefined and comes back as (0, 0, 1); at θ = π the axis sign is arbitrary.
/// Accuracy for a matrix within a few ε of orthogonal: the angle within ~4 ε (absolute), the axis
/// within ~4 ε / sin(θ/2) (it is ill-conditioned as θ → 0). For a non-rotation, meaningless.
template <square_matrix_like M>
    requires(M::row_count == 3 && std::floating_point<typename M::value_type>)
[[nodiscard]] constexpr axis_angle<typename M::value_type> to_axis_angle(const M& m) noexcept {
    using T = typename M::value_type;
    const auto d = dense(m);
    const T m00 = d.rows[0].elems[0], m01 = d.rows[0].elems[1], m02 = d.rows[0].elems[2];
    const T m10 = d.rows[1].elems[0], m11 = d.rows[1].elems[1], m12 = d.rows[1].elems[2];
    const T m20 = d.rows[2].elems[0], m21 = d.rows[2].elems[1], m22 = d.rows[2].elems[2];
    const T tr = m00 + m11 + m22;
    // 4 q_w² = 1 + tr, 4 q_x² = 1 + m00 − m11 − m22, ...; with R(n, θ) in this convention
    // m12 − m21 = 2 n_x sin θ = 4 q_w q_x, m01 + m10 = 4 q_x q_y, ...
    T qw, qx, qy, qz;
    if (tr >= m00 && tr >= m11 && tr >= m22) {
        const T r = cxform::sqrt(T(1) + tr);  // = 2 q_w ≥ 1
        const T f = T(0.5) / r;                // 1 / (4 q_w)
        qw = T(0.5) * r;
        qx = (m12 - m21) * f;
        qy = (m20 - m02) * f;
        qz = (m01 - m10) * f;
    } else if (m00 >= m11 && m00 >= m22) {
        const T r = cxform::sqrt(T(1) + m00 - m11 - m22);
        const T f = T(0.5) / r;
        qx = T(0.5) * r;
        qw = (m12 - m21) * f;
        qy = (m01 + m10) * f;
        qz = (m02 + m20) * f;
    } else if (m11 >= m22) {
        const T r = cxform::sqrt(T(1) - m00 + m11 - m22);
        const T f = T(0.5) / r;
        qy = T(0.5) * r;
        qw = (m20 - m02) * f;
        qx = (m01 + m10) * f;
        qz = (m12 + m21) * f;
    } else {
        const T r = cxform::sqrt(T(1) - m00 - m11 + m22);
        const T f = T(0.5) / r;
        qz = T(0.5) * r;
        qw = (m01 - m10) * f;
        qx = (m02 + m20) * f;
        qy = (m12 + m21) * f;
    }
    if (qw < T(0)) {  // q and −q are the same rotation; q_w ≥ 0 puts θ in [0, π]
        qw = -qw;
        qx = -qx;
        qy = -qy;
        qz = -qz;
    }
    const T v2 = CXFORM_MUL(qx, qx) + CXFORM_MUL(qy, qy) + CXFORM_MUL(qz, qz);
    if (detail::exactly_equal(v2, T(0))) return {{T(0), T(0), T(1)}, radians(T(0))};  // NaN falls through: NaN out
    const T v = cxform::sqrt(v2);
    // θ/2 = atan2(|q_v|, q_w) ∈ [0, π/2]: no cancellation anywhere in [0, π], and doubling is exact.
    return {{qx / v, qy / v, qz / v}, radians(T(2) * cxform::atan2(v, qw))};
}

}  // namespace cxform

CXFORM_FP_END
