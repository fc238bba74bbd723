// cxform — a 192-bit binary floating-point number in integer arithmetic, for the accurate paths
// of the correctly rounded functions: add, multiply, divide by a small integer, divide, round to
// double. Each operation truncates its exact result to 192 bits (relative error below 2^-191,
// unless a subtraction cancels); integers only, so the bits are the same in constant evaluation
// and at run time on every target.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <bit>
#include <cstdint>
#include <limits>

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
    if (s == 4) return {{0, 0, 0}, 0, false};
    const int b = std::countl_zero(n[0]);
    if (b != 0) {
        for (int i = 0; i < 3; ++i) n[i] = (n[i] << b) | (n[i + 1] >> (64 - b));
        n[3] <<= b;
    }
    return {{n[0], n[1], n[2]}, t - 64 * s - b, neg};
}

/// x exactly (finite x).
template <class T>
    requires(digits<T> <= 64)
[[nodiscard]] constexpr wide_float to_wide(T x) noexcept {
    if (exactly_equal(x, T(0))) return {{0, 0, 0}, 0, false};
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
    std::uint64_t R[4] = {};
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

/// a b: the exact 384-bit product of the mantissas, truncated.
[[nodiscard]] constexpr wide_float operator*(const wide_float& a, const wide_float& b) noexcept {
    if (is_zero(a) || is_zero(b)) return {{0, 0, 0}, 0, false};
    std::uint64_t L[7] = {};  // little-endian, one limb of slack for carries
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const u128 p = mul_wide(a.m[i], b.m[j]);
            const int k = 4 - i - j;  // weight 2^(64 k) of p.lo
            std::uint64_t carry = 0;
            const std::uint64_t lo = L[k] + p.lo;
            carry = lo < p.lo ? 1u : 0u;
            L[k] = lo;
            const std::uint64_t h1 = L[k + 1] + p.hi;
            const std::uint64_t h2 = h1 + carry;
            carry = (h1 < p.hi ? 1u : 0u) + (h2 < h1 ? 1u : 0u);
            L[k + 1] = h2;
            for (int c = k + 2; carry != 0 && c < 7; ++c) {
                L[c] += carry;
                carry = L[c] == 0 ? 1u : 0u;
            }
        }
    // value = L 2^(a.e + b.e - 382); top 256 bits L[5..2] = L 2^-128.
    return make_wide(L[5], L[4], L[3], L[2], a.e + b.e + 1, a.neg != b.neg);
}

/// a / n for an integer 0 < n < 2^32: 256-bit long division by 32-bit digits, truncated.
[[nodiscard]] constexpr wide_float operator/(const wide_float& a, std::uint32_t n) noexcept {
    std::uint64_t q[4] = {};
    std::uint64_t rem = 0;
    for (int k = 0; k < 8; ++k) {  // the digits of a.m 2^64, most significant first
        const std::uint64_t limb = k < 6 ? a.m[k / 2] : 0;
        const std::uint64_t digit = (k % 2 == 0) ? limb >> 32 : limb & 0xffffffffu;
        const std::uint64_t cur = (rem << 32) | digit;
        q[k / 2] |= (cur / n) << ((k % 2 == 0) ? 32 : 0);
        rem = cur % n;
    }
    return make_wide(q[0], q[1], q[2], q[3], a.e, a.neg);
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
    return sign * scale_by_pow2(static_cast<T>(kept), a.e - (k - 1));
}

/// a / b (b != 0): the reciprocal of b's mantissa (in [1, 2)) from double by two Newton steps
/// (relative error 2^-52, 2^-104, then the truncations' ~2^-188), times a, scaled by 2^-e(b):
/// error below 2^-186, any exponents.
[[nodiscard]] constexpr wide_float operator/(const wide_float& a, const wide_float& b) noexcept {
    const wide_float bm{{b.m[0], b.m[1], b.m[2]}, 0, false};
    wide_float y = to_wide(1.0 / to_nearest<double>(bm));
    for (int i = 0; i < 2; ++i) y = y + y * (wide_one - bm * y);
    wide_float q = a * y;
    q.e -= b.e;
    q.neg = a.neg != b.neg;
    return q;
}

}  // namespace cxform::detail

CXFORM_FP_END
