// static_assert suite for <cxform/quat_fixed.hpp>: quaternion -> Q15/Q31 rotation matrices.
#include <cstdint>

#include <cxform/quat_fixed.hpp>
#include <cxform/rotation.hpp>

namespace {
using namespace cxform;
using namespace cxform::literals;

// A quarter turn about z: exact 0 and ±1 in double; +1 saturates to 0x7FFF in Q15, −1 is exact.
constexpr auto m15 = to_matrix<q15>(to_quat(vec3d{0, 0, 1}, 90_deg));
static_assert(m15[0][0].raw() == 0 && m15[0][1].raw() == 0x7FFF && m15[1][0].raw() == -0x8000);
static_assert(m15[2][2].raw() == 0x7FFF);
// 30° about z: cos 30° = √3/2 rounds to 28378 (as cast<q15>(rotation_z(30_deg))).
static_assert(to_matrix<q15>(to_quat(vec3d{0, 0, 1}, 30_deg)) == cast<q15>(rotation_z(30_deg)));
static_assert(to_matrix<q15>(to_quat(vec3d{0, 0, 1}, 30_deg))[0][0].raw() == 28378);
static_assert(to_matrix<q15>(to_quat(vec3d{0, 0, 1}, 30_deg))[0][1].raw() == 16384);  // sin 30° = 0.5
// Q31 and a float quaternion (widened exactly).
constexpr auto m31 = to_matrix<q31>(to_quat(vec3f{0, 0, 1}, degrees(30.0f)));
// The float quaternion carries float rounding (~6e-8 = 128 Q31 ulps); the Q31 entries are the
// double matrix of that quaternion rounded once.
constexpr bool near(std::int32_t a, std::int32_t b) { return a - b <= 256 && b - a <= 256; }
static_assert(near(m31[0][1].raw(), 1 << 30));           // sin 30°
static_assert(near(m31[0][0].raw(), 1859775393));        // round(2^31 · √3/2)
static_assert(to_matrix<q31>(to_quat(vec3d{0, 0, 1}, 30_deg))[0][0].raw() == 1859775393);
static_assert(to_matrix<q31>(to_quat(vec3d{0, 0, 1}, 30_deg))[0][1].raw() == 1 << 30);
}  // namespace
