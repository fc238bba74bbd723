// cxform — view volumes and their clip matrices (book §6.5 perspective projection, §10.3.2 the
// clip matrix): perspective (field of view, off-centre frustum, infinite far plane, reversed-Z)
// and orthographic view volumes, for OpenGL (z in [−1, 1]) and Direct3D / Vulkan / Metal
// (z in [0, 1]) depth, left- or right-handed camera space, in the row-vector convention.
// Not projection.hpp: that is the book's §5.3 orthographic projection onto a plane (a 3×3
// linear transform); these are 4×4 maps of a view volume onto the canonical clip volume.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <concepts>
#include <limits>
#include <optional>
#include <type_traits>

#include "angle.hpp"
#include "config.hpp"
#include "detail/preconditions.hpp"
#include "mat.hpp"
#include "scalar.hpp"

/// A perspective view volume's near plane distance is not > 0 (or not finite).
CXFORM_DECLARE_VIOLATION(near_must_be_positive)
/// A view volume's far plane is not beyond its near plane (far <= near, or NaN).
CXFORM_DECLARE_VIOLATION(far_must_exceed_near)
/// A perspective's aspect ratio (width / height) is not > 0 and finite.
CXFORM_DECLARE_VIOLATION(aspect_must_be_positive)
/// A perspective's vertical field of view is not in (0°, 180°).
CXFORM_DECLARE_VIOLATION(field_of_view_must_be_in_0_180)
/// A view volume's left == right or bottom == top (or a bound is not finite).
CXFORM_DECLARE_VIOLATION(view_volume_must_have_extent)

CXFORM_FP_BEGIN

