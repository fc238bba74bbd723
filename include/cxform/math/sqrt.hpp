// cxform — constexpr, correctly rounded square root (float, double, x87 and binary128 long
// double).
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <bit>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "../scalar.hpp"
#include "detail/fp.hpp"
#include "detail/overloads.hpp"

CXFORM_FP_BEGIN

namespace cxform {

namespace detail {
// The integer word of the midpoint test: 64 bits for p <= 58 (float, double), else 128: the
// compiler's unsigned __int128 for x87 long double where it exists, otherwise (and always for
// binary128, so that the one limb path is the one CI runs) detail::u128, two 64-bit limbs.
#if defined(__SIZEOF_INT128__) && !defined(CXFORM_DETAIL_SQRT_LIMBS)
__extension__ typedef unsigned __int128 uint128;
template <int p>
using sqrt_word = std::conditional_t<(p + 6 <= 64), std::uint64_t,
                                     std::conditional_t<(p <= 64), uint128, u128>>;
#else
template <int p>
using sqrt_word = std::conditional_t<(p + 6 <= 64), std::uint64_t, u128>;
#endif

// Newton for sqrt(m), m in [1, 4), to within one ulp. Chord of sqrt on [1, 2] and on [2, 4]:
// relative error below 1.5 %, so three Newton steps give 2^-50, four 2^-100 and five 2^-200
// (quadratic convergence), before rounding.
#define CXFORM_DETAIL_SQRT_NEWTON(T, p, m, r)                                                   \
    T r = m < T(2) ? T(0.41421356237309504880L) * m + T(0.58578643762690495120L)               \
                   : T(0.29289321881345247560L) * m + T(0.82842712474619009760L);              \
    r = T(0.5) * (r + m / r);                                                                   \
    r = T(0.5) * (r + m / r);                                                                   \
    r = T(0.5) * (r + m / r);                                                                   \
    if constexpr (p > 53) r = T(0.5) * (r + m / r);                                             \
    r = T(0.5) * (r + m / r)

// sqrt(m) for m in [1, 4), correctly rounded: Newton in T to within one ulp, then an exact
// integer test of the two neighbouring midpoints. With r = R u (u = 2^(1-p)), m = M u:
// m > (r + u/2)^2  <=>  M 2^(p+1) > (2R + 1)^2. Both sides are near 2^(2p+2) but their difference
// is below 2^(p+5), so arithmetic modulo 2^64 (p <= 58) or 2^128 (p <= 122) gives it exactly.
template <class T>
    requires(!std::is_same_v<sqrt_word<digits<T>>, u128>)
constexpr T sqrt_unit(T m) noexcept {
    constexpr int p = digits<T>;
    constexpr T one_over_u = pow2<T>(p - 1);
    CXFORM_DETAIL_SQRT_NEWTON(T, p, m, r);
    // M 2^(p+1) = m 2^(2p), built from a 64-bit integer in both halves of [1, 4); the sign of
    // a difference known to be small is the top bit of its modular value. The difference is
    // below 2^(p+5): 64-bit arithmetic suffices for double, long double needs 128 bits.
    using U = sqrt_word<p>;
    static_assert(p + 6 <= 8 * static_cast<int>(sizeof(U)), "cxform::sqrt: word too narrow");
    constexpr U top = U(1) << (8 * sizeof(U) - 1);
    auto R = static_cast<U>(r * one_over_u);  // up to 2^p: r may round to 2
    const U M2 = m < T(2)
        ? static_cast<U>(static_cast<std::uint64_t>(m * one_over_u)) << (p + 1)
        : static_cast<U>(static_cast<std::uint64_t>(m * (one_over_u / 2))) << (p + 2),
            up = 2 * R + 1, dn = 2 * R - 1;
    if (((M2 - up * up) & top) == 0 && M2 != up * up) {
        ++R;
    } else if (((M2 - dn * dn) & top) != 0) {
        --R;
    }
    return static_cast<T>(R) / one_over_u;
}

// The same test in two 64-bit limbs (binary128; x87 long double without __int128, e.g. 32-bit
// x86): M and R have up to 113 bits, built from and returned to T in exact 64-bit halves.
template <class T>
    requires std::is_same_v<sqrt_word<digits<T>>, u128>
constexpr T sqrt_unit(T m) noexcept {
    constexpr int p = digits<T>;
    static_assert(p + 6 <= 128, "cxform::sqrt: word too narrow");
    constexpr T one_over_u = pow2<T>(p - 1);
    CXFORM_DETAIL_SQRT_NEWTON(T, p, m, r);
    constexpr u128 one{0, 1};
    u128 R = to_u128(r * one_over_u);  // up to 2^p: r may round to 2
    const u128 M2 = m < T(2) ? shl(to_u128(m * one_over_u), p + 1)
                             : shl(to_u128(m * (one_over_u / 2)), p + 2),
               up = shl(R, 1) + one, dn = shl(R, 1) - one;
    const u128 up2 = up * up, dn2 = dn * dn;
    if (((M2 - up2).hi >> 63) == 0 && !(M2 == up2)) {
        R = R + one;
    } else if (((M2 - dn2).hi >> 63) != 0) {
        R = R - one;
    }
    return from_u128<T>(R) / one_over_u;
}
#undef CXFORM_DETAIL_SQRT_NEWTON

// The target's square-root instruction for T, used at run time where there is one: IEEE 754
// requires it to be correctly rounded, like sqrt_unit, so both give the same bits. SSE (x86),
// AArch64, Arm VFP (single: Cortex-M4F; double: VFPv3-D16 and up), RISC-V F/D. Elsewhere
// (Cortex-M0, soft float, x87 long double) the software path runs at run time too.
#if defined(__SSE2_MATH__) || defined(__aarch64__) || (defined(__ARM_FP) && (__ARM_FP & 8)) || \
    (defined(__riscv_fdiv) && defined(__riscv_flen) && __riscv_flen >= 64)
inline constexpr bool sqrt_instruction_double = true;
#else
inline constexpr bool sqrt_instruction_double = false;
#endif
#if defined(__SSE_MATH__) || defined(__aarch64__) || (defined(__ARM_FP) && (__ARM_FP & 4)) || \
    (defined(__riscv_fdiv) && defined(__riscv_flen))
inline constexpr bool sqrt_instruction_float = true;
#else
inline constexpr bool sqrt_instruction_float = false;
#endif
template <class T>
inline constexpr bool has_sqrt_instruction = (std::is_same_v<T, double> && sqrt_instruction_double) ||
                                             (std::is_same_v<T, float> && sqrt_instruction_float);

/// The instruction, for x > 0 (finite or +inf) only, where it agrees with sqrt_unit bit for bit
/// (zeros, negatives and NaN keep the software path: their NaN encodings may differ). An asm on
/// Arm and x86, so that no errno fallback call into a C library is emitted (firmware has none;
/// elsewhere it costs a test, a call and a stack frame in every caller: docs/math.md).
/// Only called where has_sqrt_instruction<T> (other types return x: never reached).
template <class T>
[[nodiscard, gnu::always_inline]] inline T sqrt_instruction(T x) noexcept {
    if constexpr (!has_sqrt_instruction<T>) {
        return x;
    } else {
#if defined(__arm__) && defined(__ARM_FP)
        T r;
        if constexpr (std::is_same_v<T, float>) {
            __asm__("vsqrt.f32 %0, %1" : "=t"(r) : "t"(x));
        } else {
            __asm__("vsqrt.f64 %P0, %P1" : "=w"(r) : "w"(x));
        }
        return r;
#elif defined(__SSE2_MATH__)
        if constexpr (std::is_same_v<T, float>) {
            __asm__("sqrtss %0, %0" : "+x"(x));
        } else {
            __asm__("sqrtsd %0, %0" : "+x"(x));
        }
        return x;
#else
        if constexpr (std::is_same_v<T, float>) {
            return __builtin_sqrtf(x);
        } else {
            return __builtin_sqrt(x);
        }
#endif
    }
}
}  // namespace detail

/// Square root of x, correctly rounded (round to nearest: at most 0.5 ulp, proved by an exact
/// integer midpoint test, checked against MPFR). sqrt(±0) = ±0, sqrt(+inf) = +inf,
/// sqrt(x < 0) = NaN, sqrt(NaN) = NaN. At run time the target's square-root instruction where it
/// has one (the same bits: both are correctly rounded). Otherwise float is computed in double and
/// rounded once more, which is still correctly rounded (53 >= 2*24 + 2).
template <ieee_floating T>
[[nodiscard]] constexpr T sqrt(T x) noexcept {
    // The instruction is chosen inside statements the software path has anyway, with the
    // builtin rather than std::is_constant_evaluated() (a call): a constant evaluation spends
    // no extra Clang step on it (a table of 4096 slerps sits near the default step limit).
    if constexpr (!std::is_same_v<T, detail::eval_t<T>>) {
        return detail::has_sqrt_instruction<T> && !__builtin_is_constant_evaluated() && x > T(0)
                   ? detail::sqrt_instruction(x)
                   : static_cast<T>(cxform::sqrt(static_cast<detail::eval_t<T>>(x)));
    } else {
        if (!(x > T(0)) || (detail::has_sqrt_instruction<T> && !__builtin_is_constant_evaluated()))
            return x > T(0) ? detail::sqrt_instruction(x)
                 : detail::exactly_equal(x, T(0)) ? x : std::numeric_limits<T>::quiet_NaN();
        if (!(x <= (std::numeric_limits<T>::max)())) return x;  // +inf
        if constexpr (std::is_same_v<T, double>) {
            // Exponent games on the bits directly: few constexpr steps.
            const bool sub = x < (std::numeric_limits<double>::min)();
            const auto b = std::bit_cast<std::uint64_t>(sub ? x * 0x1p54 : x);
            const int e = static_cast<int>(b >> 52) - 1023 - (sub ? 54 : 0);
            const int k = (e >= 0 ? e : e - 1) / 2;  // floor(e / 2)
            const double r = detail::sqrt_unit(std::bit_cast<double>(
                (b & 0x000fffffffffffffu) | (static_cast<std::uint64_t>(1023 + e - 2 * k) << 52)));
            const auto kbits = static_cast<std::uint64_t>(static_cast<std::int64_t>(k)) << 52;
            return std::bit_cast<double>(std::bit_cast<std::uint64_t>(r) + kbits);
        } else {
            const int e = detail::exponent_of(x);
            const int k = (e >= 0 ? e : e - 1) / 2;  // floor(e / 2)
            return detail::scale_by_pow2(detail::sqrt_unit(detail::scale_by_pow2(x, -2 * k)), k);
        }
    }
}

// Plain overloads, so that `using namespace cxform;` next to <cmath> never silently calls the C
// library's function instead (math/detail/overloads.hpp says why and what happens).
CXFORM_DETAIL_MATH_OVERLOADS(1, sqrt)

}  // namespace cxform

CXFORM_FP_END
