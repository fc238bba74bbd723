// cxform — argument reduction for the trigonometric functions: x = q pi/2 + (hi + lo).
// Cody–Waite with a three-stage split pi/2 for |x| < 2^20 pi/2 (double) / 2^23 (x87 long double)
// / 2^30 (binary128 long double), a handful of statements; Payne–Hanek with exact integer
// arithmetic on the bits of 2/pi beyond.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <bit>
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

/// reduce_medium's thresholds: stage k leaves an error ~ax 2^-(k chunk + p); its result is kept
/// when |y0| is above ax 2^-(k chunk + p - (p + 17)), i.e. relative error below 2^-(p + 17).
template <class T>
struct reduction_gaps {
    static constexpr T gap1 = digits<T> == 53 ? T(0x1p-16) : digits<T> == 64 ? T(0x1p-23L) : T(0x1p-63L);
    static constexpr T gap2 = digits<T> == 53 ? T(0x1p-49) : digits<T> == 64 ? T(0x1p-63L) : T(0x1p-143L);
};

/// Cody–Waite for 0 <= ax <= medium_limit. Each stage subtracts n * (next chunk), exactly; a
/// later stage runs only when cancellation has eaten the precision the earlier one delivered
/// (the error of stage k is ~ax 2^-(chunk k + p), checked against |y0|).
template <class T>
constexpr reduced<T> reduce_medium(T ax) noexcept {
    // (Declarations grouped and no local constants or aliases: each statement is a Clang
    // constexpr step.)
    const T fn = CXFORM_DETAIL_NEAREST_INTEGER(T, CXFORM_MUL(ax, trig_constants<T>::two_over_pi)),
            r1 = ax - CXFORM_MUL(fn, trig_constants<T>::pio2_1),
            w1 = CXFORM_MUL(fn, trig_constants<T>::pio2_1t), y1 = r1 - w1;
    if (!((y1 < T(0) ? -y1 : y1) < ax * reduction_gaps<T>::gap1))
        return {y1, (r1 - y1) - w1, static_cast<int>(static_cast<std::int64_t>(fn) & 3)};
    const int q = static_cast<int>(static_cast<std::int64_t>(fn) & 3);
    const T a2 = CXFORM_MUL(fn, trig_constants<T>::pio2_2), r2 = r1 - a2,
            w2 = CXFORM_MUL(fn, trig_constants<T>::pio2_2t) - ((r1 - r2) - a2), y2 = r2 - w2;
    if (!((y2 < T(0) ? -y2 : y2) < ax * reduction_gaps<T>::gap2)) return {y2, (r2 - y2) - w2, q};
    const T a3 = CXFORM_MUL(fn, trig_constants<T>::pio2_3), r3 = r2 - a3,
            w3 = CXFORM_MUL(fn, trig_constants<T>::pio2_3t) - ((r2 - r3) - a3), y3 = r3 - w3;
    return {y3, (r3 - y3) - w3, q};
}