namespace cxform {

/// Which way camera space looks. left: +z forward, +y up, +x right (the book, Direct3D);
/// right: −z forward, +y up, +x right (OpenGL, glTF, Vulkan and Metal samples).
enum class handedness { left, right };

/// The depth range of normalised device coordinates: OpenGL's z in [−1, 1], or the z in [0, 1]
/// of Direct3D, Vulkan and Metal.
enum class depth_range { negative_one_to_one, zero_to_one };

/// A clip-space convention: camera-space handedness, NDC depth range, and reversed-Z (near plane
/// to depth 1, far plane to 0 or −1: better depth precision with a floating-point depth buffer).
/// Vulkan's clip y points down: use `vulkan` and negate row 1 (m[1][1] *= −1) or flip the viewport.
struct clip_convention {
    handedness hand = handedness::right;
    depth_range depth = depth_range::negative_one_to_one;
    bool reversed_z = false;
    friend constexpr bool operator==(const clip_convention&, const clip_convention&) noexcept = default;
};

/// OpenGL: right-handed camera, z in [−1, 1] (gluPerspective, glm::perspectiveRH_NO).
inline constexpr clip_convention opengl{handedness::right, depth_range::negative_one_to_one, false};
/// Direct3D: left-handed camera (the book's), z in [0, 1] (XMMatrixPerspectiveFovLH).
inline constexpr clip_convention direct3d{handedness::left, depth_range::zero_to_one, false};
/// Vulkan / Metal with a right-handed camera, z in [0, 1] (glm::perspectiveRH_ZO).
inline constexpr clip_convention vulkan{handedness::right, depth_range::zero_to_one, false};
/// Metal: as vulkan (its NDC y points up, so no flip is needed there).
inline constexpr clip_convention metal = vulkan;

/// The same convention with reversed-Z.
[[nodiscard]] constexpr clip_convention reversed(clip_convention c) noexcept {
    c.reversed_z = !c.reversed_z;
    return c;
}

namespace detail {
// Depth d > 0 in front of the camera is z (left-handed) or −z (right-handed): s = ±1.
template <class T>
constexpr T depth_sign(const clip_convention& c) noexcept {
    return c.hand == handedness::left ? T(1) : T(-1);
}

// z_ndc = A + B / d maps d = n, f to the convention's near and far depths.
template <class T>
struct depth_map {
    T a;
    T b;
};
template <class T>
constexpr depth_map<T> perspective_depth(T n, T f, const clip_convention& c) noexcept {
    const T fn = f - n;
    if (c.depth == depth_range::zero_to_one) {
        return c.reversed_z ? depth_map<T>{-n / fn, (n * f) / fn} : depth_map<T>{f / fn, -(n * f) / fn};
    }
    return c.reversed_z ? depth_map<T>{-(f + n) / fn, T(2) * (n * f) / fn}
                        : depth_map<T>{(f + n) / fn, -T(2) * (n * f) / fn};
}
template <class T>
constexpr depth_map<T> infinite_depth(T n, const clip_convention& c) noexcept {
    if (c.depth == depth_range::zero_to_one) return c.reversed_z ? depth_map<T>{T(0), n} : depth_map<T>{T(1), -n};
    return c.reversed_z ? depth_map<T>{T(-1), T(2) * n} : depth_map<T>{T(1), T(-2) * n};
}

template <class T>
constexpr bool positive_finite(T x) noexcept {
    return x > T(0) && x <= (std::numeric_limits<T>::max)();
}
template <class T>
constexpr bool distinct_finite(T a, T b) noexcept {
    return is_finite(a) && is_finite(b) && (a < b || b < a);
}

// The perspective clip matrix from x and y scales and offsets (x_ndc = sx x/d + ox) and a depth
// map; row vectors: (x, y, z, 1) M = (x_c, y_c, z_c, w_c) with w_c = d.
template <class T>
constexpr mat<T, 4, 4> perspective_matrix(T sx, T sy, T ox, T oy, depth_map<T> z,
                                          const clip_convention& c) noexcept {
    const T s = depth_sign<T>(c);
    return {{{sx, T(0), T(0), T(0)},
             {T(0), sy, T(0), T(0)},
             {s * ox, s * oy, s * z.a, s},
             {T(0), T(0), z.b, T(0)}}};
}

template <class T>
constexpr bool fov_ok(const angle<T>& fov_y) noexcept {
    const T deg = fov_y.degrees();
    return deg > T(0) && deg < T(180);
}
}  // namespace detail

/// The perspective clip matrix of a symmetric view frustum (book §6.5 and §10.3.2; gluPerspective
/// / XMMatrixPerspectiveFov): vertical field of view fov_y, aspect = width / height, near and far
/// plane distances n < f in front of the camera, for row vectors: (x, y, z, 1) * M is the clip
/// position, NDC = its xyz / w. The zoom is cot(fov_y / 2) vertically and that / aspect
/// horizontally; depth per the convention (OpenGL [−1, 1], Direct3D/Vulkan/Metal [0, 1],
/// reversed-Z swaps the ends). GLM and Eigen (column vectors) hold its transpose.
/// Exact: fov_y = 90° gives zoom 1. Preconditions (named compile errors in a constant expression):
/// 0° < fov_y < 180° (`field_of_view_must_be_in_0_180`), aspect > 0 (`aspect_must_be_positive`),
/// n > 0 (`near_must_be_positive`), f > n (`far_must_exceed_near`). Untrusted: try_perspective.
/// Accuracy: each entry within 2 ulp of the exact value for the given inputs (zoom: 1.5 ulp).
template <std::floating_point T>
[[nodiscard]] constexpr mat<T, 4, 4> perspective(const angle<T>& fov_y,
                                                 const std::type_identity_t<T>& aspect,
                                                 const std::type_identity_t<T>& n,
                                                 const std::type_identity_t<T>& f,
                                                 const clip_convention& c = opengl) noexcept {
    CXFORM_EXPECTS(detail::fov_ok(fov_y), field_of_view_must_be_in_0_180);
    CXFORM_EXPECTS(detail::positive_finite(aspect), aspect_must_be_positive);
    CXFORM_EXPECTS(detail::positive_finite(n), near_must_be_positive);
    CXFORM_EXPECTS(f > n && f <= (std::numeric_limits<T>::max)(), far_must_exceed_near);
    const auto sc = sincos(angle<T>{fov_y.value * T(0.5), fov_y.unit});
    const T sy = sc.cos / sc.sin;
    return detail::perspective_matrix(sy / aspect, sy, T(0), T(0), detail::perspective_depth(T(n), T(f), c), c);
}

/// perspective(...), or nullopt when a precondition fails.
template <std::floating_point T>
[[nodiscard]] constexpr std::optional<mat<T, 4, 4>> try_perspective(
    const angle<T>& fov_y, const std::type_identity_t<T>& aspect,
    const std::type_identity_t<T>& n, const std::type_identity_t<T>& f,
    const clip_convention& c = opengl) noexcept {
    if (!(detail::fov_ok(fov_y) && detail::positive_finite(aspect) && detail::positive_finite(n) &&
          f > n && f <= (std::numeric_limits<T>::max)()))
        return std::nullopt;
    return perspective(fov_y, aspect, n, f, c);
}

/// The perspective clip matrix with the far plane at infinity (the limit f → ∞ of perspective):
/// depth A + B/d with A = 1, B = −n (z in [0, 1]) or B = −2n ([−1, 1]); reversed-Z A = 0, B = n
/// — the usual pairing with a floating-point depth buffer. Same preconditions as perspective
/// except f. Untrusted: try_perspective_infinite.
template <std::floating_point T>
[[nodiscard]] constexpr mat<T, 4, 4> perspective_infinite(const angle<T>& fov_y,
                                                          const std::type_identity_t<T>& aspect,
                                                          const std::type_identity_t<T>& n,
                                                          const clip_convention& c = opengl) noexcept {
    CXFORM_EXPECTS(detail::fov_ok(fov_y), field_of_view_must_be_in_0_180);
    CXFORM_EXPECTS(detail::positive_finite(aspect), aspect_must_be_positive);
    CXFORM_EXPECTS(detail::positive_finite(n), near_must_be_positive);
    const auto sc = sincos(angle<T>{fov_y.value * T(0.5), fov_y.unit});
    const T sy = sc.cos / sc.sin;
    return detail::perspective_matrix(sy / aspect, sy, T(0), T(0), detail::infinite_depth(T(n), c), c);
}

/// perspective_infinite(...), or nullopt when a precondition fails.
template <std::floating_point T>
[[nodiscard]] constexpr std::optional<mat<T, 4, 4>> try_perspective_infinite(
    const angle<T>& fov_y, const std::type_identity_t<T>& aspect,
    const std::type_identity_t<T>& n, const clip_convention& c = opengl) noexcept {
    if (!(detail::fov_ok(fov_y) && detail::positive_finite(aspect) && detail::positive_finite(n)))
        return std::nullopt;
    return perspective_infinite(fov_y, aspect, n, c);
}

/// The perspective clip matrix of a general (off-centre) frustum: the near-plane window
/// [l, r] × [b, t] at distance n, far plane at f (glFrustum, XMMatrixPerspectiveOffCenter),
/// row vectors. Preconditions: l ≠ r and b ≠ t (`view_volume_must_have_extent`), n > 0, f > n.
template <std::floating_point T>
[[nodiscard]] constexpr mat<T, 4, 4> frustum(const T l, const std::type_identity_t<T>& r,
                                             const std::type_identity_t<T>& b,
                                             const std::type_identity_t<T>& t,
                                             const std::type_identity_t<T>& n,
                                             const std::type_identity_t<T>& f,
                                             const clip_convention& c = opengl) noexcept {
    CXFORM_EXPECTS(detail::distinct_finite(l, T(r)) && detail::distinct_finite(b, t),
                   view_volume_must_have_extent);
    CXFORM_EXPECTS(detail::positive_finite(n), near_must_be_positive);
    CXFORM_EXPECTS(f > n && f <= (std::numeric_limits<T>::max)(), far_must_exceed_near);
    // x_ndc = (2 n x / d − (r + l)) / (r − l): scale 2n/(r − l), offset −(r + l)/(r − l) per d.
    return detail::perspective_matrix(T(2) * n / (r - l), T(2) * n / (t - b), -(r + l) / (r - l),
                                      -(t + b) / (t - b), detail::perspective_depth(T(n), T(f), c), c);
}

/// The clip matrix of an orthographic (parallel) view volume [l, r] × [b, t] × [n, f], depth
/// measured in front of the camera (glOrtho, XMMatrixOrthographicOffCenter), row vectors: affine,
/// w stays 1. n may be ≤ 0 here. Not projection.hpp's projection(normal), which flattens space
/// onto a plane (§5.3): this maps a box onto the canonical view volume. Preconditions: l ≠ r,
/// b ≠ t (`view_volume_must_have_extent`), f > n (`far_must_exceed_near`).
template <std::floating_point T>
[[nodiscard]] constexpr mat<T, 4, 4> orthographic_clip(const T l, const std::type_identity_t<T>& r,
                                                       const std::type_identity_t<T>& b,
                                                       const std::type_identity_t<T>& t,
                                                       const std::type_identity_t<T>& n,
                                                       const std::type_identity_t<T>& f,
                                                       const clip_convention& c = opengl) noexcept {
    CXFORM_EXPECTS(detail::distinct_finite(l, T(r)) && detail::distinct_finite(b, t),
                   view_volume_must_have_extent);
    CXFORM_EXPECTS(is_finite(n) && f > n && f <= (std::numeric_limits<T>::max)(), far_must_exceed_near);
    const T s = detail::depth_sign<T>(c), fn = f - n;
    // z_ndc = A d + B: [0, 1]: (d − n)/(f − n); [−1, 1]: (2d − f − n)/(f − n); reversed: negated
    // about the range's centre.
    T a, bz;
    if (c.depth == depth_range::zero_to_one) {
        a = c.reversed_z ? T(-1) / fn : T(1) / fn;
        bz = c.reversed_z ? f / fn : -n / fn;
    } else {
        a = c.reversed_z ? T(-2) / fn : T(2) / fn;
        bz = c.reversed_z ? (f + n) / fn : -(f + n) / fn;
    }
    return {{{T(2) / (r - l), T(0), T(0), T(0)},
             {T(0), T(2) / (t - b), T(0), T(0)},
             {T(0), T(0), s * a, T(0)},
             {-(r + l) / (r - l), -(t + b) / (t - b), bz, T(1)}}};
}

}  // namespace cxform

CXFORM_FP_END
