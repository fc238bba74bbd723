// Compile-cost proof: 4096 arbitrary-axis rotations built in ONE constant expression, within
// Clang's default limit of 1,048,576 constexpr steps (256 steps per entry, loop and axis included),
// and 20,000 about a fixed axis in another.
// The measured figure is in docs/transforms.md (bisect -fconstexpr-steps on this file).
#include <array>
#include <cstddef>

#include <cxform/classify.hpp>
#include <cxform/rotation.hpp>

namespace {
using namespace cxform;

inline constexpr std::size_t table_size = 4096;

// Unit axes without a square root: the inverse stereographic projection of (a, b), with a and b
// multiples of 1/64 so that a², b² and 1 + a² + b² are exact; each component is then one
// correctly rounded division, and |n|² is within ~2.5 ε of 1.
constexpr vec3d table_axis(std::size_t i) noexcept {
    const double a = static_cast<double>(static_cast<int>(i % 64) - 32) / 16.0;
    const double b = static_cast<double>(static_cast<int>(i / 64) - 32) / 16.0;
    const double d = 1.0 + a * a + b * b;
    return {(1.0 - a * a - b * b) / d, (2.0 * a) / d, (2.0 * b) / d};
}
constexpr double table_angle(std::size_t i) noexcept {  // radians, spread over [−π, π) and beyond
    return (static_cast<double>(i) - 2048.0) * (1.0 / 512.0);
}

constexpr std::array<mat3d, table_size> table = [] {
    std::array<mat3d, table_size> t{};
    for (std::size_t i = 0; i < table_size; ++i) t[i] = rotation(table_axis(i), radians(table_angle(i)));
    return t;
}();

static_assert(is_rotation(table[0]) && is_rotation(table[1234]) && is_rotation(table[4095]));

// 20,000 rotations about one axis in one constant expression, also within the default limit
// (about 48 steps per rotation, loop included: docs/transforms.md).
inline constexpr std::size_t many = 20000;
inline constexpr vec3d fixed_axis{0.6, 0.0, 0.8};
constexpr std::array<mat3d, many> many_rotations = [] {
    std::array<mat3d, many> t{};
    for (std::size_t i = 0; i < many; ++i)
        t[i] = rotation(fixed_axis, radians(6.283185307179586 * static_cast<double>(i) / double(many)));
    return t;
}();
static_assert(many_rotations[0] == identity<double, 3>() && is_rotation(many_rotations[many - 1]));
static_assert(table[777] == rotation(table_axis(777), radians(table_angle(777))));
static_assert(table[2048] == identity<double, 3>());  // angle 0
}  // namespace
