// cxform — Euler angles: the book's heading-pitch-bank (§8.3) and all 12 axis orders, intrinsic
// or extrinsic, with conversions to and from matrices (§8.7.1, §8.7.2) and quaternions (§8.7.5,
// §8.7.6), in the book's row-vector convention.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <concepts>
#include <cstddef>
#include <optional>

#include "angle.hpp"
#include "config.hpp"
#include "detail/preconditions.hpp"
#include "mat.hpp"
#include "math/inverse_trig.hpp"
#include "math/sqrt.hpp"
#include "math/trig.hpp"
#include "quat.hpp"
#include "rotation.hpp"
#include "scalar.hpp"
#include "vec.hpp"

CXFORM_FP_BEGIN

namespace cxform {

/// A cardinal axis.
enum class euler_axis : unsigned char { x = 0, y = 1, z = 2 };

/// Whether the three rotations of an Euler sequence are about the moving (body) axes — intrinsic:
/// the second about the once-rotated axis, the third about the twice-rotated one — or about the
/// fixed (world) axes — extrinsic. Intrinsic (a, b, c) by (α, β, γ) is extrinsic (c, b, a) by
/// (γ, β, α).
enum class euler_frame : unsigned char { intrinsic, extrinsic };

/// An Euler order: the axes of the first, second and third rotations and their frame. Tait–Bryan
/// orders use three different axes (xyz, yxz, ...); proper Euler orders repeat the first (zxz,
/// ...). A structural type: it is the template argument of euler_angles.
struct euler_order {
    euler_axis first;
    euler_axis second;
    euler_axis third;
    euler_frame frame;
    friend constexpr bool operator==(const euler_order&, const euler_order&) noexcept = default;
};

/// True for the 12 valid sequences: consecutive axes differ.
[[nodiscard]] constexpr bool is_valid(const euler_order& o) noexcept {
    return o.first != o.second && o.second != o.third;
}
/// True for the proper Euler orders (first axis == third axis).
[[nodiscard]] constexpr bool is_proper_euler(const euler_order& o) noexcept { return o.first == o.third; }

// The 24 named orders: 12 sequences, each intrinsic and extrinsic.
#define CXFORM_DETAIL_EULER_ORDER(a, b, c)                                                     \
    inline constexpr euler_order intrinsic_##a##b##c{euler_axis::a, euler_axis::b, euler_axis::c, \
                                                      euler_frame::intrinsic};                \
    inline constexpr euler_order extrinsic_##a##b##c{euler_axis::a, euler_axis::b, euler_axis::c, \
                                                      euler_frame::extrinsic};
CXFORM_DETAIL_EULER_ORDER(x, y, z)
CXFORM_DETAIL_EULER_ORDER(x, z, y)
CXFORM_DETAIL_EULER_ORDER(y, x, z)
CXFORM_DETAIL_EULER_ORDER(y, z, x)
CXFORM_DETAIL_EULER_ORDER(z, x, y)
CXFORM_DETAIL_EULER_ORDER(z, y, x)
CXFORM_DETAIL_EULER_ORDER(x, y, x)
CXFORM_DETAIL_EULER_ORDER(x, z, x)
CXFORM_DETAIL_EULER_ORDER(y, x, y)
CXFORM_DETAIL_EULER_ORDER(y, z, y)
CXFORM_DETAIL_EULER_ORDER(z, x, z)
CXFORM_DETAIL_EULER_ORDER(z, y, z)
#undef CXFORM_DETAIL_EULER_ORDER

/// Three angles applied in the order Order names: `first` about Order.first, then `second` about
/// Order.second, then `third` about Order.third (moving or fixed axes per Order.frame). Each
/// elementary rotation is the book's (rotation_x/y/z, the same sense as rotation(axis, θ)), so
/// for row vectors the matrix is R₁(first) R₂(second) R₃(third) for an extrinsic order and
/// R₃(third) R₂(second) R₁(first) for an intrinsic one; a column-vector library (Eigen's
/// EulerAngles, glm::eulerAngleXYZ) holds the transpose. E.g. `euler_angles<double,
/// intrinsic_zyx>{yaw, pitch, roll}` is aerospace yaw-pitch-roll (DirectXMath's RollPitchYaw is
/// intrinsic_yxz: yaw about y, pitch about x, roll about z — the book's heading-pitch-bank).
template <std::floating_point T, euler_order Order>
    requires(is_valid(Order))
