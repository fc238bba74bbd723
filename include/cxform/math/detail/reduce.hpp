// cxform — argument reduction for the trigonometric functions: x = q pi/2 + (hi + lo).
// Cody–Waite with a three-stage split pi/2 for |x| < 2^20 pi/2 (double) / 2^23 (x87 long double)
// / 2^30 (binary128 long double), a handful of statements; Payne–Hanek with exact integer
// arithmetic on the bits of 2/pi beyond.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <cstdint>
#include <limits>

#include "constants.hpp"
#include "fp.hpp"

CXFORM_FP_BEGIN

namespace cxform::detail {

/// |x| = q pi/2 + hi + lo with |hi + lo| <= pi/4 (1 + 2^-20), |lo| <= ulp(hi); q in 0..3.
template <class T>
struct reduced {
    T hi;
    T lo;
    int q;
};

/// Largest |x| handed to reduce_medium: n = round(x 2/pi) times each chunk of pi/2 stays exact.
/// (binary128: 80-bit chunks of pi/2 times n < 2^31 stay within 113 bits.)
template <class T>
inline constexpr T medium_limit = digits<T> == 53 ? T(0x1p20) * T(1.5707963267948966)
                                : digits<T> == 64 ? T(0x1p23L)
                                                  : T(0x1p30L);

/// Cody–Waite for 0 <= ax <= medium_limit. Each stage subtracts n * (next chunk), exactly; a
/// later stage runs only when cancellation has eaten the precision the earlier one delivered
/// (the error of stage k is ~ax 2^-(chunk k + p), checked against |y0|).
template <class T>
constexpr reduced<T> reduce_medium(T ax) noexcept {
    using C = trig_constants<T>;
    constexpr T magic = T(1.5) * pow2<T>(digits<T> - 1);
    // Stage k leaves an error ~ax 2^-(k chunk + p); its result is kept when |y0| is above
    // ax 2^-(k chunk + p - (p + 17)), i.e. relative error below 2^-(p + 17).
    constexpr T gap1 = digits<T> == 53 ? T(0x1p-16) : digits<T> == 64 ? T(0x1p-23L) : T(0x1p-63L);
    constexpr T gap2 = digits<T> == 53 ? T(0x1p-49) : digits<T> == 64 ? T(0x1p-63L) : T(0x1p-143L);
    const T fn = (CXFORM_MUL(ax, C::two_over_pi) + magic) - magic;
    T r = ax - CXFORM_MUL(fn, C::pio2_1);
    T w = CXFORM_MUL(fn, C::pio2_1t);
    T y0 = r - w;
    if ((y0 < T(0) ? -y0 : y0) < ax * gap1) {
        const T t = r;
        w = CXFORM_MUL(fn, C::pio2_2);
        r = t - w;
        w = CXFORM_MUL(fn, C::pio2_2t) - ((t - r) - w);
        y0 = r - w;
        if ((y0 < T(0) ? -y0 : y0) < ax * gap2) {
            const T t2 = r;
            w = CXFORM_MUL(fn, C::pio2_3);
            r = t2 - w;
            w = CXFORM_MUL(fn, C::pio2_3t) - ((t2 - r) - w);
            y0 = r - w;
        }
    }
    return {y0, (r - y0) - w, static_cast<int>(static_cast<std::int64_t>(fn) & 3)};
}

/// Payne–Hanek for finite ax > medium_limit: ax = M 2^E (M < 2^64); only the bits of 2/pi from
/// weight 2^(1-E) on matter mod 4, so a 256-bit window W of them gives M W exactly; its bits at
/// and above 2^S are q, those below the fraction (>= 190 correct bits: the worst case over all
/// doubles cancels about 61). The fraction times pi/2 is formed in 128-bit fixed point too.
template <class T>
    requires(digits<T> <= 64)
constexpr reduced<T> reduce_huge(T ax) noexcept {
    const int_decomposition d = decompose(ax);
    const int i0 = d.e - 1 > 1 ? d.e - 1 : 1;  // first bit of 2/pi kept (1-based)
    const int S = i0 + 255 - d.e;              // M W 2^-S = ax 2/pi mod 4
    std::uint32_t w[8] = {};                   // window, little-endian limbs
    for (int k = 0; k < 8; ++k) {
        const int pos = i0 - 1 + 32 * (7 - k);
        const int word = pos / 32, sh = pos % 32;
        const std::uint32_t a = two_over_pi_bits[word];
        const std::uint32_t b = two_over_pi_bits[word + 1];
        w[k] = sh == 0 ? a : static_cast<std::uint32_t>((a << sh) | (b >> (32 - sh)));
    }
    std::uint32_t p[11] = {};  // M W, little-endian
    const std::uint64_t m[2] = {d.m & 0xffffffffu, d.m >> 32};
    for (int i = 0; i < 2; ++i) {
        std::uint64_t carry = 0;
        for (int j = 0; j < 8; ++j) {
            const std::uint64_t t = m[i] * w[j] + p[i + j] + carry;
            p[i + j] = static_cast<std::uint32_t>(t);
            carry = t >> 32;
        }
        for (int j = i + 8; carry != 0 && j < 11; ++j) {
            const std::uint64_t t = std::uint64_t(p[j]) + carry;
            p[j] = static_cast<std::uint32_t>(t);
            carry = t >> 32;
        }
    }
    auto bit = [&p](int i) { return (p[i / 32] >> (i % 32)) & 1u; };
    int q = static_cast<int>(bit(S) + 2 * bit(S + 1));
    const bool neg = bit(S - 1) != 0;  // fraction >= 1/2: take fraction - 1, q + 1
    if (neg) {
        q = (q + 1) & 3;
        // Two's complement of the S-bit fraction, limb by limb.
        std::uint64_t carry = 1;
        for (int i = 0; i * 32 < S; ++i) {
            const std::uint64_t t = std::uint64_t(~p[i]) + carry;
            p[i] = static_cast<std::uint32_t>(t);
            carry = t >> 32;
        }
    }
    // Clear the bits at and above S, then normalise: f = F 2^-(128 + lz), F's top bit set.
    const int top_word = S / 32;
    p[top_word] &= (std::uint32_t(1) << (S % 32)) - 1u;
    for (int i = top_word + 1; i < 11; ++i) p[i] = 0;
    int hb = S - 1;
    while (hb >= 0 && bit(hb) == 0) --hb;
    if (hb < 0) return {T(0), T(0), q};
    std::uint32_t F[4] = {};  // big-endian: bits hb .. hb-127
    for (int k = 0; k < 4; ++k) {
        std::uint32_t v = 0;
        for (int b2 = 0; b2 < 32; ++b2) {
            const int i = hb - 32 * k - b2;
            v = (v << 1) | (i >= 0 ? bit(i) : 0u);
        }
        F[k] = v;
    }
    const int lz = S - 1 - hb;
    // F * floor(pi/2 2^127): 256-bit, keep the top 128 bits (big-endian).
    std::uint32_t P[8] = {};  // little-endian
    for (int i = 0; i < 4; ++i) {
        std::uint64_t carry = 0;
        for (int j = 0; j < 4; ++j) {
            const std::uint64_t t =
                std::uint64_t(F[3 - i]) * pio2_bits[3 - j] + P[i + j] + carry;
            P[i + j] = static_cast<std::uint32_t>(t);
            carry = t >> 32;
        }
        P[i + 4] = static_cast<std::uint32_t>(carry);
    }
    // r = f pi/2 = P 2^(-255 - lz): four exact 32-bit pieces, summed from the top.
    const T a = scale_by_pow2(T(P[7]), -31 - lz);
    const T b = scale_by_pow2(T(P[6]), -63 - lz);
    const T c = scale_by_pow2(T(P[5]), -95 - lz);
    const T e = scale_by_pow2(T(P[4]), -127 - lz);
    const dd<T> s = fast_two_sum(a, b);
    const dd<T> r = fast_two_sum(s.hi, s.lo + (c + e));
    return neg ? reduced<T>{-r.hi, -r.lo, q} : reduced<T>{r.hi, r.lo, q};
}

/// Payne–Hanek for binary128, finite ax > 2^30: ax = M 2^E with M < 2^113 (four 32-bit limbs)
/// and a 448-bit window W of 2/pi, so M W is exact and its fraction (bits below 2^S) is correct
/// to 2^-333 absolute: far below the closest a binary128 comes to a multiple of pi/2 (about
/// 2^-(113 + 16 + a few) relative, by the usual counting argument), which still leaves
/// 2^-190 relative. The fraction's top 192 bits times floor(pi/2 2^191) give r to 2^-190.
template <class T>
    requires(digits<T> > 64)
constexpr reduced<T> reduce_huge(T ax) noexcept {
    constexpr int NW = 14, NM = 4, NP = NW + NM, NF = 6;
    const auto d = decompose(ax);
    const int i0 = d.e - 1 > 1 ? d.e - 1 : 1;  // first bit of 2/pi kept (1-based)
    const int S = i0 + 32 * NW - 1 - d.e;      // M W 2^-S = ax 2/pi mod 4
    std::uint32_t w[NW] = {};                  // window, little-endian limbs
    for (int k = 0; k < NW; ++k) {
        const int pos = i0 - 1 + 32 * (NW - 1 - k);
        const int word = pos / 32, sh = pos % 32;
        const std::uint32_t a = two_over_pi_bits[word];
        const std::uint32_t b = two_over_pi_bits[word + 1];
        w[k] = sh == 0 ? a : static_cast<std::uint32_t>((a << sh) | (b >> (32 - sh)));
    }
    std::uint32_t p[NP] = {};  // M W, little-endian
    const std::uint64_t m[NM] = {d.m.lo & 0xffffffffu, d.m.lo >> 32, d.m.hi & 0xffffffffu,
                                 d.m.hi >> 32};
    for (int i = 0; i < NM; ++i) {
        std::uint64_t carry = 0;
        for (int j = 0; j < NW; ++j) {
            const std::uint64_t t = m[i] * w[j] + p[i + j] + carry;
            p[i + j] = static_cast<std::uint32_t>(t);
            carry = t >> 32;
        }
        for (int j = i + NW; carry != 0 && j < NP; ++j) {
            const std::uint64_t t = std::uint64_t(p[j]) + carry;
            p[j] = static_cast<std::uint32_t>(t);
            carry = t >> 32;
        }
    }
    auto bit = [&p](int i) { return (p[i / 32] >> (i % 32)) & 1u; };
    int q = static_cast<int>(bit(S) + 2 * bit(S + 1));
    const bool neg = bit(S - 1) != 0;  // fraction >= 1/2: take fraction - 1, q + 1
    if (neg) {
        q = (q + 1) & 3;
        std::uint64_t carry = 1;
        for (int i = 0; i * 32 < S; ++i) {
            const std::uint64_t t = std::uint64_t(~p[i]) + carry;
            p[i] = static_cast<std::uint32_t>(t);
            carry = t >> 32;
        }
    }
    const int top_word = S / 32;
    p[top_word] &= (std::uint32_t(1) << (S % 32)) - 1u;
    for (int i = top_word + 1; i < NP; ++i) p[i] = 0;
    int hb = S - 1;
    while (hb >= 0 && bit(hb) == 0) --hb;
    if (hb < 0) return {T(0), T(0), q};
    std::uint32_t F[NF] = {};  // big-endian: bits hb .. hb-191
    for (int k = 0; k < NF; ++k) {
        std::uint32_t v = 0;
        for (int b2 = 0; b2 < 32; ++b2) {
            const int i = hb - 32 * k - b2;
            v = (v << 1) | (i >= 0 ? bit(i) : 0u);
        }
        F[k] = v;
    }
    const int lz = S - 1 - hb;
    // F * floor(pi/2 2^191): 384-bit, of which the top 192 bits are kept.
    std::uint32_t P[2 * NF] = {};  // little-endian
    for (int i = 0; i < NF; ++i) {
        std::uint64_t carry = 0;
        for (int j = 0; j < NF; ++j) {
            const std::uint64_t t =
                std::uint64_t(F[NF - 1 - i]) * pio2_bits192[NF - 1 - j] + P[i + j] + carry;
            P[i + j] = static_cast<std::uint32_t>(t);
            carry = t >> 32;
        }
        P[i + NF] = static_cast<std::uint32_t>(carry);
    }
    // r = f pi/2 = P 2^(-383 - lz): two exact 96-bit pieces (binary128 holds 113 bits).
    const T a = static_cast<T>((std::uint64_t(P[11]) << 32) | P[10]) * T(0x1p32L) + T(P[9]);
    const T b = static_cast<T>((std::uint64_t(P[8]) << 32) | P[7]) * T(0x1p32L) + T(P[6]);
    const dd<T> r = fast_two_sum(scale_by_pow2(a, -95 - lz), scale_by_pow2(b, -191 - lz));
    return neg ? reduced<T>{-r.hi, -r.lo, q} : reduced<T>{r.hi, r.lo, q};
}

/// Reduction of finite ax >= 0.
template <class T>
constexpr reduced<T> reduce(T ax) noexcept {
    if (ax <= medium_limit<T>) return reduce_medium(ax);
    return reduce_huge(ax);
}

}  // namespace cxform::detail

CXFORM_FP_END
