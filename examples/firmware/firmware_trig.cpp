// Run-time trigonometry on the MCU, for an angle known only at run time (a sensor reading, a
// command): cxform::sincos(float) and cxform::atan2(float, float), correctly rounded. On a core
// without a double-precision FPU
// (Cortex-M4F, Cortex-M0) it runs in integer arithmetic, so no soft-double helper is linked
// (tests/firmware checks the object's undefined symbols).
#include <cxform/math.hpp>

#include "tables.hpp"

/// The 2D point (in[0], in[1]) rotated by `angle` radians: v' = v M with the row-vector rotation
/// M = [[cos, sin], [-sin, cos]] (Dunn & Parberry, eq. 5.1).
void fw_rotate_runtime(float angle, const float in[2], float out[2]) {
    const cxform::sincos_result<float> sc = cxform::sincos(angle);
    out[0] = in[0] * sc.cos - in[1] * sc.sin;
    out[1] = in[0] * sc.sin + in[1] * sc.cos;
}

/// The heading of the vector (x, y) in radians, in [-pi, pi] (a magnetometer's or a joystick's
/// reading): atan2 in integer arithmetic on such a core, its rare 192-bit accurate path included.
float fw_heading_runtime(float y, float x) {
    return cxform::atan2(y, x);
}