struct euler_angles {
    using value_type = T;
    static constexpr euler_order order = Order;
    /// Also a 3×3 matrix_like (its to_matrix): usable as a pipeline step or a matrix operand.
    static constexpr std::size_t row_count = 3;
    static constexpr std::size_t col_count = 3;
    angle<T> first;
    angle<T> second;
    angle<T> third;

    /// to_matrix(*this).
    [[nodiscard]] constexpr mat<T, 3, 3> dense() const noexcept;
};

namespace detail {
template <class T>
constexpr mat<T, 3, 3> axis_rotation(euler_axis a, const angle<T>& th) noexcept {
    if (a == euler_axis::x) return dense(rotation_x(th));
    if (a == euler_axis::y) return dense(rotation_y(th));
    return dense(rotation_z(th));
}
template <class T>
constexpr quat<T> axis_quat(euler_axis a, const angle<T>& th) noexcept {
    const auto sc = sincos(angle<T>{th.value * T(0.5), th.unit});
    if (a == euler_axis::x) return {sc.cos, sc.sin, T(0), T(0)};
    if (a == euler_axis::y) return {sc.cos, T(0), sc.sin, T(0)};
    return {sc.cos, T(0), T(0), sc.sin};
}

// atan2(y, x) as an angle, in degrees and exact when one argument is exactly 0 (a multiple of
// 90°, what the cardinal entries of a matrix of quarter turns give), in radians otherwise; in
// (−180°, 180°] (atan2's −π for y = −0 becomes +180°).
template <class T>
constexpr angle<T> exact_atan2(T y, T x) noexcept {
    const bool y0 = y <= T(0) && y >= T(0), x0 = x <= T(0) && x >= T(0);
    if (y0 && x0) return degrees(T(0));
    if (y0) return degrees(x > T(0) ? T(0) : T(180));
    if (x0) return degrees(y > T(0) ? T(90) : T(-90));
    return radians(cxform::atan2(y, x));
}
// −a, kept in (−180°, 180°] (−180° becomes 180°); 0 stays +0.
template <class T>
constexpr angle<T> negated(const angle<T>& a) noexcept {
    if (a.unit == angle_unit::degrees && a.value >= T(180)) return a;
    if (a.value <= T(0) && a.value >= T(0)) return {T(0), a.unit};
    return -a;
}

template <class T>
struct three_angles {
    angle<T> a;
    angle<T> b;
    angle<T> c;
};

// The intrinsic decomposition C = C_i(α) C_j(β) C_k(γ) (column-vector form: the row-vector
// matrix's transpose, C[r][c] = m[c][r]) of a Tait–Bryan (i, j, k) or proper (i, j, i) sequence,
// after Shoemake ("Euler angle conversion", Graphics Gems IV). Formulas for a cyclic (even) frame
// (i, j, k); an odd Tait–Bryan sequence is decomposed by the same formulas and all angles negated
// (a relabelling of axes that reverses handedness), an odd proper one by the same formulas on the
// matrix with axis k reflected (entries with one index k negated), which keeps β ∈ [0°, 180°].
// β from an accurate pair (never asin or acos alone); α from the entries that carry it; γ from
// row j of C_i(α)ᵀ C, which keeps the three angles consistent even close to gimbal lock. At gimbal
// lock (cos β below 2 ε for Tait–Bryan, sin β for proper Euler) γ = 0 and α takes the whole
// remaining turn: the book's choice for heading-pitch-bank (bank = 0).
template <class T>
constexpr three_angles<T> decompose_intrinsic(const mat<T, 3, 3>& m, int i, int j, bool proper) noexcept {
    const int k = 3 - i - j;
    const bool odd = (i + 1) % 3 != j;
    const bool flip_k = proper && odd;
    auto C = [&m, k, flip_k](int r, int c) {
        const T e = m.rows[c].elems[r];
        return flip_k && ((r == k) != (c == k)) ? -e : e;
    };
    constexpr T lock = T(2) * std::numeric_limits<T>::epsilon();
    angle<T> alpha, beta, gamma;
    T cg_a, sg_a;  // filled below unless locked
    bool locked;
    if (!proper) {
        // Even: C[i][k] = sβ, C[i][i] = cβ cγ, C[i][j] = −cβ sγ, C[j][k] = −sα cβ, C[k][k] = cα cβ.
        const T cb = cxform::sqrt(CXFORM_MUL(C(i, i), C(i, i)) + CXFORM_MUL(C(i, j), C(i, j)));
        beta = exact_atan2(C(i, k), cb);
        locked = cb <= lock;
        if (!locked) alpha = exact_atan2(-C(j, k), C(k, k));
    } else {
        // Even: C[i][i] = cβ, C[i][j] = sβ sγ, C[i][k] = sβ cγ, C[j][i] = sα sβ, C[k][i] = −cα sβ.
        const T sb = cxform::sqrt(CXFORM_MUL(C(i, j), C(i, j)) + CXFORM_MUL(C(i, k), C(i, k)));
        beta = exact_atan2(sb, C(i, i));
        locked = sb <= lock;
        if (!locked) alpha = exact_atan2(C(j, i), -C(k, i));
    }
    if (locked) {
        // γ = 0: C = C_i(α) C_j(β) with C[j][j] = cos α, C[k][j] = sin α in both kinds.
        alpha = exact_atan2(C(k, j), C(j, j));
        gamma = degrees(T(0));
    } else {
        // Row j of C_i(α)ᵀ C is cα C[j] + sα C[k]; it equals row j of C_j(β) C_k(γ), (sγ, cγ, 0)
        // in (i, j, k) order, or of C_j(β) C_i(γ), (0, cγ, −sγ).
        const auto sc = sincos(alpha);
        const T ca = sc.cos, sa = sc.sin;
        cg_a = CXFORM_MUL(ca, C(j, j)) + CXFORM_MUL(sa, C(k, j));
        sg_a = proper ? -(CXFORM_MUL(ca, C(j, k)) + CXFORM_MUL(sa, C(k, k)))
                      : CXFORM_MUL(ca, C(j, i)) + CXFORM_MUL(sa, C(k, i));
        gamma = exact_atan2(sg_a, cg_a);
    }
    if (odd && !proper) return {negated(alpha), negated(beta), negated(gamma)};
    return {alpha, beta, gamma};
}

// The order as an intrinsic sequence (first, second, third axis indices and the angles' order).
template <class T, euler_order O>
constexpr three_angles<T> to_intrinsic_angles(const euler_angles<T, O>& e) noexcept {
    if constexpr (O.frame == euler_frame::intrinsic) return {e.first, e.second, e.third};
    else return {e.third, e.second, e.first};
}
}  // namespace detail

