// cxform — a 192-bit binary floating-point number in integer arithmetic, for the accurate paths of
// the correctly rounded functions: add, multiply, divide by a small integer, divide, round to
// double or float. Each operation truncates its exact result to 192 bits (relative error below
// 2^-191, unless a subtraction cancels); integers only, so the bits are the same in constant
// evaluation and at run time on every target.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <bit>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "fp.hpp"

CXFORM_FP_BEGIN

namespace cxform::detail {

/// (-1)^neg m 2^(e - 191), m = m[0] 2^128 + m[1] 2^64 + m[2] in [2^191, 2^192): the value lies
/// in [2^e, 2^(e+1)). Zero is m == 0 (any e).
struct wide_float {
    std::uint64_t m[3];
    int e;
    bool neg;
};

/// 1 as a wide_float.
inline constexpr wide_float wide_one{{std::uint64_t(1) << 63, 0, 0}, 0, false};

/// 0 as a wide_float.
inline constexpr wide_float wide_zero{{0, 0, 0}, 0, false};

[[nodiscard]] constexpr bool is_zero(const wide_float& a) noexcept {
    return (a.m[0] | a.m[1] | a.m[2]) == 0;
}

[[nodiscard]] constexpr wide_float operator-(wide_float a) noexcept {
    a.neg = !a.neg;
    return a;
}

/// (-1)^neg N 2^(t - 255) for the 256-bit N = n[0] 2^192 + ... + n[3], normalised and truncated
/// to 192 bits.
[[nodiscard]] constexpr wide_float make_wide(std::uint64_t n0, std::uint64_t n1, std::uint64_t n2,
                                             std::uint64_t n3, int t, bool neg) noexcept {
    std::uint64_t n[4] = {n0, n1, n2, n3};
    int s = 0;
    while (s < 4 && n[0] == 0) {
        n[0] = n[1];
        n[1] = n[2];
        n[2] = n[3];
        n[3] = 0;
        ++s;
    }
    const int b = s == 4 ? 0 : std::countl_zero(n[0]);
    if (b != 0) {
        for (int i = 0; i < 3; ++i) n[i] = (n[i] << b) | (n[i + 1] >> (64 - b));
        n[3] <<= b;
    }
    // N = 0 gives wide_zero from the (zero) limbs, not from a constant: a constant aggregate of
    // zeros becomes a memset call on small cores, which a freestanding image may not have.
    return {{n[0], n[1], n[2]}, s == 4 ? 0 : t - 64 * s - b, s != 4 && neg};
}

/// x exactly (finite x).
template <class T>
    requires(digits<T> <= 64)
[[nodiscard]] constexpr wide_float to_wide(T x) noexcept {
    if (exactly_equal(x, T(0))) return wide_zero;
    const int_decomposition d = decompose(x < T(0) ? -x : x);
    return make_wide(d.m, 0, 0, 0, d.e + 63, x < T(0));
}

/// a + b, within 2^-191 |a + b| + 2^-255 (|a| + |b|) (the alignment's and the result's truncations).
[[nodiscard]] constexpr wide_float operator+(wide_float a, wide_float b) noexcept {
    if (is_zero(b)) return a;
    if (is_zero(a)) return b;
    const bool b_larger = b.e != a.e ? b.e > a.e
                        : b.m[0] != a.m[0] ? b.m[0] > a.m[0]
                        : b.m[1] != a.m[1] ? b.m[1] > a.m[1]
                                           : b.m[2] > a.m[2];
    if (b_larger) {
        const wide_float t = a;
        a = b;
        b = t;
    }
    const int d = a.e - b.e;
    if (d >= 256) return a;
    // B = b.m 2^64 >> d, as four limbs.
    std::uint64_t B[4] = {b.m[0], b.m[1], b.m[2], 0};
    for (int w = d / 64; w > 0; --w) {
        B[3] = B[2];
        B[2] = B[1];
        B[1] = B[0];
        B[0] = 0;
    }
    if (const int s = d % 64; s != 0) {
        for (int i = 3; i > 0; --i) B[i] = (B[i] >> s) | (B[i - 1] << (64 - s));
        B[0] >>= s;
    }
    const std::uint64_t A[4] = {a.m[0], a.m[1], a.m[2], 0};
    std::uint64_t R[4];  // every limb is assigned below (no zeroing: no memset on small cores)
    if (a.neg == b.neg) {
        std::uint64_t carry = 0;
        for (int i = 3; i >= 0; --i) {
            const std::uint64_t s1 = A[i] + B[i];
            const std::uint64_t s2 = s1 + carry;
            carry = (s1 < A[i] ? 1u : 0u) + (s2 < s1 ? 1u : 0u);
            R[i] = s2;
        }
        if (carry != 0)  // one more bit: shift right, top bit set
            return make_wide((R[0] >> 1) | (std::uint64_t(1) << 63), (R[1] >> 1) | (R[0] << 63),
                             (R[2] >> 1) | (R[1] << 63), (R[3] >> 1) | (R[2] << 63), a.e + 1, a.neg);
    } else {
        std::uint64_t borrow = 0;
        for (int i = 3; i >= 0; --i) {
            const std::uint64_t d1 = A[i] - B[i];
            const std::uint64_t d2 = d1 - borrow;
            borrow = (A[i] < B[i] ? 1u : 0u) + (d1 < borrow ? 1u : 0u);
            R[i] = d2;
        }
    }
    return make_wide(R[0], R[1], R[2], R[3], a.e, a.neg);
}

[[nodiscard]] constexpr wide_float operator-(const wide_float& a, const wide_float& b) noexcept {
    return a + -b;
}

/// a b: the exact 384-bit product of the mantissas, truncated. The three products a.m[i] b.m[i]
/// fill disjoint limbs; the other six are added with their carries (no zeroed array: an
/// aggregate of zeros becomes a memset call on small cores).
[[nodiscard]] constexpr wide_float operator*(const wide_float& a, const wide_float& b) noexcept {
    const u128 d2 = mul_wide(a.m[2], b.m[2]), d1 = mul_wide(a.m[1], b.m[1]), d0 = mul_wide(a.m[0], b.m[0]);
    // Little-endian; a.m[i] b.m[j] has weight 2^(64 (4 - i - j)) for its low half.
    std::uint64_t L[7] = {d2.lo, d2.hi, d1.lo, d1.hi, d0.lo, d0.hi, 0};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            if (i == j) continue;
            const u128 p = mul_wide(a.m[i], b.m[j]);
            const int k = 4 - i - j;
            const std::uint64_t lo = L[k] + p.lo, h1 = L[k + 1] + p.hi, h2 = h1 + (lo < p.lo ? 1u : 0u);
            std::uint64_t carry = (h1 < p.hi ? 1u : 0u) + (h2 < h1 ? 1u : 0u);
            L[k] = lo;
            L[k + 1] = h2;
            for (int c = k + 2; carry != 0 && c < 7; ++c) {
                L[c] += carry;
                carry = L[c] == 0 ? 1u : 0u;
            }
        }
    // value = L 2^(a.e + b.e - 382); top 256 bits L[5..2] = L 2^-128.
    return make_wide(L[5], L[4], L[3], L[2], a.e + b.e + 1, a.neg != b.neg);
}

