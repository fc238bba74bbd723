// Firmware constants computed by the compiler with cxform: a sine table, an IMU mounting
// rotation and a calibration matrix, in float and in fixed point. This header holds the
// constexpr recipes and the extern declarations firmware code includes; firmware_tables.cpp
// defines the tables (constinit / constexpr: read-only data, no start-up code); the host test in
// tests/firmware evaluates the same recipes and compares the bytes.
#pragma once

#include <cstddef>
#include <cstdint>

#include <cxform/angle.hpp>
#include <cxform/cast.hpp>
#include <cxform/fixed.hpp>
#include <cxform/mat.hpp>
#include <cxform/rotation.hpp>
#include <cxform/scale.hpp>
#include <cxform/vec.hpp>

namespace firmware {

/// Entries of the sine tables: one full turn, sin(2π k / 512), k = 0 … 511.
inline constexpr std::size_t sine_table_size = 512;

/// A table of sine values (a struct so that it can be returned from a constexpr function).
template <class T>
struct sine_table {
    T v[sine_table_size];
};

/// sin(k/512 turn) in float. The angle is kept in turns (k/512 is exact), so the quarter points
/// are exactly 0 and ±1 and every entry is within 1 ulp of the exact sine (cxform::sin).
[[nodiscard]] constexpr sine_table<float> make_sine_f32() noexcept {
    sine_table<float> t{};
    for (std::size_t k = 0; k < sine_table_size; ++k)
        t.v[k] = cxform::sin(cxform::turns(static_cast<float>(k) / float(sine_table_size)));
    return t;
}

/// The same table in Q15 (CMSIS q15_t layout: int16), from the double sine rounded once to
/// nearest; sin = +1 saturates to 0x7FFF (Q15 has no +1).
[[nodiscard]] constexpr sine_table<cxform::q15> make_sine_q15() noexcept {
    sine_table<cxform::q15> t{};
    for (std::size_t k = 0; k < sine_table_size; ++k)
        t.v[k] = cxform::cast<cxform::q15>(
            cxform::sin(cxform::turns(static_cast<double>(k) / double(sine_table_size))));
    return t;
}

/// How the IMU is mounted on the board: rotated by 35° about the axis (1, −2, 2)/3 (sensor frame
/// to body frame, row vectors: v_body = v_sensor * M).
template <class T>
[[nodiscard]] constexpr cxform::mat<T, 3, 3> make_imu_mount() noexcept {
    const cxform::vec<T, 3> axis = cxform::normalize(cxform::vec<T, 3>{T(1), T(-2), T(2)});
    return cxform::rotation(axis, cxform::degrees(T(35)));
}

/// Accelerometer calibration: the per-axis gains of the sensor (scale, book §5.2.1) applied
/// before the mounting rotation, v_body = v_raw * S * M. Gains above 1 need Q16.16, not Q15.
template <class T>
[[nodiscard]] constexpr cxform::mat<T, 3, 3> make_calibration() noexcept {
    return cxform::dense(cxform::scale(T(1.0125), T(0.995), T(1.02))) * make_imu_mount<T>();
}

}  // namespace firmware

// The tables in flash (defined in firmware_tables.cpp). C linkage: plain symbol names that C code
// and the object checks can use.
extern "C" {
extern const firmware::sine_table<float> fw_sine_f32;
extern const firmware::sine_table<cxform::q15> fw_sine_q15;
extern const cxform::mat3f fw_imu_mount_f32;
extern const cxform::mat<cxform::q15, 3, 3> fw_imu_mount_q15;
extern const cxform::mat<cxform::q31, 3, 3> fw_imu_mount_q31;
extern const cxform::mat3f fw_calibration_f32;
extern const cxform::mat<cxform::q16_16, 3, 3> fw_calibration_q16_16;

/// Run-time use on the MCU: a raw Q15 accelerometer sample rotated into the body frame with the
/// baked matrix (wide accumulator, as arm_mat_mult_q15).
void fw_imu_to_body_q15(const std::int16_t in[3], std::int16_t out[3]);
/// A sine lookup by phase (the low 9 bits index the table).
float fw_sine_lookup(std::uint32_t phase);
/// Run-time trigonometry (firmware_trig.cpp): the point `in` rotated by `angle` radians.
void fw_rotate_runtime(float angle, const float in[2], float out[2]);
/// Run-time trigonometry (firmware_trig.cpp): the heading of (x, y) in radians.
float fw_heading_runtime(float y, float x);
}