/// The rotation matrix of Euler angles, for row vectors (book §8.7.1): for an intrinsic order
/// R_third(third) R_second(second) R_first(first), for an extrinsic one R_first(first)
/// R_second(second) R_third(third), each factor the book's cardinal rotation (so multiples of 90°
/// in degrees or turns give exact 0 and ±1).
template <std::floating_point T, euler_order O>
[[nodiscard]] constexpr mat<T, 3, 3> to_matrix(const euler_angles<T, O>& e) noexcept {
    const auto r1 = detail::axis_rotation(O.first, e.first), r2 = detail::axis_rotation(O.second, e.second),
               r3 = detail::axis_rotation(O.third, e.third);
    if constexpr (O.frame == euler_frame::intrinsic) return r3 * r2 * r1;
    else return r1 * r2 * r3;
}

template <std::floating_point T, euler_order Order>
    requires(is_valid(Order))
constexpr mat<T, 3, 3> euler_angles<T, Order>::dense() const noexcept {
    return to_matrix(*this);
}

/// The unit quaternion of Euler angles (book §8.7.5): the product of the three axis quaternions
/// [cos(θ/2), sin(θ/2) axis], q₁ q₂ q₃ for intrinsic orders (q₃ q₂ q₁ for extrinsic), the same
/// rotation as to_matrix(e). Exact for multiples of 180°; quarter turns give the rounded √½.
template <std::floating_point T, euler_order O>
[[nodiscard]] constexpr quat<T> to_quat(const euler_angles<T, O>& e) noexcept {
    const quat<T> q1 = detail::axis_quat(O.first, e.first), q2 = detail::axis_quat(O.second, e.second),
                  q3 = detail::axis_quat(O.third, e.third);
    if constexpr (O.frame == euler_frame::intrinsic) return q1 * q2 * q3;
    else return q3 * q2 * q1;
}