/// a / n for an integer 0 < n < 2^W (W = 16 or 32): 256-bit long division by W-bit digits,
/// truncated. Both widths give the same exact quotient for n < 2^16.
template <int W>
[[nodiscard]] constexpr wide_float divide_by_small(const wide_float& a, std::uint32_t n) noexcept {
    constexpr int per_limb = 64 / W;
    constexpr std::uint64_t digit_mask = (std::uint64_t(1) << W) - 1u;
    using digit_t = std::conditional_t<W == 32, std::uint64_t, std::uint32_t>;
    std::uint64_t q[4];  // each limb shifted in digit by digit (no zeroing: no memset on small cores)
    digit_t rem = 0;
    for (int k = 0; k < 4 * per_limb; ++k) {  // the digits of a.m 2^64, most significant first
        const std::uint64_t limb = k < 3 * per_limb ? a.m[k / per_limb] : 0;
        const int shift = 64 - W * (k % per_limb + 1);
        const digit_t cur = static_cast<digit_t>((rem << W) | static_cast<digit_t>((limb >> shift) & digit_mask));
        const std::uint64_t digit = static_cast<std::uint64_t>(cur / n);
        q[k / per_limb] = k % per_limb == 0 ? digit : (q[k / per_limb] << W) | digit;
        rem = static_cast<digit_t>(cur % n);
    }
    return make_wide(q[0], q[1], q[2], q[3], a.e, a.neg);
}