/// The exact integer core of Payne–Hanek, for a finite x = M 2^e (M < 2^(32 NM), in 32-bit limbs
/// m, little-endian): only the bits of 2/pi from weight 2^(1-e) on matter mod 4, so an NW-limb
/// window W of them gives M W exactly; its bits at and above 2^S are q, those below the fraction
/// f, whose absolute error (the bits of 2/pi past the window) is below 2^(b + 2 - 32 NW), b the
/// bit length of M.
/// Returns f pi/2 (or (1 - f) pi/2 when f >= 1/2, with q advanced: `neg`) as the top NF limbs
/// of F floor(pi/2 2^(32 NF - 1)), F the top 32 NF bits of f after its lz leading zeros:
/// |x mod pi/2| = P 2^(-(64 NF - 1) - lz), P's top bit at 64 NF - 1 or 64 NF - 2.
template <std::size_t NF>
struct pi_fraction {
    std::uint32_t P[2 * NF];  // little-endian
    int lz;
    int q;
    bool neg;
    bool zero;  // f == 0 (only x == 0)
};
template <std::size_t NWords, std::size_t NMant, std::size_t NFrac>
constexpr pi_fraction<NFrac> pi_fraction_of(const std::uint64_t (&m)[NMant], int e,
                                            const std::uint32_t (&pio2)[NFrac]) noexcept {
    constexpr int NW = static_cast<int>(NWords), NM = static_cast<int>(NMant), NF = static_cast<int>(NFrac);
    constexpr std::size_t NP = NWords + NMant + 1;
    pi_fraction<NFrac> out{};
    const int i0 = e - 1 > 1 ? e - 1 : 1;  // first bit of 2/pi kept (1-based)
    const int S = i0 + 32 * NW - 1 - e;    // M W 2^-S = x 2/pi mod 4
    std::uint32_t w[NWords] = {};          // window, little-endian limbs
    for (int k = 0; k < NW; ++k) {
        const int pos = i0 - 1 + 32 * (NW - 1 - k);
        const int word = pos / 32, sh = pos % 32;
        const std::uint32_t a = two_over_pi_bits[word];
        const std::uint32_t b = two_over_pi_bits[word + 1];
        w[k] = sh == 0 ? a : static_cast<std::uint32_t>((a << sh) | (b >> (32 - sh)));
    }
    std::uint32_t p[NP] = {};  // M W, little-endian
    for (int i = 0; i < NM; ++i) {
        std::uint64_t carry = 0;
        for (int j = 0; j < NW; ++j) {
            const std::uint64_t t = m[i] * w[j] + p[i + j] + carry;
            p[i + j] = static_cast<std::uint32_t>(t);
            carry = t >> 32;
        }
        for (int j = i + NW; carry != 0 && j < static_cast<int>(NP); ++j) {
            const std::uint64_t t = std::uint64_t(p[j]) + carry;
            p[j] = static_cast<std::uint32_t>(t);
            carry = t >> 32;
        }
    }
    auto bit = [&p](int i) { return (p[i / 32] >> (i % 32)) & 1u; };
    out.q = static_cast<int>(bit(S) + 2 * bit(S + 1));
    out.neg = bit(S - 1) != 0;  // fraction >= 1/2: take fraction - 1, q + 1
    if (out.neg) {
        out.q = (out.q + 1) & 3;
        // Two's complement of the S-bit fraction, limb by limb.
        std::uint64_t carry = 1;
        for (int i = 0; i * 32 < S; ++i) {
            const std::uint64_t t = std::uint64_t(~p[i]) + carry;
            p[i] = static_cast<std::uint32_t>(t);
            carry = t >> 32;
        }
    }
    // Clear the bits at and above S, then normalise: f = F 2^-(32 NF + lz), F's top bit set.
    const int top_word = S / 32;
    p[top_word] &= (std::uint32_t(1) << (S % 32)) - 1u;
    for (int i = top_word + 1; i < static_cast<int>(NP); ++i) p[i] = 0;
    int top = top_word;  // the highest nonzero limb, then hb its top bit
    while (top >= 0 && p[top] == 0) --top;
    out.zero = top < 0;
    if (out.zero) return out;
    const int hb = 32 * top + 31 - std::countl_zero(p[top]);
    std::uint32_t F[NFrac] = {};  // big-endian: bits hb .. hb - (32 NF - 1), zeros below bit 0
    for (int k = 0; k < NF; ++k) {
        const int low = hb - 32 * k - 31;  // the lowest bit of F[k]
        if (low >= 0) {
            const int word = low / 32, sh = low % 32;
            F[k] = sh == 0 ? p[word] : static_cast<std::uint32_t>((p[word] >> sh) | (p[word + 1] << (32 - sh)));
        } else if (low > -32) {
            F[k] = static_cast<std::uint32_t>(p[0] << -low);
        }
    }
    out.lz = S - 1 - hb;
    // F * pio2: 64 NF bits, of which the top 32 NF are kept.
    for (int i = 0; i < NF; ++i) {
        std::uint64_t carry = 0;
        for (int j = 0; j < NF; ++j) {
            const std::uint64_t t =
                std::uint64_t(F[NF - 1 - i]) * pio2[NF - 1 - j] + out.P[i + j] + carry;
            out.P[i + j] = static_cast<std::uint32_t>(t);
            carry = t >> 32;
        }
        out.P[i + NF] = static_cast<std::uint32_t>(carry);
    }
    return out;
}