/// The Euler angles in order O of a rotation matrix (row vectors; book §8.7.2 generalised), in the
/// canonical ranges: for Tait–Bryan orders the middle angle in [−90°, 90°] and the others in
/// (−180°, 180°]; for proper Euler orders the middle angle in [0°, 180°]. Gimbal lock (middle
/// angle ±90° Tait–Bryan, 0° or 180° proper, within 2 ε): the last rotation of the intrinsic
/// sequence is 0 and the first takes the whole remaining turn (the book's bank = 0). An angle
/// that comes out an exact multiple of 90° (an entry exactly 0) is returned in degrees, exactly,
/// so to_matrix(to_euler<O>(m)) == m bit for bit for matrices of quarter turns; others are in
/// radians. Precondition: m a rotation (`matrix_must_be_rotation`). Accuracy: to_matrix of the
/// result within ~8 ε of m per entry (docs/orientation.md, measured).
template <euler_order O, square_matrix_like M>
    requires(is_valid(O) && M::row_count == 3 && std::floating_point<typename M::value_type>)
[[nodiscard]] constexpr euler_angles<typename M::value_type, O> to_euler(const M& m) noexcept {
    using T = typename M::value_type;
    const mat<T, 3, 3> d = dense(m);
    CXFORM_EXPECTS(detail::is_rotation3(d), matrix_must_be_rotation);
    constexpr bool intr = O.frame == euler_frame::intrinsic;
    constexpr euler_axis a = intr ? O.first : O.third, b = O.second;
    const auto r = detail::decompose_intrinsic(d, static_cast<int>(a), static_cast<int>(b), is_proper_euler(O));
    if constexpr (intr) return {r.a, r.b, r.c};
    else return {r.c, r.b, r.a};
}

/// to_euler<O>(m), or nullopt when m is not a rotation.
template <euler_order O, square_matrix_like M>
    requires(is_valid(O) && M::row_count == 3 && std::floating_point<typename M::value_type>)
[[nodiscard]] constexpr std::optional<euler_angles<typename M::value_type, O>> try_to_euler(const M& m) noexcept {
    const mat<typename M::value_type, 3, 3> d = dense(m);
    if (!detail::is_rotation3(d)) return std::nullopt;
    return to_euler<O>(d);
}

/// The Euler angles in order O of a unit quaternion (book §8.7.6), through its matrix (the same
/// canonical ranges and gimbal-lock choice as to_euler of a matrix). Precondition: q unit
/// (`quaternion_must_be_unit`).
template <euler_order O, std::floating_point T>
    requires(is_valid(O))
[[nodiscard]] constexpr euler_angles<T, O> to_euler(const quat<T>& q) noexcept {
    return to_euler<O>(to_matrix(q));
}

/// The book's Euler angles (§8.3): heading about the upright y axis, then pitch about the object's
/// x axis, then bank about the object's z axis (left-handed, +y up, +z forward). Canonical
/// (§8.3.4): heading and bank in (−180°, 180°], pitch in [−90°, 90°]; at gimbal lock
/// (pitch = ±90°) bank = 0.
template <std::floating_point T>
struct heading_pitch_bank {
    using value_type = T;
    angle<T> heading;
    angle<T> pitch;
    angle<T> bank;
};

/// Heading-pitch-bank as the intrinsic y-x-z Euler angles it is.
template <std::floating_point T>
[[nodiscard]] constexpr euler_angles<T, intrinsic_yxz> to_euler_angles(const heading_pitch_bank<T>& e) noexcept {
    return {e.heading, e.pitch, e.bank};
}

