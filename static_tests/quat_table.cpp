// Compile-cost proof: 4096 quaternion → matrix conversions, and separately 4096 slerps, each in
// ONE constant expression within Clang's default limit of 1,048,576 constexpr steps (256 steps
// per entry, loop and input generation included). Measured (docs/orientation.md): 106,560 steps
// for the conversions, 993,408 for the slerps, by bisecting -fconstexpr-steps on this file with
// -DCXFORM_QUAT_TABLE_ONLY_MATRIX / -DCXFORM_QUAT_TABLE_ONLY_SLERP; steps per call of each
// function: bench/orientation/compile_cost.sh.
#include <array>
#include <cstddef>

#include <cxform/classify.hpp>
#include <cxform/quat.hpp>

namespace {
using namespace cxform;

inline constexpr std::size_t table_size = 4096;

// Unit quaternions without a square root: the inverse stereographic projection of (a, b, c)
// onto the 3-sphere, q = (1 − s, 2a, 2b, 2c) / (1 + s) with s = a² + b² + c², a, b, c multiples
// of 1/8 so that s is exact; each component is one correctly rounded division (|q|² within ~3 ε).
constexpr quatd table_quat(std::size_t i) noexcept {
    const double a = static_cast<double>(static_cast<int>(i % 16) - 8) / 8.0;
    const double b = static_cast<double>(static_cast<int>(i / 16 % 16) - 8) / 8.0;
    const double c = static_cast<double>(static_cast<int>(i / 256) - 8) / 8.0;
    const double s = a * a + b * b + c * c, d = 1.0 + s;
    return {(1.0 - s) / d, (2.0 * a) / d, (2.0 * b) / d, (2.0 * c) / d};
}

#ifndef CXFORM_QUAT_TABLE_ONLY_SLERP
constexpr std::array<mat3d, table_size> matrices = [] {
    std::array<mat3d, table_size> t{};
    for (std::size_t i = 0; i < table_size; ++i) t[i] = to_matrix(table_quat(i));
    return t;
}();
static_assert(is_rotation(matrices[0]) && is_rotation(matrices[1234]) && is_rotation(matrices[4095]));
static_assert(matrices[777] == to_matrix(table_quat(777)));
static_assert(matrices[8 + 16 * 8 + 256 * 8] == identity<double, 3>());  // a = b = c = 0
#endif

#ifndef CXFORM_QUAT_TABLE_ONLY_MATRIX
// Each slerp joins neighbouring table entries at a t that sweeps [0, 1).
constexpr std::array<quatd, table_size> slerps = [] {
    std::array<quatd, table_size> t{};
    for (std::size_t i = 0; i < table_size; ++i)
        t[i] = slerp(table_quat(i), table_quat(4095 - i), static_cast<double>(i) / 4096.0);
    return t;
}();
static_assert(slerps[0] == table_quat(0));
static_assert(is_unit(slerps[1000], 8 * std::numeric_limits<double>::epsilon()));
static_assert(is_unit(slerps[3000], 8 * std::numeric_limits<double>::epsilon()));
#endif
}  // namespace
