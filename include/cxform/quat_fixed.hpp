// cxform — quaternion to fixed-point (Q15, Q31, ...) rotation matrix, for firmware: the constant
// or run-time counterpart of CMSIS-DSP's arm_quaternion2rotation_f32 followed by arm_float_to_q15.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <concepts>
#include <type_traits>

#include "cast.hpp"
#include "config.hpp"
#include "fixed.hpp"
#include "mat.hpp"
#include "quat.hpp"

CXFORM_FP_BEGIN

namespace cxform {

/// The rotation matrix of the unit quaternion q in the fixed-point type To (q15, q31, q16_16, ...),
/// for row vectors (v_q15 * to_matrix<q15>(q) rotates like v * to_matrix(q)): to_matrix(q)
/// evaluated in double (long double for long double q; a float q is widened exactly, so its
/// products are exact), then each entry rounded to nearest, ties away from zero, and saturated
/// (cast.hpp): error ≤ 0.5 ulp of To plus the double matrix's ~3·2⁻⁵³, so every entry is the
/// correctly rounded value of the exact matrix of q except in rare near-ties. Q15/Q31 have no +1:
/// an entry of 1 becomes max() = 1 − 2⁻¹⁵ (0x7FFF), −1 is exact. CMSIS-DSP's
/// arm_quaternion2rotation_f32 (q = (w, x, y, z) too) stores the column-vector matrix, the
/// transpose of this one: pOut[3 i + j] == to_matrix(q)[j][i]. Precondition: q unit
/// (`quaternion_must_be_unit`).
template <class To, std::floating_point T>
    requires is_fixed_v<To>
[[nodiscard]] constexpr mat<To, 3, 3> to_matrix(const quat<T>& q) noexcept {
    using W = std::conditional_t<std::is_same_v<T, long double>, long double, double>;
    const quat<W> w{static_cast<W>(q.w), static_cast<W>(q.x), static_cast<W>(q.y), static_cast<W>(q.z)};
    CXFORM_EXPECTS(is_unit(q), quaternion_must_be_unit);
    return cast<To>(detail::quat_to_matrix(w.w, w.x, w.y, w.z));
}

}  // namespace cxform

CXFORM_FP_END
