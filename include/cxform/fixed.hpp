// cxform — fixed<Int, FracBits>: a saturating binary fixed-point scalar (Q15, Q31, Q16.16) with
// CMSIS-DSP's rounding, and its exact (wide) accumulator. A scalar type sits below the matrix
// machinery, never above it: dot, cross and every matrix product of fixed values are the generic
// ones (vec.hpp, mat.hpp, structure.hpp, apply.hpp), which use exact_accumulator<fixed>.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <compare>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "config.hpp"
#include "detail/preconditions.hpp"
#include "math/detail/fp.hpp"
#include "scalar.hpp"

CXFORM_FP_BEGIN

namespace cxform {

/// A signed binary fixed-point number: the real value raw() * 2^-FracBits, stored in Int (8, 16
/// or 32 bits). Every operation saturates to [lowest(), max()] instead of wrapping, like the
/// Cortex-M QADD/SSAT instructions and CMSIS-DSP:
///   a + b, a - b, -a   exact, then saturated (-lowest() gives max()).
///   a * b              (a.raw * b.raw) >> FracBits in a wide product: the exact product
///                      truncated toward −∞ (error in (−1, 0] ulp, ulp = 2^-FracBits), then
///                      saturated; only lowest() * lowest() saturates. This is arm_mult_q15 bit
///                      for bit, and arm_mult_q31's Cortex-M0 path (its DSP path, >> 32 then << 1,
///                      also clears the lowest bit).
///   dot, v * M, M * v  the products summed exactly in a wide accumulator, shifted (truncated
///                      toward −∞) once, saturated once: arm_mat_mult_q15's semantics
///                      (see dot below).
/// Construction: fixed(n) for an integer n is n exactly, saturated, so for q15 and q31, which
/// have no +1.0, `T(1)` is max() = 1 − 2^-FracBits (0x7FFF for q15). fixed(x) for a floating x
/// rounds to nearest, ties away from zero, and saturates (see cast.hpp). Ordered and compared by
/// value. Models cxform::scalar (not field_scalar: there is no division), so vec<q15, 3> and
/// mat<q15, 3, 3> work with the core operations. A literal type, usable in constinit/constexpr
/// tables; its layout is exactly one Int (standard layout, trivially copyable), so arrays of it
/// are CMSIS q15_t/q31_t arrays. (Not a structural type: the raw value is private.)
template <std::signed_integral Int, int FracBits>
    requires(sizeof(Int) <= 4 && FracBits >= 0 && FracBits < std::numeric_limits<Int>::digits + 1)
class fixed {
public:
    using rep = Int;
    /// Number of fractional bits: one ulp is 2^-frac_bits.
    static constexpr int frac_bits = FracBits;

    /// Zero.
    constexpr fixed() noexcept = default;

    /// The integer n exactly, saturated to [lowest(), max()] (so q15(1) is max(): 0x7FFF).
    template <std::integral I>
    constexpr explicit fixed(I n) noexcept : raw_(saturate(shift_up(clamp_integer(n)))) {}

    /// The real x rounded to nearest (ties away from zero) and saturated; NaN is the compile error
    /// `value_must_not_be_nan` in a constant expression and 0 at run time. Same as cast<fixed>(x).
    template <std::floating_point F>
    constexpr explicit fixed(F x) noexcept : raw_(from_floating(x)) {}

    /// The fixed-point value with the given raw integer (value raw * 2^-FracBits).
    [[nodiscard]] static constexpr fixed from_raw(Int raw) noexcept {
        fixed f;
        f.raw_ = raw;
        return f;
    }
    /// The raw integer: the value times 2^FracBits.
    [[nodiscard]] constexpr Int raw() const noexcept { return raw_; }

    /// The largest value, (2^(bits−1) − 1) * 2^-FracBits (q15: 0x7FFF = 1 − 2^-15).
    [[nodiscard]] static constexpr fixed(max)() noexcept {
        return from_raw((std::numeric_limits<Int>::max)());
    }
    /// The most negative value, −2^(bits−1) * 2^-FracBits (q15: 0x8000 = −1).
    [[nodiscard]] static constexpr fixed lowest() noexcept {
        return from_raw((std::numeric_limits<Int>::min)());
    }
    /// One ulp, 2^-FracBits.
    [[nodiscard]] static constexpr fixed epsilon() noexcept { return from_raw(Int(1)); }

    /// The value as a floating type: exact for double and long double (at most 32 significant
    /// bits), correctly rounded (to nearest even) for float: the only rounding is the conversion
    /// of raw() to F, the scaling by 2^-FracBits is exact.
    template <std::floating_point F>
    [[nodiscard]] constexpr explicit operator F() const noexcept {
        constexpr F down = F(1) / detail::pow2<F>(FracBits);
        return static_cast<F>(raw_) * down;
    }