// 32-bit digits where the target divides 64-bit integers in hardware, 16-bit ones elsewhere
// (32-bit cores: each step a 32-bit division, no library helper); the same bits either way.
#ifndef CXFORM_DETAIL_WIDE_DIGIT_BITS
#  if UINTPTR_MAX > 0xffffffffu
#    define CXFORM_DETAIL_WIDE_DIGIT_BITS 32
#  else
#    define CXFORM_DETAIL_WIDE_DIGIT_BITS 16
#  endif
#endif

/// a / n for an integer 0 < n < 2^16, truncated (divide_by_small).
[[nodiscard]] constexpr wide_float operator/(const wide_float& a, std::uint32_t n) noexcept {
    return divide_by_small<CXFORM_DETAIL_WIDE_DIGIT_BITS>(a, n);
}

/// a rounded to nearest-even T (float or binary64), subnormals and overflow included.
template <class T>
    requires(digits<T> <= 53)
[[nodiscard]] constexpr T to_nearest(const wide_float& a) noexcept {
    constexpr int p = digits<T>, emin = std::numeric_limits<T>::min_exponent - 1,
                  emax = std::numeric_limits<T>::max_exponent - 1;
    const T sign = a.neg ? T(-1) : T(1);
    if (is_zero(a)) return sign * T(0);
    if (a.e > emax) return a.neg ? -std::numeric_limits<T>::infinity() : std::numeric_limits<T>::infinity();
    const int k = a.e >= emin ? p : p - (emin - a.e);  // bits kept
    if (k <= 0) {  // below half the least subnormal, or in [half, least): ties go to zero (even)
        const bool above_half = k == 0 && (a.m[0] != (std::uint64_t(1) << 63) || a.m[1] != 0 || a.m[2] != 0);
        return sign * (above_half ? std::numeric_limits<T>::denorm_min() : T(0));
    }
    std::uint64_t kept = a.m[0] >> (64 - k);
    const bool round = ((a.m[0] >> (63 - k)) & 1u) != 0;
    const bool sticky = (a.m[0] & ((std::uint64_t(1) << (63 - k)) - 1u)) != 0 || a.m[1] != 0 || a.m[2] != 0;
    if (round && (sticky || (kept & 1u) != 0)) ++kept;
    // float: kept < 2^25 converts from 32 bits (one instruction on a single-precision FPU).
    const T v = digits<T> <= 24 ? static_cast<T>(static_cast<std::uint32_t>(kept)) : static_cast<T>(kept);
    return sign * scale_by_pow2(v, a.e - (k - 1));
}

/// a / b (b != 0): the reciprocal of b's mantissa (in [1, 2)) from 2^14 over its top 15 bits
/// (relative error below 2^-14) by four Newton steps (2^-28, 2^-56, 2^-112, then the
/// truncations' ~2^-188), times a, scaled by 2^-e(b): error below 2^-186, any exponents;
/// integers only, and the same steps on every target.
[[nodiscard]] constexpr wide_float operator/(const wide_float& a, const wide_float& b) noexcept {
    const wide_float bm{{b.m[0], b.m[1], b.m[2]}, 0, false};
    wide_float y = wide_one / static_cast<std::uint32_t>(b.m[0] >> 49);
    y.e += 14;
    for (int i = 0; i < 4; ++i) y = y + y * (wide_one - bm * y);
    wide_float q = a * y;
    q.e -= b.e;
    q.neg = a.neg != b.neg;
    return q;
}

}  // namespace cxform::detail

CXFORM_FP_END
