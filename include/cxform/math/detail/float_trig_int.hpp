// cxform — float sin, cos, tan, atan, asin, acos and atan2 in integer arithmetic, for targets
// without a double-precision FPU (Cortex-M4F and other single-precision-only or FPU-less targets),
// where evaluating in double would mean software double arithmetic. Correctly rounded, so the bits
// are those of the double path used everywhere else (both are the unique correctly rounded float;
// every input checked, atan2 on random pairs and its hard cases: docs/math.md). 64-bit integer
// arithmetic only at run time (32 x 32 -> 64-bit multiplies); the few constants derived from
// doubles are computed by the compiler.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <cstddef>
#include <cstdint>

#include "constants.hpp"
#include "fp.hpp"
#include "inverse_trig_accurate.hpp"
#include "wide_float.hpp"

namespace cxform::detail {

/// Run-time float sin, cos, tan (also of angles in degrees and turns), atan, asin, acos and atan2
/// use this path on targets without hardware double arithmetic (Arm without a double-precision FPU,
/// RISC-V without the D extension); 0 elsewhere. Define it to 1 to use the path anywhere
/// (tests/math_float_int checks it against the double path on the host); targets this test does not
/// know (an ESP32's single-precision FPU, say) can define it to 1 too.
#if !defined(CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS)
#  if (defined(__arm__) && !(defined(__ARM_FP) && (__ARM_FP & 8))) || \
      (defined(__riscv) && !(defined(__riscv_flen) && __riscv_flen >= 64))
#    define CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS 1
#  else
#    define CXFORM_DETAIL_FLOAT_TRIG_IN_INTEGERS 0
#  endif
#endif

/// A positive real number m 2^-e with m in [2^63, 2^64) (a 64-bit mantissa), or zero (m = 0).
struct fixed_real {
    std::uint64_t m;
    int e;
};

/// The high 64 bits of a 64 x 64-bit product.
constexpr std::uint64_t mul_hi(std::uint64_t a, std::uint64_t b) noexcept {
    return mul_wide(a, b).hi;
}

/// a b for a, b normalized (m in [2^63, 2^64)): normalized, truncated (error < 2^-63 relative).
constexpr fixed_real mul_fixed(fixed_real a, fixed_real b) noexcept {
    const u128 p = mul_wide(a.m, b.m);
    if (p.hi >> 63) return {p.hi, a.e + b.e - 64};
    return {(p.hi << 1) | (p.lo >> 63), a.e + b.e - 63};
}

/// 2^63 / n!, rounded (n <= 20: n! < 2^64).
constexpr std::uint64_t q63_inverse_factorial(int n) noexcept {
    std::uint64_t f = 1;
    for (int i = 2; i <= n; ++i) f *= static_cast<std::uint64_t>(i);
    return ((std::uint64_t(1) << 63) + f / 2) / f;
}

/// The Taylor coefficients 1/(2k+1)! (sine) and 1/(2k)! (cosine) in Q63, k = 0..10 (the last
/// sine one, 1/21!, is below 2^-63 and zero).
struct q63_trig_coefficients {
    std::uint64_t s[11], c[11];
    constexpr q63_trig_coefficients() noexcept : s{}, c{} {
        for (int k = 0; k < 11; ++k) {
            s[k] = 2 * k + 1 <= 20 ? q63_inverse_factorial(2 * k + 1) : 0;
            c[k] = q63_inverse_factorial(2 * k);
        }
    }
};
inline constexpr q63_trig_coefficients q63_trig{};

/// sin r / r and cos r for 0 <= r <= pi/4 (1 + 2^-20), from z = r^2 in Q64 (z < 0.62): the
/// alternating series written with positive terms only, t_k = 1/n_k! - z t_(k+1), each t_k in
/// Q63 and below 1. Each step truncates by at most 2^-63 and later steps scale that error by
/// z^k, so the error is below 2^-61.5 (absolute; both results are >= 0.7: relative too); the
/// series' truncation is below 2^-72.
struct q63_sin_cos {
    std::uint64_t sin_over_r, cos;
};
constexpr q63_sin_cos q63_kernels(std::uint64_t z) noexcept {
    std::uint64_t ts = q63_trig.s[9], tc = q63_trig.c[10];
    for (int k = 8; k >= 0; --k) ts = q63_trig.s[k] - (mul_hi(z, ts));
    for (int k = 9; k >= 0; --k) tc = q63_trig.c[k] - (mul_hi(z, tc));
    return {ts, tc};
}

/// |x| = q pi/2 + r with |r| <= pi/4 (1 + 2^-20), r as sign and magnitude: x = m 2^k, m < 2^24,
/// k >= -24 (|x| >= pi/4). The bits of 2/pi from weight 2^(1-k) on (earlier ones give multiples
/// of 4) form a 160-bit window W; m W (184 bits) holds |x| 2/pi mod 4 with an absolute error
/// below 2^-134 (the truncated rest of 2/pi). Its fraction, normalized to 64 bits, times pi/2
/// (64 bits) is r: relative error below 2^-62 unless the fraction is below 2^-70, which no
/// float reaches (the closest float to a multiple of pi/2 is about 2^-29 from it).
struct int_reduced {
    fixed_real r;
    bool negative;
    int q;
};
constexpr int_reduced reduce_float_int(std::uint32_t m, int k) noexcept {
    const int i0 = k - 1 > 1 ? k - 1 : 1;  // first bit of 2/pi used (1-based)
    const int s = 159 + i0 - k;            // m W 2^-s = |x| 2/pi mod 4
    std::uint32_t w[5];                    // the window, little-endian limbs (all set below)
    for (int j = 0; j < 5; ++j) {
        const int pos = i0 - 1 + 32 * (4 - j);
        const int word = pos / 32, sh = pos % 32;
        const std::uint32_t a = two_over_pi_bits[word], b = two_over_pi_bits[word + 1];
        w[j] = sh == 0 ? a : static_cast<std::uint32_t>((a << sh) | (b >> (32 - sh)));
    }
    std::uint32_t p[6];  // m W, little-endian (all set below)
    std::uint64_t carry = 0;
    for (int j = 0; j < 5; ++j) {
        const std::uint64_t t = std::uint64_t(m) * w[j] + carry;
        p[j] = static_cast<std::uint32_t>(t);
        carry = t >> 32;
    }
    p[5] = static_cast<std::uint32_t>(carry);
    auto bit = [&p](int i) { return (p[i / 32] >> (i % 32)) & 1u; };
    int q = static_cast<int>(bit(s) + 2 * bit(s + 1));
    const bool negative = bit(s - 1) != 0;  // fraction >= 1/2: r = fraction - 1, q + 1
    if (negative) {
        q = (q + 1) & 3;
        std::uint64_t c = 1;  // two's complement of the s-bit fraction
        for (int j = 0; j < 6; ++j) {
            const std::uint64_t t = std::uint64_t(~p[j]) + c;
            p[j] = static_cast<std::uint32_t>(t);
            c = t >> 32;
        }
    }
    // The fraction's bits below s, normalized: its top 64 bits F, f = F 2^-(e), e = 64 + lz.
    for (int j = s / 32 + 1; j < 6; ++j) p[j] = 0;
    p[s / 32] &= (std::uint32_t(1) << (s % 32)) - 1u;
    int hb = s - 1;
    while (hb >= 0 && bit(hb) == 0) --hb;
    if (hb < 0) return {{0, 0}, false, q};
    std::uint64_t f;  // bits hb .. hb - 63
    if (hb >= 63) {
        const int lo = hb - 63, j = lo / 32, sh = lo % 32;
        const std::uint64_t w0 = p[j], w1 = j + 1 < 6 ? p[j + 1] : 0u,
                            w2 = j + 2 < 6 ? p[j + 2] : 0u;
        f = sh == 0 ? w0 | (w1 << 32) : (w0 >> sh) | (w1 << (32 - sh)) | (w2 << (64 - sh));
    } else {
        f = (std::uint64_t(p[0]) | (std::uint64_t(p[1]) << 32)) << (63 - hb);
    }
    constexpr fixed_real pio2{0xc90fdaa22168c234u, 63};  // pi/2, truncated
    return {mul_fixed(fixed_real{f, s - hb + 63}, pio2), negative, q};
}

/// The float nearest to a positive v = m 2^-e (m normalized, within 2^-58 relative of the
/// exact value), subnormal results included: `decided` is false where the exact value may lie
/// on the other side of a midpoint between two floats (the bits below float precision within 64
/// units of m's last bit of one half).
struct float_rounded {
    float value;
    bool decided;
};
constexpr float_rounded round_fixed(fixed_real v, bool negative) noexcept {
    int exp = 127 + 63 - v.e;  // biased exponent of a normal result: v = 1.f 2^(63 - e)
    int drop = 40;             // bits of m below float precision
    if (exp < 1) {             // subnormal: 1 - exp more bits go
        drop += 1 - exp;
        exp = 0;
    }
    const std::uint32_t sign = negative ? 0x80000000u : 0u;
    if (drop > 64) return {__builtin_bit_cast(float, sign), true};  // below 2^-151: rounds to 0
    const std::uint64_t mant0 = drop == 64 ? 0 : v.m >> drop;
    const std::uint64_t rest = drop == 64 ? v.m : v.m & ((std::uint64_t(1) << drop) - 1);
    const std::uint64_t half = std::uint64_t(1) << (drop - 1);
    // Rounding up may carry into the exponent (also from the largest subnormal to the smallest
    // normal): adding the mantissa to the exponent field does both.
    const std::uint64_t mant = mant0 + (rest >= half ? 1u : 0u);
    const std::uint32_t bits = sign + (static_cast<std::uint32_t>(exp > 0 ? exp - 1 : 0) << 23) +
                               static_cast<std::uint32_t>(mant);
    const std::uint64_t d = rest > half ? rest - half : half - rest;
    return {__builtin_bit_cast(float, bits), d > 64};
}

/// sin and cos of a finite float x with |x| >= 2^-12 as positive fixed_reals and signs, within
/// 2^-59.9 (sin) and 2^-60.3 (cos) relative of the exact values: r within 2^-61.4 (the 64-bit
/// fraction, pi/2 and the product, each truncated once), the kernels within 2^-61.5, one more
/// truncated product for sin.
struct fixed_sin_cos {
    fixed_real sin, cos;
    bool sin_negative, cos_negative;
};
constexpr fixed_sin_cos sincos_fixed(float x) noexcept {
    const std::uint32_t bx = __builtin_bit_cast(std::uint32_t, x);
    const bool xneg = (bx >> 31) != 0;
    const std::uint32_t ex = (bx >> 23) & 0xffu;
    const std::uint32_t m = (bx & 0x7fffffu) | 0x800000u;
    // |x| <= 0x1.921fb4p-1 < pi/4: r = |x| exactly.
    const int_reduced red =
        (bx & 0x7fffffffu) <= 0x3f490fdau
            ? int_reduced{{std::uint64_t(m) << 40, 190 - static_cast<int>(ex)}, false, 0}
            : reduce_float_int(m, static_cast<int>(ex) - 150);
    // z = r^2 in Q64 (r = m 2^-e, e >= 64).
    const fixed_real r = red.r;
    const int zs = 2 * r.e - 128;
    const std::uint64_t z = zs >= 64 ? 0 : mul_hi(r.m, r.m) >> zs;
    const q63_sin_cos k = q63_kernels(z);
    // sin r = r (sin r / r); cos r. Both Q63 values are in [0.7, 1]: normalized by one shift
    // unless exactly 1.
    auto normalized = [](std::uint64_t t) {
        return t >> 63 ? fixed_real{t, 63} : fixed_real{t << 1, 64};
    };
    const fixed_real s = mul_fixed(r, normalized(k.sin_over_r));
    const fixed_real c = normalized(k.cos);
    // sin x = sign(x) sin(q pi/2 + r'), r' = -r if negative; cos x = cos(q pi/2 + r').
    const bool q_odd = (red.q & 1) != 0;
    const bool s_neg = q_odd ? (red.q & 2) != 0 : ((red.q & 2) != 0) != red.negative;
    const bool c_neg = q_odd ? ((red.q == 1) != red.negative) : (red.q & 2) != 0;
    // Field by field: a conditional between two structs is a memcpy on small cores (-Os, M0).
    return {fixed_real{q_odd ? c.m : s.m, q_odd ? c.e : s.e},
            fixed_real{q_odd ? s.m : c.m, q_odd ? s.e : c.e}, s_neg != xneg, c_neg};
}

/// An angle v of a float number of degrees or turns, reduced exactly in its unit (integer
/// arithmetic on v = m 2^k): v = q quarter-turns + r, |r| <= 1/8 turn; sin and cos of r as in
/// sincos_fixed (r to radians: one product with pi/180 or 2 pi in 64 bits, 2^-62.4), or
/// `exact` when r = 0 (v a multiple of 90 degrees: the callers give IEEE 754's sinPi values).
struct unit_sin_cos {
    fixed_sin_cos f;
    bool exact;
    int q;
};
constexpr unit_sin_cos unit_sincos_fixed(float v, bool turns) noexcept {
    const std::uint32_t bv = __builtin_bit_cast(std::uint32_t, v);
    const bool vneg = (bv >> 31) != 0;
    const std::uint32_t ev = (bv >> 23) & 0xffu;
    const std::uint64_t m = ev == 0 ? (bv & 0x7fffffu) : ((bv & 0x7fffffu) | 0x800000u);
    const int k = (ev == 0 ? 1 : static_cast<int>(ev)) - 150;  // |v| = m 2^k
    // |v| mod one turn as R 2^kr (kr = min(k, 0)), and the nearest quarter turn n (0..4), a
    // quarter being qt 2^kr: with 32-bit divisions only (no 64-bit division helper on small
    // cores). In degrees a turn is 360 2^-kr units, so the low -kr bits of m pass through and
    // the rest is reduced mod 360; round(R / qt) = floor((R 2^kr + 45) / 90) exactly. In turns
    // a turn is 2^-kr units: a mask.
    std::uint64_t R = m, qt = 0;
    std::uint32_t n = 0;
    int kr = k;
    bool exact_half = false;  // turns with -kr <= 1: |v| is a multiple of half a turn
    if (k >= 0) {             // an integer
        kr = 0;
        if (turns) {
            R = 0;
        } else {  // (m mod 360)(2^k mod 360) mod 360
            std::uint32_t p = 1, b = 2;
            for (int e = k; e > 0; e >>= 1, b = b * b % 360u)
                if (e & 1) p = p * b % 360u;
            R = static_cast<std::uint32_t>(m) % 360u * p % 360u;
            qt = 90;
            n = (static_cast<std::uint32_t>(R) + 45u) / 90u;
        }
    } else if (-k < 56) {
        const int sh = -k;
        const std::uint64_t low = m & ((std::uint64_t(1) << sh) - 1);
        if (turns) {
            R = low;
            if (sh <= 1) {
                exact_half = true;
            } else {
                qt = std::uint64_t(1) << (sh - 2);
                n = static_cast<std::uint32_t>((R + (qt >> 1)) >> (sh - 2));
            }
        } else {
            const std::uint32_t a = sh < 32 ? static_cast<std::uint32_t>(m >> sh) % 360u : 0u;
            R = (std::uint64_t(a) << sh) | low;
            qt = std::uint64_t(90) << sh;
            n = (a + 45u) / 90u;
        }
    }  // else |v| < 2^-32 turn: no reduction (n = 0)
    // |v| = n quarters + r, |r| <= 1/8 turn, exactly.
    const int q = exact_half ? (R == 0 ? 0 : 2) : static_cast<int>(n & 3u);
    const std::uint64_t nq = exact_half ? R : qt * n;
    const bool rneg = R < nq;
    const std::uint64_t ar = rneg ? nq - R : R - nq;  // |r|
    if (ar == 0) return {{{0, 0}, {0, 0}, false, false}, true, vneg ? (4 - q) & 3 : q};
    // r in radians: ar 2^kr times pi/180 (degrees) or 2 pi (turns), both truncated to 64 bits.
    int lz = 0;
    while (!((ar << lz) >> 63)) ++lz;
    constexpr fixed_real pi_180{0x8efa351294e9c8aeu, 69}, two_pi{0xc90fdaa22168c234u, 61};
    const fixed_real r = mul_fixed(fixed_real{ar << lz, lz - kr}, turns ? two_pi : pi_180);
    const int zs = 2 * r.e - 128;
    const std::uint64_t z = zs >= 64 ? 0 : mul_hi(r.m, r.m) >> zs;
    const q63_sin_cos kk = q63_kernels(z);
    auto normalized = [](std::uint64_t t) {
        return t >> 63 ? fixed_real{t, 63} : fixed_real{t << 1, 64};
    };
    const fixed_real s = mul_fixed(r, normalized(kk.sin_over_r));
    const fixed_real c = normalized(kk.cos);
    const bool q_odd = (q & 1) != 0;
    const bool s_neg = q_odd ? (q & 2) != 0 : ((q & 2) != 0) != rneg;
    const bool c_neg = q_odd ? ((q == 1) != rneg) : (q & 2) != 0;
    return {{fixed_real{q_odd ? c.m : s.m, q_odd ? c.e : s.e},
             fixed_real{q_odd ? s.m : c.m, q_odd ? s.e : c.e}, s_neg != vneg, c_neg},
            false,
            q};
}

/// floor(a 2^63 / b) for a, b in [2^63, 2^64) (a quotient in [2^62, 2^64)): restoring division,
/// one quotient bit per step, 64-bit operations only (32-bit cores).
constexpr std::uint64_t div_q63_bitwise(std::uint64_t a, std::uint64_t b) noexcept {
    std::uint64_t r = a, q = 0;
    bool carry = false;  // bit 64 of r
    for (int i = 0; i < 64; ++i) {
        const bool ge = carry || r >= b;
        if (ge) r -= b;
        q = (q << 1) | (ge ? 1u : 0u);
        carry = (r >> 63) != 0;
        r <<= 1;
    }
    return q;
}
/// The same quotient, with the compiler's 128-bit division where it has one (64-bit targets):
/// both are the exact floor, so the bits are identical (tests/math_float_int compares them on
/// random pairs).
constexpr std::uint64_t div_q63(std::uint64_t a, std::uint64_t b) noexcept {
#if defined(__SIZEOF_INT128__)
    __extension__ typedef unsigned __int128 wide;
    return static_cast<std::uint64_t>((static_cast<wide>(a) << 63) / b);
#else
    return div_q63_bitwise(a, b);
#endif
}

/// a / b for normalized a, b: normalized, truncated (error < 2^-63 relative).
constexpr fixed_real div_fixed(fixed_real a, fixed_real b) noexcept {
    const std::uint64_t q = div_q63(a.m, b.m);  // in [2^62, 2^64)
    return q >> 63 ? fixed_real{q, 63 + a.e - b.e} : fixed_real{q << 1, 64 + a.e - b.e};
}

struct float_sin_cos_int {
    float_rounded sin, cos;
};
/// sin x and cos x for a finite float x with |x| >= 2^-12, as correctly rounded floats unless
/// not `decided` (then the nearest float to a value within 2^-58 of the exact one: the callers
/// correct those inputs from a list; bench/math checks every input).
constexpr float_sin_cos_int sincos_float_int(float x) noexcept {
    const fixed_sin_cos f = sincos_fixed(x);
    return {round_fixed(f.sin, f.sin_negative), round_fixed(f.cos, f.cos_negative)};
}
/// tan x = sin x / cos x for a finite float x with |x| >= 2^-12, within 2^-59 relative (the
/// quotient's errors and one truncation), rounded as sincos_float_int.
constexpr float_rounded tan_float_int_rounded(float x) noexcept {
    const fixed_sin_cos f = sincos_fixed(x);
    return round_fixed(div_fixed(f.sin, f.cos), f.sin_negative != f.cos_negative);
}

/// An input whose integer evaluation is not `decided`, with its correctly rounded result (bits),
/// for function `fn` (0 sin, 1 cos, 2 tan; +3 in degrees, +6 in turns; 9 atan, 10 asin, 11
/// acos). bench/math finds them by
/// checking every input against the double path: there are none, so the list holds a
/// placeholder only (fn 255).
struct float_int_correction {
    std::uint8_t fn;
    std::uint32_t x, result;
};
inline constexpr float_int_correction float_int_corrections[] = {{255u, 0u, 0u}};

constexpr float settle(int fn, float x, float_rounded r) noexcept {
    if (r.decided) return r.value;
    const std::uint32_t b = __builtin_bit_cast(std::uint32_t, x);
    for (const float_int_correction& c : float_int_corrections)
        if (c.fn == fn && c.x == b) return __builtin_bit_cast(float, c.result);
    return r.value;
}

/// float sin, cos and tan in integers (above), correctly rounded; sin(±0) = tan(±0) = ±0,
/// cos(±0) = 1, NaN for NaN and infinities. Below 2^-12, sin x and tan x round to x and cos x
/// to 1 (x^2/6, x^2/3 and x^2/2 are below half an ulp).
constexpr float sin_float_int(float x) noexcept {
    const std::uint32_t a = __builtin_bit_cast(std::uint32_t, x) & 0x7fffffffu;
    if (a >= 0x7f800000u) return __builtin_bit_cast(float, 0x7fc00000u);
    if (a < 0x39800000u) return x;
    return settle(0, x, sincos_float_int(x).sin);
}
constexpr float cos_float_int(float x) noexcept {
    const std::uint32_t a = __builtin_bit_cast(std::uint32_t, x) & 0x7fffffffu;
    if (a >= 0x7f800000u) return __builtin_bit_cast(float, 0x7fc00000u);
    if (a < 0x39800000u) return __builtin_bit_cast(float, 0x3f800000u);
    return settle(1, x, sincos_float_int(x).cos);
}

/// {sin x, cos x} from one reduction, as sin_float_int and cos_float_int.
struct float_pair {
    float sin, cos;
};
constexpr float_pair sincos_float_int_pair(float x) noexcept {
    const std::uint32_t a = __builtin_bit_cast(std::uint32_t, x) & 0x7fffffffu;
    if (a >= 0x7f800000u)
        return {__builtin_bit_cast(float, 0x7fc00000u), __builtin_bit_cast(float, 0x7fc00000u)};
    if (a < 0x39800000u) return {x, __builtin_bit_cast(float, 0x3f800000u)};
    const float_sin_cos_int r = sincos_float_int(x);
    return {settle(0, x, r.sin), settle(1, x, r.cos)};
}
constexpr float tan_float_int(float x) noexcept {
    const std::uint32_t a = __builtin_bit_cast(std::uint32_t, x) & 0x7fffffffu;
    if (a >= 0x7f800000u) return __builtin_bit_cast(float, 0x7fc00000u);
    if (a < 0x39800000u) return x;  // x^3/3 is below half an ulp
    return settle(2, x, tan_float_int_rounded(x));
}

/// sin, cos (one reduction) and tan of v degrees or v turns (finite v), correctly rounded, with
/// the double path's exact values at multiples of 90 degrees: sin(±n 180°) = ±0 (the sign of v),
/// cos(odd 90°) = +0, tan(±n 180°) = ±0 (as tan_unit), tan(odd 90°) = NaN (a pole).
constexpr float_pair sincos_unit_float_int(float v, bool turns) noexcept {
    const unit_sin_cos u = unit_sincos_fixed(v, turns);
    if (u.exact) {
        const float zero =
            __builtin_bit_cast(float, __builtin_bit_cast(std::uint32_t, v) & 0x80000000u);
        const float one = __builtin_bit_cast(float, 0x3f800000u),
                    minus_one = __builtin_bit_cast(float, 0xbf800000u);
        const float plus_zero = __builtin_bit_cast(float, 0u);
        return u.q == 0   ? float_pair{zero, one}
               : u.q == 1 ? float_pair{one, plus_zero}
               : u.q == 2 ? float_pair{zero, minus_one}
                          : float_pair{minus_one, plus_zero};
    }
    const int fn = turns ? 6 : 3;
    return {settle(fn, v, round_fixed(u.f.sin, u.f.sin_negative)),
            settle(fn + 1, v, round_fixed(u.f.cos, u.f.cos_negative))};
}
constexpr float tan_unit_float_int(float v, bool turns) noexcept {
    const unit_sin_cos u = unit_sincos_fixed(v, turns);
    if (u.exact) {
        if (u.q & 1) return __builtin_bit_cast(float, 0x7fc00000u);
        const std::uint32_t sign =
            (__builtin_bit_cast(std::uint32_t, v) & 0x80000000u) ^ (u.q == 0 ? 0u : 0x80000000u);
        return __builtin_bit_cast(float, sign);
    }
    return settle(turns ? 8 : 5, v,
                  round_fixed(div_fixed(u.f.sin, u.f.cos), u.f.sin_negative != u.f.cos_negative));
}

// --- Inverse functions: atan, asin, acos -----------------------------------------------------

/// atan(k/8) for k = 0..8 in Q64 (k = 8: pi/4), from the double-double table (2^-106): the
/// arithmetic on doubles happens in the compiler only.
struct q64_atan_table {
    std::uint64_t v[9];
    constexpr q64_atan_table() noexcept : v{} {
        for (int k = 1; k < 9; ++k) {
            const double hi = trig_constants<double>::atan_hi[k],
                         lo = trig_constants<double>::atan_lo[k];
            // hi 2^64 is an integer (hi >= 1/8: its last bit weighs >= 2^-56); lo 2^64 < 2^10.
            const double h = hi * 0x1p64, l = lo * 0x1p64;
            const std::uint64_t hu = static_cast<std::uint64_t>(h * 0x1p-32) << 32;
            const std::uint64_t hl = static_cast<std::uint64_t>(h - static_cast<double>(hu));
            const double lr = l < 0 ? l - 0.5 : l + 0.5;
            v[k] = hu + hl + static_cast<std::uint64_t>(static_cast<std::int64_t>(lr));
        }
    }
};
inline constexpr q64_atan_table q64_atan{};

/// atan(t) / t for |t| <= 1/16 from z = t^2 in Q64: 1 - z/3 + ... + z^8/17 with positive terms
/// (t_k = 1/(2k+1) - z t_(k+1)), in Q63: within 2^-62.5; truncation z^9/19 < 2^-76.
struct q63_odd_reciprocals {  // 1/(2k+1) in Q63, truncated, k = 0..8
    std::uint64_t v[9];
    constexpr q63_odd_reciprocals() noexcept : v{} {
        for (int k = 0; k < 9; ++k) v[k] = (std::uint64_t(1) << 63) / static_cast<std::uint64_t>(2 * k + 1);
    }
};
inline constexpr q63_odd_reciprocals q63_odd{};
constexpr std::uint64_t q63_atan_kernel(std::uint64_t z) noexcept {
    std::uint64_t t = q63_odd.v[8];
    for (int k = 7; k >= 0; --k) t = q63_odd.v[k] - mul_hi(z, t);
    return t;
}

/// t = a for |a| <= 1/16 (normalized): atan(a), normalized.
constexpr fixed_real atan_small(fixed_real a) noexcept {
    const int zs = 2 * a.e - 128;
    const std::uint64_t z = zs >= 64 ? 0 : mul_hi(a.m, a.m) >> zs;
    const std::uint64_t p = q63_atan_kernel(z);  // in [0.99, 1]
    return mul_fixed(a, p >> 63 ? fixed_real{p, 63} : fixed_real{p << 1, 64});
}

/// v (normalized) as a Q64 fraction, v < 1 (truncated).
constexpr std::uint64_t to_q64(fixed_real v) noexcept {
    return v.e - 64 >= 64 ? 0 : v.m >> (v.e - 64);
}
/// A Q64 fraction as a normalized fixed_real (q != 0).
constexpr fixed_real from_q64(std::uint64_t q) noexcept {
    int lz = 0;
    while (!((q << lz) >> 63)) ++lz;
    return {q << lz, 64 + lz};
}

/// atan(v) for v > 0 (normalized), normalized, within 2^-59.5 relative: for v > 1, pi/2 -
/// atan(1/v) (1/v within 2^-63); w <= 1 reduced by the nearest k/8: atan w = atan(k/8) +
/// atan t, t = (w - k/8)/(1 + w k/8), |t| <= 1/16, summed in Q64 (each term within 2^-63.5,
/// the sum >= 1/16) or, for k = 0, atan_small alone; pi/2 - that in Q62.
constexpr fixed_real atan_fixed(fixed_real v) noexcept {
    const bool inv = v.e < 63 || (v.e == 63 && v.m > (std::uint64_t(1) << 63));
    const fixed_real w = inv ? div_fixed(fixed_real{std::uint64_t(1) << 63, 63}, v) : v;
    // w <= 1; w = 1 exactly only for v = 1: atan 1 = pi/4 (k = 8, t = 0).
    const bool one = w.e == 63;
    const std::uint64_t wq = one ? 0 : to_q64(w);                  // w in Q64 (w < 1)
    const int k = one ? 8 : static_cast<int>((wq >> 60) + 1) / 2;  // nearest k/8
    fixed_real a;                                                  // atan w
    bool a_is_q64 = false;
    std::uint64_t aq = 0;
    if (k == 0) {
        a = atan_small(w);
    } else if (one) {
        aq = q64_atan.v[8];
        a_is_q64 = true;
    } else {
        // c = k/8 in Q64; c = 1 (k = 8) does not fit: w - 1 = -(2^64 - wq), w c = w.
        const std::uint64_t cq = static_cast<std::uint64_t>(k) << 61;
        const bool dneg = k == 8 || wq < cq;
        const std::uint64_t dq = k == 8 ? ~wq + 1 : dneg ? cq - wq : wq - cq;  // |w - c|, exact
        // 1 + w c in Q63 (< 2): 2^63 + (w c in Q63).
        const std::uint64_t wc = k == 8 ? wq : mul_hi(wq, cq);
        const std::uint64_t den = (std::uint64_t(1) << 63) + (wc >> 1);
        std::uint64_t at = 0;
        if (dq != 0) {
            const fixed_real t = div_fixed(from_q64(dq), fixed_real{den, 63});
            at = to_q64(atan_small(t));
        }
        aq = dneg ? q64_atan.v[k] - at : q64_atan.v[k] + at;
        a_is_q64 = true;
    }
    if (!inv) return a_is_q64 ? from_q64(aq) : a;
    // pi/2 - atan w in Q62 (pi/2 < 2).
    constexpr std::uint64_t pio2_q62 = 0x6487ed5110b4611au;  // pi/2 2^62, truncated
    const std::uint64_t a62 = a_is_q64 ? aq >> 2 : (a.e - 62 >= 64 ? 0 : a.m >> (a.e - 62));
    const std::uint64_t r = pio2_q62 - a62;
    int lz = 0;
    while (!((r << lz) >> 63)) ++lz;
    return {r << lz, 62 + lz};
}

constexpr float atan_float_int(float x) noexcept {
    const std::uint32_t bx = __builtin_bit_cast(std::uint32_t, x);
    const std::uint32_t a = bx & 0x7fffffffu, sign = bx & 0x80000000u;
    if (a > 0x7f800000u) return __builtin_bit_cast(float, 0x7fc00000u);  // NaN
    if (a < 0x39800000u) return x;                                       // x^3/3 below half an ulp
    if (a >= 0x4c800000u)
        return __builtin_bit_cast(float, sign | 0x3fc90fdbu);  // |x| >= 2^26: pi/2
    const std::uint32_t ex = a >> 23, m = (a & 0x7fffffu) | 0x800000u;
    const fixed_real v{std::uint64_t(m) << 40, 190 - static_cast<int>(ex)};
    return settle(9, x, round_fixed(atan_fixed(v), sign != 0));
}

/// sqrt(1 - x^2) for a float 2^-50 <= |x| < 1, x = m 2^k (m < 2^24): 1 - x^2 = N 2^(2k) with
/// the integer N = 2^(-2k) - m^2 < 2^100, exact; its square root from the top 128 bits of N 4^j
/// bit by bit: normalized, truncated (within 2^-63 relative).
constexpr fixed_real sqrt_one_minus_square_fixed(std::uint32_t m, int k) noexcept {
    const int s2 = -2 * k;  // 48 .. 100
    const u128 one =
        s2 >= 64 ? u128{std::uint64_t(1) << (s2 - 64), 0} : u128{0, std::uint64_t(1) << s2};
    u128 n = one - u128{0, std::uint64_t(m) * m};
    // Normalize: shift left by an even amount so that the top bit pair is nonzero.
    int j = 0;
    while (!(n.hi >> 62)) {
        n = shl(n, 2);
        ++j;
    }
    // Bitwise integer square root of n (< 2^128): 64 result bits.
    std::uint64_t root = 0;
    u128 rem{0, 0};
    for (int i = 0; i < 64; ++i) {
        rem = shl(rem, 2) + u128{0, n.hi >> 62};
        n = shl(n, 2);
        const u128 trial = u128{root >> 62, root << 2} + u128{0, 1};  // 4 root + 1
        root <<= 1;
        if (!(rem.hi < trial.hi || (rem.hi == trial.hi && rem.lo < trial.lo))) {
            rem = rem - trial;
            root |= 1;
        }
    }
    // sqrt(N) = root 2^-j, so sqrt(1 - x^2) = root 2^(k - j).
    return {root, j - k};
}

constexpr float asin_float_int(float x) noexcept {
    const std::uint32_t bx = __builtin_bit_cast(std::uint32_t, x);
    const std::uint32_t a = bx & 0x7fffffffu, sign = bx & 0x80000000u;
    if (a > 0x3f800000u) return __builtin_bit_cast(float, 0x7fc00000u);  // |x| > 1, NaN
    if (a < 0x39800000u) return x;                                       // x^3/6 below half an ulp
    if (a == 0x3f800000u) return __builtin_bit_cast(float, sign | 0x3fc90fdbu);  // pi/2
    const std::uint32_t ex = a >> 23, m = (a & 0x7fffffu) | 0x800000u;
    const fixed_real ratio =
        div_fixed(fixed_real{std::uint64_t(m) << 40, 190 - static_cast<int>(ex)},
                  sqrt_one_minus_square_fixed(m, static_cast<int>(ex) - 150));
    return settle(10, x, round_fixed(atan_fixed(ratio), sign != 0));
}

constexpr float acos_float_int(float x) noexcept {
    const std::uint32_t bx = __builtin_bit_cast(std::uint32_t, x);
    const std::uint32_t a = bx & 0x7fffffffu;
    const bool neg = (bx >> 31) != 0;
    if (a > 0x3f800000u) return __builtin_bit_cast(float, 0x7fc00000u);              // |x| > 1, NaN
    if (a == 0x3f800000u) return __builtin_bit_cast(float, neg ? 0x40490fdbu : 0u);  // pi, +0
    if (a < 0x32000000u) return __builtin_bit_cast(float, 0x3fc90fdbu);  // |x| < 2^-27: pi/2
    const std::uint32_t ex = a >> 23, m = (a & 0x7fffffu) | 0x800000u;
    const fixed_real t =
        atan_fixed(div_fixed(sqrt_one_minus_square_fixed(m, static_cast<int>(ex) - 150),
                             fixed_real{std::uint64_t(m) << 40, 190 - static_cast<int>(ex)}));
    if (!neg) return settle(11, x, round_fixed(t, false));
    // pi - t in Q62 (t < pi/2).
    constexpr std::uint64_t pi_q62 = 0xc90fdaa22168c234u;  // pi 2^62, truncated
    const std::uint64_t r = pi_q62 - (t.e - 62 >= 64 ? 0 : t.m >> (t.e - 62));
    int lz = 0;
    while (!((r << lz) >> 63)) ++lz;
    return settle(11, x, round_fixed(fixed_real{r << lz, 62 + lz}, false));
}

/// A finite nonzero float's magnitude as mantissa and exponent, subnormals normalized:
/// |x| = m 2^(e - 23), m in [2^23, 2^24).
struct float_parts {
    std::uint32_t m;
    int e;
};
constexpr float_parts parts_of(std::uint32_t a) noexcept {
    std::uint32_t m = a & 0x7fffffu;
    int e = static_cast<int>(a >> 23) - 127;
    if (e == -127) {  // subnormal: normalize
        e = -126;
        while (!(m & 0x800000u)) {
            m <<= 1;
            --e;
        }
    } else {
        m |= 0x800000u;
    }
    return {m, e};
}

/// float atan2 in integers (targets without a double FPU), correctly rounded with the bits of
/// atan2_float (math/inverse_trig.hpp), which it follows step by step: Annex F's values for
/// zeros, infinities and NaN; for x > 0 and |y/x| < 2^-26 (exponents 27 apart) the quotient,
/// exactly rounded from a truncated 64-bit quotient (it is a float midpoint exactly or at least
/// 2^15 of its units from one, so round_fixed decides unless it is exactly one: then toward
/// zero); elsewhere m pi/2 -+ atan(n / d), n <= d, in fixed point (atan_fixed, within 2^-59.5;
/// the octant's constants and sums in Q62 add 2^-61.6: within round_fixed's 2^-58) and, where
/// round_fixed cannot decide, the 192-bit path of double's atan2 (inverse_trig_wide, integers
/// only) rounded to float once.
constexpr float atan2_float_int(float y, float x) noexcept {
    const std::uint32_t by = __builtin_bit_cast(std::uint32_t, y), bx = __builtin_bit_cast(std::uint32_t, x);
    const std::uint32_t ay = by & 0x7fffffffu, ax = bx & 0x7fffffffu, sign = by & 0x80000000u;
    const bool xneg = (bx >> 31) != 0;
    constexpr std::uint32_t inf = 0x7f800000u, pi = 0x40490fdbu, pio2 = 0x3fc90fdbu, pio4 = 0x3f490fdbu,
                            three_pio4 = 0x4016cbe4u;
    if (ay > inf || ax > inf) return __builtin_bit_cast(float, 0x7fc00000u);  // NaN
    if (ay == 0) return __builtin_bit_cast(float, sign | (xneg ? pi : 0u));
    if (ay == inf) return __builtin_bit_cast(float, sign | (ax == inf ? (xneg ? three_pio4 : pio4) : pio2));
    if (ax == inf) return __builtin_bit_cast(float, sign | (xneg ? pi : 0u));
    if (ax == 0) return __builtin_bit_cast(float, sign | pio2);
    const float_parts py = parts_of(ay), px = parts_of(ax);
    const fixed_real fy{std::uint64_t(py.m) << 40, 63 - py.e}, fx{std::uint64_t(px.m) << 40, 63 - px.e};
    if (!xneg && px.e - py.e >= 27) {
        const fixed_real q = div_fixed(fy, fx);
        const float_rounded r = round_fixed(q, sign != 0);
        // An exact midpoint (the quotient is exact, so round_fixed rounded it up): toward zero.
        return r.decided ? r.value : __builtin_bit_cast(float, __builtin_bit_cast(std::uint32_t, r.value) - 1u);
    }
    const bool steep = py.e > px.e || (py.e == px.e && py.m > px.m), minus = steep != xneg;
    const fixed_real n = steep ? fx : fy, d = steep ? fy : fx;
    const int m = steep ? 1 : xneg ? 2 : 0;
    const fixed_real a = atan_fixed(div_fixed(n, d));
    fixed_real v = a;
    if (m != 0) {
        // m pi/2 -+ a in Q62 (< 2.4).
        constexpr std::uint64_t pio2_q62 = 0x6487ed5110b4611au;  // pi/2 2^62, truncated
        const std::uint64_t a62 = a.e - 62 >= 64 ? 0 : a.m >> (a.e - 62);
        const std::uint64_t base = m == 1 ? pio2_q62 : 2 * pio2_q62, r = minus ? base - a62 : base + a62;
        int lz = 0;
        while (!((r << lz) >> 63)) ++lz;
        v = fixed_real{r << lz, 62 + lz};
    }
    const float_rounded r = round_fixed(v, sign != 0);
    if (r.decided) return r.value;
    const float_parts pn = steep ? px : py, pd = steep ? py : px;
    const wide_float w = inverse_trig_wide(make_wide(std::uint64_t(pn.m) << 40, 0, 0, 0, pn.e, false),
                                           make_wide(std::uint64_t(pd.m) << 40, 0, 0, 0, pd.e, false), m, minus);
    const float f = to_nearest<float>(w);
    return sign != 0 ? -f : f;
}

}  // namespace cxform::detail