/// The book's object-to-upright matrix of heading-pitch-bank (§8.7.1, row vectors):
/// M = B P H = R_z(b) R_x(p) R_y(h) =
///     [ ch cb + sh sp sb    sb cp    −sh cb + ch sp sb ]
///     [ −ch sb + sh sp cb   cb cp    sb sh + ch sp cb  ]
///     [ sh cp               −sp      ch cp             ]
/// (v_upright = v_object M: the object's axes are its rows).
template <std::floating_point T>
[[nodiscard]] constexpr mat<T, 3, 3> object_to_upright(const heading_pitch_bank<T>& e) noexcept {
    return to_matrix(to_euler_angles(e));
}

/// The book's upright-to-object matrix (§8.7.1): the transpose (inverse) of object_to_upright,
/// H⁻¹ P⁻¹ B⁻¹ (v_object = v_upright M).
template <std::floating_point T>
[[nodiscard]] constexpr mat<T, 3, 3> upright_to_object(const heading_pitch_bank<T>& e) noexcept {
    return transpose(object_to_upright(e));
}

/// The object-to-upright quaternion (book §8.7.5): h p b, the product of the heading, pitch and
/// bank quaternions (to_matrix of it is object_to_upright(e)).
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> object_to_upright_quat(const heading_pitch_bank<T>& e) noexcept {
    return to_quat(to_euler_angles(e));
}

/// The upright-to-object quaternion (book §8.7.5): the conjugate of object_to_upright_quat.
template <std::floating_point T>
[[nodiscard]] constexpr quat<T> upright_to_object_quat(const heading_pitch_bank<T>& e) noexcept {
    return conjugate(object_to_upright_quat(e));
}

namespace detail {
template <class T>
constexpr heading_pitch_bank<T> to_hpb(const euler_angles<T, intrinsic_yxz>& e) noexcept {
    return {e.first, e.second, e.third};
}
}  // namespace detail

/// Heading-pitch-bank of an object-to-upright rotation matrix (book §8.7.2: p = asin(−m₂₁), made
/// accurate near ±90° as atan2(−m₂₁, √(m₂₀² + m₂₂²)) — equivalently; h = atan2(m₂₀, m₂₂),
/// b = atan2(m₀₁, m₁₁); gimbal lock: b = 0, h = atan2(−m₀₂, m₀₀)), canonical. Exact multiples of
/// 90° come back in degrees (see to_euler). Precondition: m a rotation (`matrix_must_be_rotation`).
template <square_matrix_like M>
    requires(M::row_count == 3 && std::floating_point<typename M::value_type>)
[[nodiscard]] constexpr heading_pitch_bank<typename M::value_type> heading_pitch_bank_from_object_to_upright(
    const M& m) noexcept {
    return detail::to_hpb(to_euler<intrinsic_yxz>(m));
}

/// Heading-pitch-bank of an upright-to-object rotation matrix (its transpose is object-to-upright).
template <square_matrix_like M>
    requires(M::row_count == 3 && std::floating_point<typename M::value_type>)
[[nodiscard]] constexpr heading_pitch_bank<typename M::value_type> heading_pitch_bank_from_upright_to_object(
    const M& m) noexcept {
    return detail::to_hpb(to_euler<intrinsic_yxz>(transpose(m)));
}

/// Heading-pitch-bank of an object-to-upright unit quaternion (book §8.7.6), canonical.
template <std::floating_point T>
[[nodiscard]] constexpr heading_pitch_bank<T> heading_pitch_bank_from_object_to_upright(const quat<T>& q) noexcept {
    return detail::to_hpb(to_euler<intrinsic_yxz>(q));
}

/// Heading-pitch-bank of an upright-to-object unit quaternion (its conjugate is object-to-upright).
template <std::floating_point T>
[[nodiscard]] constexpr heading_pitch_bank<T> heading_pitch_bank_from_upright_to_object(const quat<T>& q) noexcept {
    return detail::to_hpb(to_euler<intrinsic_yxz>(conjugate(q)));
}

}  // namespace cxform

CXFORM_FP_END
