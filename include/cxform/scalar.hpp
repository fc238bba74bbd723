// cxform — what an element type must offer, and the contraction-safe product.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <bit>
#include <concepts>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "config.hpp"

namespace cxform {

/// An element type for vec and mat: a regular value type with + - * and unary -, constructible
/// from the integers 0 and 1. float, double, long double, cxform::fixed and counting types model it;
/// algorithms that also need division or ordering say so in their own constraints.
template <class T>
concept scalar = std::regular<T> && requires(const T a, const T b) {
    { a + b } -> std::convertible_to<T>;
    { a - b } -> std::convertible_to<T>;
    { a * b } -> std::convertible_to<T>;
    { -a } -> std::convertible_to<T>;
    T(0);
    T(1);
};

/// A scalar with exact-enough division (needed by normalize, inverse, ...): not an integer type,
/// whose division truncates (inverse(mat<int>) would silently be wrong, or divide by zero).
template <class T>
concept field_scalar = scalar<T> && !std::integral<T> && requires(const T a, const T b) {
    { a / b } -> std::convertible_to<T>;
};

/// An IEEE binary floating-point scalar (float, double, long double).
template <class T>
concept ieee_floating = std::is_floating_point_v<T> && std::numeric_limits<T>::is_iec559;

namespace detail {

/// a == b, the language's ==: for floating point, IEEE equality (a NaN equals nothing, itself
/// included; -0 == +0), no arithmetic, so it is usable on NaN and infinities in constant
/// expressions. The one place cxform compares values for exact equality, where exactly that is
/// meant (special values, exact zeros, exact results): -Wfloat-equal is silenced here and only
/// here, so a user's `-Wfloat-equal -Werror` build stays clean.
template <class T>
[[nodiscard, gnu::always_inline]] constexpr bool exactly_equal(const T& a, const T& b) noexcept {
#if defined(__GNUC__)
#  pragma GCC diagnostic push
#  pragma GCC diagnostic ignored "-Wfloat-equal"
#endif
    return a == b;
#if defined(__GNUC__)
#  pragma GCC diagnostic pop
#endif
}

}  // namespace detail

namespace detail {
// The encoding of float and double as an unsigned integer of the same size, with the sign
// cleared: NaN is above the infinity's encoding, infinities equal it. Integer operations only, so
// the classification holds whatever floating-point flags are in force (-ffinite-math-only lets a
// compiler fold x != x and x < inf away, and Clang 19 then treats the paths as undefined).
template <class T>
inline constexpr bool has_integer_encoding = std::is_same_v<T, float> || std::is_same_v<T, double>;
template <class T>
using encoding_t = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
template <class T>
[[nodiscard, gnu::always_inline]] constexpr encoding_t<T> magnitude_bits(const T& x) noexcept {
    constexpr encoding_t<T> sign = encoding_t<T>(1) << (8 * sizeof(T) - 1);
    return std::bit_cast<encoding_t<T>>(x) & ~sign;
}
template <class T>
inline constexpr encoding_t<T> infinity_bits =
    sizeof(T) == 4 ? encoding_t<T>(0x7f800000u) : encoding_t<T>(0x7ff0000000000000u);
}  // namespace detail

/// True when x is NaN. No arithmetic, so it is usable in constant expressions on NaN and
/// infinities (which Clang's evaluator rejects as arithmetic results); for float and double an
/// integer test of the encoding, so it holds under any floating-point flags.
template <scalar T>
[[nodiscard]] constexpr bool is_nan(const T& x) noexcept {
    if constexpr (detail::has_integer_encoding<T>) {
        return detail::magnitude_bits(x) > detail::infinity_bits<T>;
    } else {
        return !detail::exactly_equal(x, x);
    }
}

/// True when x is neither NaN nor infinite (always true for types without those values); for
/// float and double an integer test of the encoding (see is_nan).
template <scalar T>
[[nodiscard]] constexpr bool is_finite(const T& x) noexcept {
    if constexpr (detail::has_integer_encoding<T>) {
        return detail::magnitude_bits(x) < detail::infinity_bits<T>;
    } else if constexpr (std::numeric_limits<T>::has_infinity) {
        return detail::exactly_equal(x, x) && x <= (std::numeric_limits<T>::max)() &&
               -(std::numeric_limits<T>::max)() <= x;
    } else {
        return detail::exactly_equal(x, x);
    }
}

/// A scalar's exact sum of products, if it has one: `exact_accumulator<T>::type` with
/// `add(a, b)` (+= a·b), `sub(a, b)` (−= a·b) and `result()` (the sum rounded once). dot, cross
/// and the matrix products use it instead of rounding every product and partial sum. Fixed point
/// specializes it (fixed.hpp: the wide accumulator of CMSIS's arm_mat_mult_q15); floating types
/// have none. A customization point: a scalar type declares its own, the matrix machinery
/// above it needs to know nothing of the type.
template <class T>
struct exact_accumulator {};

/// True when T has an exact_accumulator.
template <class T>
concept has_exact_accumulator = requires { typename exact_accumulator<T>::type; };

}  // namespace cxform