/// Payne–Hanek for finite ax > medium_limit, x87 and binary64: ax = M 2^E (M < 2^64) and a
/// 256-bit window (>= 190 correct bits of the fraction: the worst case over all doubles cancels
/// about 61); the fraction's top 128 bits times floor(pi/2 2^127) give r.
template <class T>
    requires(digits<T> <= 64)
constexpr reduced<T> reduce_huge(T ax) noexcept {
    const int_decomposition d = decompose(ax);
    const std::uint64_t m[2] = {d.m & 0xffffffffu, d.m >> 32};
    const pi_fraction<4> f = pi_fraction_of<8>(m, d.e, pio2_bits);
    if (f.zero) return {T(0), T(0), f.q};
    // r = f pi/2 = P 2^(-255 - lz): four exact 32-bit pieces, summed from the top.
    const T a = scale_by_pow2(T(f.P[7]), -31 - f.lz);
    const T b = scale_by_pow2(T(f.P[6]), -63 - f.lz);
    const T c = scale_by_pow2(T(f.P[5]), -95 - f.lz);
    const T e = scale_by_pow2(T(f.P[4]), -127 - f.lz);
    const dd<T> s = fast_two_sum(a, b);
    const dd<T> r = fast_two_sum(s.hi, s.lo + (c + e));
    return f.neg ? reduced<T>{-r.hi, -r.lo, f.q} : reduced<T>{r.hi, r.lo, f.q};
}

/// Payne–Hanek for binary128, finite ax > 2^30: ax = M 2^E with M < 2^113 (four 32-bit limbs)
/// and a 448-bit window W of 2/pi, so M W is exact and its fraction (bits below 2^S) is correct
/// to 2^-333 absolute: far below the closest a binary128 comes to a multiple of pi/2 (about
/// 2^-(113 + 16 + a few) relative, by the usual counting argument), which still leaves
/// 2^-190 relative. The fraction's top 192 bits times floor(pi/2 2^191) give r to 2^-190.
template <class T>
    requires(digits<T> > 64)
constexpr reduced<T> reduce_huge(T ax) noexcept {
    const auto d = decompose(ax);
    const std::uint64_t m[4] = {d.m.lo & 0xffffffffu, d.m.lo >> 32, d.m.hi & 0xffffffffu,
                                d.m.hi >> 32};
    const pi_fraction<6> f = pi_fraction_of<14>(m, d.e, pio2_bits192);
    if (f.zero) return {T(0), T(0), f.q};
    // r = f pi/2 = P 2^(-383 - lz): two exact 96-bit pieces (binary128 holds 113 bits).
    const T a = static_cast<T>((std::uint64_t(f.P[11]) << 32) | f.P[10]) * T(0x1p32L) + T(f.P[9]);
    const T b = static_cast<T>((std::uint64_t(f.P[8]) << 32) | f.P[7]) * T(0x1p32L) + T(f.P[6]);
    const dd<T> r = fast_two_sum(scale_by_pow2(a, -95 - f.lz), scale_by_pow2(b, -191 - f.lz));
    return f.neg ? reduced<T>{-r.hi, -r.lo, f.q} : reduced<T>{r.hi, r.lo, f.q};
}

/// Reduction of finite ax >= 0.
template <class T>
constexpr reduced<T> reduce(T ax) noexcept {
    if (ax <= medium_limit<T>) return reduce_medium(ax);
    return reduce_huge(ax);
}

}  // namespace cxform::detail

CXFORM_FP_END
