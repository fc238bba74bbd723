// cxform — correctly rounded float results: a float function is its double evaluation rounded
// to float, corrected for the few inputs where that double lies so close to a midpoint between
// two floats that it rounds the wrong way (found by checking every float input).
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace cxform::detail {

/// lo <= |x| <= hi for a float x and positive finite lo <= hi, as one unsigned comparison on the
/// encoding (false for NaN): the range tests of the float functions' run-time fast paths, where a
/// select for |x| and two comparisons would cost more than the test is worth.
constexpr bool float_magnitude_within(float x, float lo, float hi) noexcept {
    const std::uint32_t l = __builtin_bit_cast(std::uint32_t, lo);
    return (__builtin_bit_cast(std::uint32_t, x) & 0x7fffffffu) - l <= __builtin_bit_cast(std::uint32_t, hi) - l;
}

/// A float input (bits) whose double evaluation rounds to the wrong float, and the correctly
/// rounded result (bits). Each function's list comes from bench/math/exhaustive_float.sh, which
/// checks all 2^32 inputs against glibc and MPFR (docs/math.md); the result is MPFR's.
struct float_correction {
    std::uint32_t x;
    std::uint32_t result;
};

/// The correctly rounded float of an input whose double evaluation y lies near a float midpoint:
/// the listed result where x is listed, float(y) otherwise (correct there: the exhaustive check
/// found no other input rounding the wrong way).
template <std::size_t N>
constexpr float corrected_float(float x, double y, const std::array<float_correction, N>& list) noexcept {
    const std::uint32_t b = __builtin_bit_cast(std::uint32_t, x);
    for (const float_correction& c : list)
        if (c.x == b) return __builtin_bit_cast(float, c.result);
    return static_cast<float>(y);
}

/// A positive v = hi + lo (|lo| <= ulp(hi) / 2) beside the float midpoint m nearest to hi:
/// `nearer` is float(hi), `farther` the float on m's other side, and `dist` the signed distance
/// v - m counted toward `nearer` (positive: v rounds to `nearer`; negative: to `farther`). Exact
/// when hi and m are within a factor 2 (Sterbenz), i.e. unless v is far below the normal range;
/// its sign is right in every case. For the correctly rounded float of a value known to within
/// an error bound: decided when |dist| exceeds the bound.
struct float_split {
    float nearer, farther;
    double dist;
};
constexpr float_split split_at_midpoint(double hi, double lo) noexcept {
    const float f = static_cast<float>(hi);
    const double fd = static_cast<double>(f);
    const std::uint32_t b = __builtin_bit_cast(std::uint32_t, f);
    const float g = __builtin_bit_cast(float, hi > fd ? b + 1u : b - 1u);
    const double m = (fd + static_cast<double>(g)) * 0.5;  // exact: floats have 24 bits
    return {f, g, fd > m ? (hi - m) + lo : (m - hi) - lo};
}

/// True when v, within `Window` double ulps of f(x) (fewer, strictly), rounds to the same float
/// as f(x) (the run-time fast paths of the float functions): its 29 bits below float precision
/// are more than `Window` from 2^28 (a midpoint), so f(x) lies on the same side of it. For
/// results in the float normal range; about 2 Window / 2^29 of the results are undecided.
template <std::uint32_t Window = 64>
    requires(Window >= 1 && Window <= (1u << 26))
constexpr bool float_rounding_decided(double v) noexcept {
    // The 29 bits at the top of 32 (x86: one lea for the shift and the offset).
    const std::uint32_t low = static_cast<std::uint32_t>(__builtin_bit_cast(std::uint64_t, v)) << 3;
    return low + 8u * Window - 0x80000000u > 16u * Window;  // unsigned: |low - 2^31| > 8 Window
}

}  // namespace cxform::detail

/// float(y) for y, the double evaluation of a float function at x, made correctly rounded by
/// `list` (a std::array<float_correction, N>). Only where y lies within 2 double ulps of a
/// midpoint between two floats — the 29 significand bits below float precision within 2 of
/// 2^28 — can float(y) differ from the correctly rounded float, since y is within 0.6 double ulp
/// of the exact value (docs/math.md): only there is the list searched. A macro, not a call, so
/// that a constant evaluation spends no step on the test (y is named three times: pass a
/// variable). Normal float results; the subnormal range needs no correction (the exhaustive
/// check covers it).
#define CXFORM_DETAIL_FLOAT_RESULT(x, y, list)                                                    \
    ((((__builtin_bit_cast(std::uint64_t, (y)) - 0x0ffffffeu) & 0x1fffffffu) <= 4u)               \
         ? ::cxform::detail::corrected_float((x), (y), (list))                                    \
         : static_cast<float>(y))
