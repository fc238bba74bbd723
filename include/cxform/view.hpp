// cxform — camera placement: look-at, as the book's camera (camera-to-world) and view
// (world-to-camera) transforms, left- and right-handed, in the row-vector convention.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <concepts>
#include <limits>
#include <optional>

#include "affine.hpp"
#include "config.hpp"
#include "detail/preconditions.hpp"
#include "mat.hpp"
#include "math/sqrt.hpp"
#include "perspective.hpp"
#include "scalar.hpp"
#include "vec.hpp"

/// look_at's eye and target are the same point (or not finite): there is no forward direction.
CXFORM_DECLARE_VIOLATION(look_at_eye_equals_target)
/// look_at's up vector is zero or parallel to the forward direction (within √ε): no right axis.
CXFORM_DECLARE_VIOLATION(look_at_up_parallel_to_forward)

CXFORM_FP_BEGIN

namespace cxform {

/// A camera's orthonormal frame in world space: right, up and forward unit vectors and the eye
/// position. forward points at the target; for a left-handed camera (the book's) camera +z is
/// forward, for a right-handed one camera −z is.
template <std::floating_point T>
struct camera_frame {
    vec<T, 3> right;
    vec<T, 3> up;
    vec<T, 3> forward;
    vec<T, 3> eye;
    friend constexpr bool operator==(const camera_frame&, const camera_frame&) noexcept = default;
};

namespace detail {
// The frame, or nullopt with the reason: 1 = eye == target, 2 = up ∥ forward.
template <class T>
struct frame_result {
    camera_frame<T> frame;
    int error;
};
template <class T>
constexpr frame_result<T> make_frame(const vec<T, 3>& eye, const vec<T, 3>& target, const vec<T, 3>& up,
                                     handedness h) noexcept {
    if (!is_finite(eye) || !is_finite(target)) return {{}, 1};
    const auto f = try_normalize(target - eye);
    if (!f) return {{}, 1};
    const auto u = try_normalize(up);
    if (!u) return {{}, 2};
    // Left-handed (D3D, the book): right = up × forward; right-handed (gluLookAt): forward × up.
    const vec<T, 3> c = h == handedness::left ? cross(*u, *f) : cross(*f, *u);
    // |c| = sin of the angle between up and forward: below √ε the right axis is noise.
    if (!(dot(c, c) > std::numeric_limits<T>::epsilon())) return {{}, 2};
    const vec<T, 3> r = c / cxform::sqrt(dot(c, c));
    const vec<T, 3> v = h == handedness::left ? cross(*f, r) : cross(r, *f);
    return {{r, v, *f, eye}, 0};
}
// World-to-camera of a frame: the rigid inverse of the camera-to-world [r; u; ±f; eye].
template <class T>
constexpr affine<T, 3> view_of(const camera_frame<T>& c, handedness h) noexcept {
    const vec<T, 3> z = h == handedness::left ? c.forward : -c.forward;
    return {{{{c.right[0], c.up[0], z[0]}, {c.right[1], c.up[1], z[1]}, {c.right[2], c.up[2], z[2]}}},
            {-dot(c.eye, c.right), -dot(c.eye, c.up), -dot(c.eye, z)}};
}
template <class T>
constexpr camera_frame<T> checked_frame(const vec<T, 3>& eye, const vec<T, 3>& target,
                                        const vec<T, 3>& up, handedness h) noexcept {
    const frame_result<T> r = make_frame(eye, target, up, h);
    CXFORM_EXPECTS(r.error != 1, look_at_eye_equals_target);
    CXFORM_EXPECTS(r.error != 2, look_at_up_parallel_to_forward);
    return r.frame;
}
}  // namespace detail

/// The camera frame looking from eye at target with the given up hint (need not be unit or
/// perpendicular): forward = normalize(target − eye), right = normalize(up × forward) for a
/// left-handed camera, normalize(forward × up) for a right-handed one, up = the completing axis.
/// Preconditions: eye ≠ target (`look_at_eye_equals_target`); up non-zero and not parallel to
/// forward (|û × forward| > √ε, `look_at_up_parallel_to_forward`). Untrusted: try_camera_frame.
template <std::floating_point T>
[[nodiscard]] constexpr camera_frame<T> look_at_frame(const vec<T, 3>& eye, const vec<T, 3>& target,
                                                      const vec<T, 3>& up, handedness h) noexcept {
    return detail::checked_frame(eye, target, up, h);
}

/// look_at_frame(...), or nullopt when eye == target or up is zero or parallel to forward.
template <std::floating_point T>
[[nodiscard]] constexpr std::optional<camera_frame<T>> try_look_at_frame(const vec<T, 3>& eye,
                                                                       const vec<T, 3>& target,
                                                                       const vec<T, 3>& up,
                                                                       handedness h) noexcept {
    const auto r = detail::make_frame(eye, target, up, h);
    if (r.error != 0) return std::nullopt;
    return r.frame;
}

/// The book's camera transform (camera-to-world, "object space" of the camera): rows right, up,
/// camera z (forward for left-handed, −forward for right-handed) and the eye as translation, so
/// camera-space (0, 0, 0) maps to eye and camera +z (left) / −z (right) to forward.
template <std::floating_point T>
[[nodiscard]] constexpr affine<T, 3> camera_to_world(const camera_frame<T>& c, handedness h) noexcept {
    const vec<T, 3> z = h == handedness::left ? c.forward : -c.forward;
    return {{{c.right, c.up, z}}, c.eye};
}

/// The view transform (world-to-camera) of a camera frame: the rigid inverse of camera_to_world
/// (transpose and −eye · axes; no division).
template <std::floating_point T>
[[nodiscard]] constexpr affine<T, 3> world_to_camera(const camera_frame<T>& c, handedness h) noexcept {
    return detail::view_of(c, h);
}

/// Left-handed look-at (XMMatrixLookAtLH, the book's camera): the world-to-camera transform of a
/// camera at eye looking at target, camera +z forward, +y up, +x right; row vectors:
/// transform_point(p, look_at_lh(...)) is p in camera space. As a 4×4, to_homogeneous(...) or use
/// it directly with perspective(..., direct3d): `look_at_lh(e, t, u) * perspective(...)` is the
/// world-to-clip matrix. Preconditions as look_at_frame.
template <std::floating_point T>
[[nodiscard]] constexpr affine<T, 3> look_at_lh(const vec<T, 3>& eye, const vec<T, 3>& target,
                                                const vec<T, 3>& up) noexcept {
    return detail::view_of(detail::checked_frame(eye, target, up, handedness::left), handedness::left);
}

/// Right-handed look-at (gluLookAt, glm::lookAtRH): camera −z forward, +y up, +x right; the
/// transpose of GLM's matrix (GLM uses column vectors). Preconditions as look_at_frame.
template <std::floating_point T>
[[nodiscard]] constexpr affine<T, 3> look_at_rh(const vec<T, 3>& eye, const vec<T, 3>& target,
                                                const vec<T, 3>& up) noexcept {
    return detail::view_of(detail::checked_frame(eye, target, up, handedness::right), handedness::right);
}

/// look_at_lh / look_at_rh chosen by a handedness or a clip_convention's.
template <std::floating_point T>
[[nodiscard]] constexpr affine<T, 3> look_at(const vec<T, 3>& eye, const vec<T, 3>& target,
                                             const vec<T, 3>& up, handedness h) noexcept {
    return detail::view_of(detail::checked_frame(eye, target, up, h), h);
}
template <std::floating_point T>
[[nodiscard]] constexpr affine<T, 3> look_at(const vec<T, 3>& eye, const vec<T, 3>& target,
                                             const vec<T, 3>& up, const clip_convention& c) noexcept {
    return look_at(eye, target, up, c.hand);
}

/// look_at(...), or nullopt for a degenerate camera (eye == target, up zero or ∥ forward).
template <std::floating_point T>
[[nodiscard]] constexpr std::optional<affine<T, 3>> try_look_at(const vec<T, 3>& eye, const vec<T, 3>& target,
                                                                const vec<T, 3>& up, handedness h) noexcept {
    const auto r = detail::make_frame(eye, target, up, h);
    if (r.error != 0) return std::nullopt;
    return detail::view_of(r.frame, h);
}

}  // namespace cxform

CXFORM_FP_END