    /// Saturating sum, difference and negation (exact when in range).
    [[nodiscard]] friend constexpr fixed operator+(fixed a, fixed b) noexcept {
        return from_raw(saturate(std::int64_t(a.raw_) + std::int64_t(b.raw_)));
    }
    [[nodiscard]] friend constexpr fixed operator-(fixed a, fixed b) noexcept {
        return from_raw(saturate(std::int64_t(a.raw_) - std::int64_t(b.raw_)));
    }
    [[nodiscard]] friend constexpr fixed operator-(fixed a) noexcept {
        return from_raw(saturate(-std::int64_t(a.raw_)));
    }
    [[nodiscard]] friend constexpr fixed operator+(fixed a) noexcept { return a; }
    /// Product truncated toward −∞ to FracBits, then saturated (arm_mult_q15).
    [[nodiscard]] friend constexpr fixed operator*(fixed a, fixed b) noexcept {
        if constexpr (sizeof(Int) <= 2) {
            return from_raw(saturate((std::int32_t(a.raw_) * std::int32_t(b.raw_)) >> FracBits));
        } else {
            return from_raw(saturate((std::int64_t(a.raw_) * std::int64_t(b.raw_)) >> FracBits));
        }
    }
    constexpr fixed& operator+=(fixed o) noexcept { return *this = *this + o; }
    constexpr fixed& operator-=(fixed o) noexcept { return *this = *this - o; }
    constexpr fixed& operator*=(fixed o) noexcept { return *this = *this * o; }

    friend constexpr bool operator==(fixed, fixed) noexcept = default;
    friend constexpr std::strong_ordering operator<=>(fixed, fixed) noexcept = default;

    /// v clamped to Int's range (the SSAT instruction).
    [[nodiscard]] static constexpr Int saturate(std::int64_t v) noexcept {
        constexpr std::int64_t hi = (std::numeric_limits<Int>::max)();
        constexpr std::int64_t lo = (std::numeric_limits<Int>::min)();
        return static_cast<Int>(v > hi ? hi : v < lo ? lo : v);
    }

private:
    // n as int64, clamped to ±2^31 first when I has values int64 cannot hold (uint64 above
    // INT64_MAX would wrap negative). Compared in I itself, which can represent 2^31 whenever it
    // has more than 63 value bits; bool and the character types take the exact branch, so this
    // covers every std::integral (std::cmp_greater does not accept bool and char).
    template <std::integral I>
    static constexpr std::int64_t clamp_integer(I n) noexcept {
        if constexpr (std::numeric_limits<I>::digits <= 63) {
            return static_cast<std::int64_t>(n);  // exact
        } else {
            constexpr std::int64_t limit = std::int64_t(1) << 31;
            if (n > static_cast<I>(limit)) return limit;
            if constexpr (std::is_signed_v<I>) {
                if (n < -static_cast<I>(limit)) return -limit;
            }
            return static_cast<std::int64_t>(n);
        }
    }
    // n * 2^FracBits, clamped first so that it cannot overflow 64 bits.
    static constexpr std::int64_t shift_up(std::int64_t n) noexcept {
        constexpr std::int64_t limit = std::int64_t(1) << 31;
        n = n > limit ? limit : n < -limit ? -limit : n;
        return n * (std::int64_t(1) << FracBits);
    }
    template <class F>
    static constexpr Int from_floating(F x) noexcept {
        if (is_nan(x)) {
            // Chosen behaviour for NaN: not a constant (compile error), 0 at run time.
            if (std::is_constant_evaluated()) ::cxform::violations::value_must_not_be_nan();
            return Int(0);
        }
        // W holds the range bounds max + 1/2 and min − 1/2 exactly: float for a float into at
        // most 16 bits (no double arithmetic on an FPU-less or single-precision MCU), else double
        // (or long double for a long double x).
        using W = std::conditional_t<(sizeof(F) > sizeof(double)), F,
                                     std::conditional_t<(sizeof(F) <= sizeof(float) &&
                                                         sizeof(Int) <= 2), float, double>>;
        constexpr W scale = detail::pow2<W>(FracBits);
        // The bounds scaled down by a power of two (exact), so that the comparisons come before
        // any arithmetic: ±inf and huge x saturate without overflowing.
        constexpr W hi = (W((std::numeric_limits<Int>::max)()) + W(0.5)) / scale;
        constexpr W lo = (W((std::numeric_limits<Int>::min)()) - W(0.5)) / scale;
        const W xw = static_cast<W>(x);  // exact, or x itself
        if (xw >= hi) return (std::numeric_limits<Int>::max)();
        if (xw <= lo) return (std::numeric_limits<Int>::min)();
        const W y = xw * scale;  // exact: a power of two, in range
        // Toward zero, then ties away from zero; t stays within Int because y is inside
        // (min − 1/2, max + 1/2), and the fraction y − t of a binary float is exact.
        auto t = static_cast<std::int32_t>(y);
        const W frac = y - static_cast<W>(t);
        if (frac >= W(0.5)) ++t;
        if (frac <= W(-0.5)) --t;
        return static_cast<Int>(t);
    }

    Int raw_ = 0;
};

/// Q15 (CMSIS q15_t): 16 bits, 15 fractional; range [−1, 1 − 2^-15]; 1.0 saturates to 0x7FFF.
using q15 = fixed<std::int16_t, 15>;
/// Q31 (CMSIS q31_t): 32 bits, 31 fractional; range [−1, 1 − 2^-31]; 1.0 saturates to 0x7FFFFFFF.
using q31 = fixed<std::int32_t, 31>;
/// Q16.16: 32 bits, 16 fractional; range [−32768, 32768 − 2^-16].
using q16_16 = fixed<std::int32_t, 16>;

/// True for every cxform::fixed.
template <class T>
inline constexpr bool is_fixed_v = false;
template <class Int, int F>
inline constexpr bool is_fixed_v<fixed<Int, F>> = true;

namespace detail {

/// Sums products of fixed<Int, F> raw values exactly and returns floor(sum / 2^F), saturated:
/// CMSIS-DSP's arm_mat_mult_q15 (64-bit accumulator in 34.30, one truncating shift, one SSAT).
/// For 32-bit Int the 62-bit products are split at bit F into a high and a low part, each summed
/// in 64 bits, so no sum of up to 2^31 products can overflow (arm_mat_mult_q31 keeps a plain
/// 64-bit sum with one guard bit and wraps; the results agree whenever that one does not wrap).
template <class Int, int F>
struct fixed_accumulator {
    std::int64_t hi = 0;
    std::int64_t lo = 0;

    constexpr void add(Int a, Int b) noexcept {
        if constexpr (sizeof(Int) <= 2) {
            // |a b| <= 2^30: a 32-bit product (one MUL/SMLAL; no __aeabi_lmul call on a
            // Cortex-M0), summed in 64 bits: 2^33 products fit.
            hi += std::int32_t(a) * std::int32_t(b);
        } else {
            const std::int64_t p = std::int64_t(a) * std::int64_t(b);
            hi += p >> F;                                      // floor(p / 2^F)
            lo += p & ((std::int64_t(1) << F) - 1);            // p mod 2^F, in [0, 2^F)
        }
    }
    constexpr void sub(Int a, Int b) noexcept {
        // The negation is applied to the wide product, never to an Int (−lowest() overflows).
        if constexpr (sizeof(Int) <= 2) {
            hi -= std::int32_t(a) * std::int32_t(b);
        } else {
            const std::int64_t p = std::int64_t(a) * std::int64_t(b);
            hi -= p >> F;
            lo -= p & ((std::int64_t(1) << F) - 1);  // lo stays exact; result() floors it
        }
    }
    constexpr void add(fixed<Int, F> a, fixed<Int, F> b) noexcept { add(a.raw(), b.raw()); }
    constexpr void sub(fixed<Int, F> a, fixed<Int, F> b) noexcept { sub(a.raw(), b.raw()); }
    [[nodiscard]] constexpr fixed<Int, F> result() const noexcept {
        if constexpr (sizeof(Int) <= 2) {
            return fixed<Int, F>::from_raw(fixed<Int, F>::saturate(hi >> F));
        } else {
            return fixed<Int, F>::from_raw(fixed<Int, F>::saturate(hi + (lo >> F)));
        }
    }
};

}  // namespace detail

/// fixed point's exact sum of products (see exact_accumulator in scalar.hpp): dot, v * M, M * v,
/// the structured products and cross sum the exact products, then truncate toward −∞ to
/// FracBits and saturate once, as arm_mat_mult_q15 computes each element. Error against the
/// exact real result of the stored values: in (−1, 0] ulp when the result is in range.
template <class Int, int F>
struct exact_accumulator<fixed<Int, F>> {
    using type = detail::fixed_accumulator<Int, F>;
};

}  // namespace cxform

/// numeric_limits for fixed: exact, bounded, no infinity or NaN; epsilon() is one ulp.
template <class Int, int F>
class std::numeric_limits<cxform::fixed<Int, F>> {
    using T = cxform::fixed<Int, F>;

public:
    static constexpr bool is_specialized = true;
    static constexpr bool is_signed = true;
    static constexpr bool is_integer = false;
    static constexpr bool is_exact = true;
    static constexpr bool is_bounded = true;
    static constexpr bool is_modulo = false;
    static constexpr bool has_infinity = false;
    static constexpr bool has_quiet_NaN = false;
    static constexpr bool has_signaling_NaN = false;
    static constexpr int radix = 2;
    static constexpr int digits = std::numeric_limits<Int>::digits;
    static constexpr bool traps = false;
    static constexpr T(min)() noexcept { return T::from_raw(Int(1)); }
    static constexpr T(max)() noexcept { return (T::max)(); }
    static constexpr T lowest() noexcept { return T::lowest(); }
    static constexpr T epsilon() noexcept { return T::epsilon(); }
    static constexpr T round_error() noexcept { return T::epsilon(); }
};

CXFORM_FP_END
