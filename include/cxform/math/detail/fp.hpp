// cxform — internals of the constexpr math: contraction-proof products, error-free
// transformations (two_sum, two_prod), exponent tools that work in constant evaluation for
// float, double, x87 and binary128 long double (Clang cannot std::bit_cast x87 values at compile
// time), and a 128-bit word made of two 64-bit limbs for targets without __int128.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <bit>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "../../config.hpp"
#include "../../scalar.hpp"

// Products that feed a sum are written CXFORM_MUL(a, b) (detail/fp_semantics.hpp).

CXFORM_FP_BEGIN

namespace cxform::detail {

/// An unevaluated sum hi + lo with |lo| <= ulp(hi)/2 (double-T arithmetic).
template <class T>
struct dd {
    T hi;
    T lo;
};

/// Precision of T in bits (24, 53, 64, 113).
template <class T>
inline constexpr int digits = std::numeric_limits<T>::digits;

/// True when T has IEEE binary64's format (double; long double on ARM, MSVC, ...).
template <class T>
inline constexpr bool is_binary64 =
    digits<T> == 53 && std::numeric_limits<T>::max_exponent == 1024;

/// The type the math is evaluated in: float in double (rounded once at the end), any binary64
/// type as double, x87 and IEEE binary128 long double as themselves.
template <class T>
struct eval_type {
    static_assert(CXFORM_LONG_DOUBLE_MATH || digits<T> != 113,
                  "cxform math: long double is IEEE binary128 on this target (AArch64, RISC-V "
                  "Linux) and CXFORM_LONG_DOUBLE_MATH is 0: use double");
    static_assert(digits<T> == 24 || digits<T> == 53 || digits<T> == 64 || digits<T> == 113,
                  "cxform math: unsupported floating-point format");
    using type = std::conditional_t<std::is_same_v<T, float> || is_binary64<T>, double, T>;
};
template <class T>
using eval_t = typename eval_type<T>::type;

/// a + b = s + e exactly (Knuth), for any a, b (no overflow).
template <class T>
[[nodiscard]] constexpr dd<T> two_sum(T a, T b) noexcept {
    const T s = a + b;
    const T bb = s - a;
    return {s, (a - (s - bb)) + (b - bb)};
}

/// a + b = s + e exactly when |a| >= |b| or a == 0 (Dekker).
template <class T>
[[nodiscard]] constexpr dd<T> fast_two_sum(T a, T b) noexcept {
    const T s = a + b;
    return {s, b - (s - a)};
}

}  // namespace cxform::detail

// Where double's fused multiply-add is one instruction (GCC's __FP_FAST_FMA; x86 built with FMA,
// e.g. -march=haswell or -march=x86-64-v3; AArch64; RISC-V with D), run-time code forms the
// exact error of a double product with it instead of Dekker's splits (2 instructions instead of
// 17). Both give the exact error (within two_prod's precondition), so every value, hence every
// bit, is the same; constant evaluation keeps the splits (tests/math_fma compares the two).
// CXFORM_DETAIL_FAST_FMA=0 keeps the splits at run time too.
#ifndef CXFORM_DETAIL_FAST_FMA
#  if defined(__FP_FAST_FMA) || defined(__FMA__) ||                  \
      (defined(__aarch64__) && defined(__ARM_FEATURE_FMA)) ||        \
      (defined(__riscv_flen) && __riscv_flen >= 64)
#    define CXFORM_DETAIL_FAST_FMA 1
#  else
#    define CXFORM_DETAIL_FAST_FMA 0
#  endif
#endif

// The float functions' run-time fast paths (plain double evaluations rounded once to float:
// trig.hpp, inverse_trig.hpp) are written once with madd<Fused> below: separate products and
// sums, or fused multiply-adds where FMA is an instruction. Where the build does not enable FMA
// but the CPU may have it (x86-64 with GCC or Clang, hosted), each fast path also has a clone
// compiled for FMA (CXFORM_DETAIL_FMA_CLONE), and each call takes it when
// __builtin_cpu_supports("fma") says so, as glibc's ifunc picks its own FMA variants: that is
// CXFORM_DETAIL_FMA_DISPATCH. Both evaluations are within the fast path's proved bound and its
// rounding test then returns the correctly rounded float, so the bits are the same either way
// (tests/math_trig.cpp compares them; bench/math/exhaustive_float.sh checks every input).
// Before the C runtime has identified the CPU (static initialisers of other libraries), the
// test reads "no FMA": the separate path, the same bits. Define CXFORM_NO_FMA_DISPATCH to
// compile the clones out (freestanding x86-64 builds without libgcc's __cpu_model).
// CXFORM_DETAIL_FUSED_OR(fused, separate): the clone's call where there is dispatch and the CPU
// has FMA, else `separate` (the evaluation as the build compiles it: the "default" clone,
// CXFORM_DETAIL_DEFAULT_CLONE, out of line where there is dispatch, so that a public function,
// the test and two calls, inlines into its caller and the test can leave a loop). The
// correctly rounded double functions have clones too (CXFORM_DETAIL_FMA_CLONE_FLAT: the whole
// function inlined into it but its cold accurate path, so that all of it is compiled for
// FMA): there the exact product errors are fused multiply-adds (`Fused` below), the same
// values as Dekker's splits, so every intermediate value is the same.
// CXFORM_DETAIL_DOUBLE_FUSED_OR(T, fused, impl) takes the clone for T = double at run time
// where the CPU has FMA, else `impl`, in one expression (no constexpr step more for Clang). GCC
// only (CXFORM_DETAIL_DOUBLE_FMA_DISPATCH): Clang 14's flatten leaves the kernels out of line,
// compiled without FMA (calls to the C library's fma), and with them forced inline, Clang's
// -funsafe-math-optimizations (no macro to stop the build on) let its back end re-associate the
// double-double sums (tests/determinism: other bits on x86-64 and AArch64). The float clones
// keep the bits on Clang too (any evaluation within the bound gives the same float).
#if !defined(CXFORM_NO_FMA_DISPATCH) && !CXFORM_DETAIL_FAST_FMA && defined(__x86_64__) && \
    defined(__GNUC__) && __STDC_HOSTED__ && !defined(__FAST_MATH__)
#  define CXFORM_DETAIL_FMA_DISPATCH 1
#  define CXFORM_DETAIL_FMA_CLONE [[gnu::target("fma"), gnu::noinline]] inline
#  define CXFORM_DETAIL_CPU_HAS_FMA() __builtin_cpu_supports("fma")
#  define CXFORM_DETAIL_FUSED_OR(fused, separate) (CXFORM_DETAIL_CPU_HAS_FMA() ? (fused) : (separate))
#  define CXFORM_DETAIL_DEFAULT_CLONE [[gnu::noinline]] inline
#else
#  define CXFORM_DETAIL_FMA_DISPATCH 0
#  define CXFORM_DETAIL_FUSED_OR(fused, separate) (separate)
#  define CXFORM_DETAIL_DEFAULT_CLONE [[gnu::always_inline]] inline
#endif
#if CXFORM_DETAIL_FMA_DISPATCH && !defined(__clang__)
#  define CXFORM_DETAIL_DOUBLE_FMA_DISPATCH 1
#  define CXFORM_DETAIL_FMA_CLONE_FLAT [[gnu::target("fma"), gnu::noinline, gnu::flatten]] inline
#  define CXFORM_DETAIL_DOUBLE_FUSED_OR(T, fused, impl)                                          \
      (std::is_same_v<T, double> && !__builtin_is_constant_evaluated() && CXFORM_DETAIL_CPU_HAS_FMA() \
           ? static_cast<T>(fused)                                                              \
           : (impl))
#else
#  define CXFORM_DETAIL_DOUBLE_FMA_DISPATCH 0
#  define CXFORM_DETAIL_DOUBLE_FUSED_OR(T, fused, impl) (impl)
#endif

/// a * b - p for doubles a, b and p = a * b rounded, exactly (two_prod's precondition): the fused
/// multiply-add (fused_product_error) at run time where `fused` (a constant: the code is
/// compiled for FMA, CXFORM_DETAIL_FAST_FMA or an FMA clone), else `splits` (the same value by
/// exact split products). A macro, so that the constant evaluator meets only `splits`.
#define CXFORM_DETAIL_PRODUCT_ERROR(fused, a, b, p, splits)                                     \
    ((fused) && !__builtin_is_constant_evaluated() ? ::cxform::detail::fused_product_error((a), (b), (p)) \
                                                   : (splits))

/// The default of the `Fused` parameters below: whether the build itself has FMA.
#define CXFORM_DETAIL_FUSED_DEFAULT (CXFORM_DETAIL_FAST_FMA != 0)

namespace cxform::detail {

/// a * b - p by the fused multiply-add, for double at run time (two_prod and
/// CXFORM_DETAIL_PRODUCT_ERROR; never called for other types: it returns 0 for them).
template <class T>
[[nodiscard]] constexpr T fused_product_error(T a, T b, T p) noexcept {
    if constexpr (std::is_same_v<T, double>) {
        return __builtin_fma(a, b, -p);
    } else {
        (void)a, (void)b, (void)p;
        return T(0);
    }
}

/// a * b + c for floats or doubles at run time (the float fast paths): one rounding when
/// `Fused` (an FMA instruction where the code is compiled for FMA: CXFORM_DETAIL_FAST_FMA or a
/// CXFORM_DETAIL_FMA_CLONE), else the pinned product and the sum, two roundings. The fast paths'
/// error bounds count both roundings, so they hold for either. Never constant-evaluated.
template <bool Fused, class T>
    requires(std::is_same_v<T, float> || std::is_same_v<T, double>)
[[nodiscard, gnu::always_inline]] inline T madd(T a, T b, T c) noexcept {
    if constexpr (!Fused)
        return CXFORM_DETAIL_MUL_RUN_TIME(a, b) + c;
    else if constexpr (std::is_same_v<T, float>)
        return __builtin_fmaf(a, b, c);
    else
        return __builtin_fma(a, b, c);
}

/// a * b = p + e exactly (Dekker/Veltkamp split; for double at run time the fused multiply-add
/// when `Fused`, the code being compiled for FMA: the same e).
/// Precondition: |a|, |b| well inside the range (no overflow of a * 2^ceil(p/2), no underflow).
template <class T, bool Fused = CXFORM_DETAIL_FUSED_DEFAULT>
[[nodiscard]] constexpr dd<T> two_prod(T a, T b) noexcept {
    constexpr T splitter = T((std::uint64_t(1) << ((digits<T> + 1) / 2)) + 1);
    const T ta = CXFORM_MUL(splitter, a);
    const T ah = ta - (ta - a), al = a - ah;
    const T tb = CXFORM_MUL(splitter, b);
    const T bh = tb - (tb - b), bl = b - bh;
    const T p = CXFORM_MUL(a, b);
    // One return statement either way: no constexpr step more for Clang.
    return {p, CXFORM_DETAIL_PRODUCT_ERROR((std::is_same_v<T, double> && Fused), a, b, p,
                                           ((CXFORM_MUL(ah, bh) - p) + CXFORM_MUL(ah, bl) +
                                            CXFORM_MUL(al, bh)) + CXFORM_MUL(al, bl))};
}

/// (a.hi + a.lo) / (b.hi + b.lo) as a dd, relative error about 2^(-2p+2).
template <class T, bool Fused = CXFORM_DETAIL_FUSED_DEFAULT>
[[nodiscard]] constexpr dd<T> dd_div(dd<T> a, dd<T> b) noexcept {
    const T q = a.hi / b.hi;
    const dd<T> qb = two_prod<T, Fused>(q, b.hi);
    const T r = (((a.hi - qb.hi) - qb.lo) + a.lo) - CXFORM_MUL(q, b.lo);
    return fast_two_sum(q, r / (b.hi + b.lo));
}

/// -(a.hi + a.lo), exactly.
template <class T>
[[nodiscard]] constexpr dd<T> operator-(dd<T> a) noexcept { return {-a.hi, -a.lo}; }

/// (a.hi + a.lo) + (b.hi + b.lo) as a dd, relative error about 2^(-2p+1) where a and b do not
/// nearly cancel (|a + b| >= |a| / 2 or so).
template <class T>
[[nodiscard]] constexpr dd<T> dd_add(dd<T> a, dd<T> b) noexcept {
    const dd<T> s = two_sum(a.hi, b.hi);
    return fast_two_sum(s.hi, s.lo + (a.lo + b.lo));
}

/// (a.hi + a.lo) * (b.hi + b.lo) as a dd, relative error about 2^(-2p+2) (two_prod's range).
template <class T>
[[nodiscard]] constexpr dd<T> dd_mul(dd<T> a, dd<T> b) noexcept {
    const dd<T> p = two_prod(a.hi, b.hi);
    return fast_two_sum(p.hi, p.lo + (CXFORM_MUL(a.hi, b.lo) + CXFORM_MUL(a.lo, b.hi)));
}

}  // namespace cxform::detail

/// v (a T, 0 <= v < 2^(p-2)) rounded to an integer, as T: the sum with round_magic does it.
/// GCC's -ffast-math (-fassociative-math) folds that sum back to v, so there, and only there
/// (cxform's IEEE region keeps Clang's exact), it is a conversion to a 64-bit integer instead
/// (|v| < 2^62). A macro, so that it costs Clang no constexpr step.
#if defined(__FAST_MATH__) && !defined(__clang__)
#  define CXFORM_DETAIL_NEAREST_INTEGER(T, v) static_cast<T>(static_cast<std::int64_t>((v) + T(0.5)))
#else
#  define CXFORM_DETAIL_NEAREST_INTEGER(T, v) \
      (((v) + ::cxform::detail::round_magic<T>) - ::cxform::detail::round_magic<T>)
#endif

namespace cxform::detail {

/// 2^k as T, for k in T's normal exponent range (exact).
template <class T>
[[nodiscard]] constexpr T pow2(int k) noexcept {
    if constexpr (std::is_same_v<T, float>) {
        return std::bit_cast<float>(static_cast<std::uint32_t>(k + 127) << 23);
    } else if constexpr (std::is_same_v<T, double>) {
        return std::bit_cast<double>(static_cast<std::uint64_t>(k + 1023) << 52);
    } else if constexpr (is_binary64<T>) {
        return static_cast<T>(pow2<double>(k));
    } else {
#if defined(__LDBL_MAX_EXP__) && __LDBL_MAX_EXP__ > 1024
        // No bit_cast for x87 long double in Clang's evaluator: a product of exact powers
        // 2^(+-2^j), at most 15 multiplications, each exact.
        constexpr T up[15] = {0x1p1L, 0x1p2L, 0x1p4L, 0x1p8L, 0x1p16L, 0x1p32L, 0x1p64L,
                              0x1p128L, 0x1p256L, 0x1p512L, 0x1p1024L, 0x1p2048L, 0x1p4096L,
                              0x1p8192L, 0x1p16383L};
        constexpr T dn[15] = {0x1p-1L, 0x1p-2L, 0x1p-4L, 0x1p-8L, 0x1p-16L, 0x1p-32L, 0x1p-64L,
                              0x1p-128L, 0x1p-256L, 0x1p-512L, 0x1p-1024L, 0x1p-2048L,
                              0x1p-4096L, 0x1p-8192L, 0x1p-16382L};
        if (k >= -1022 && k <= 1023) return static_cast<T>(pow2<double>(k));  // exact
        T r = T(1);
        const T* const b = k < 0 ? dn : up;
        unsigned n = static_cast<unsigned>(k < 0 ? -k : k);
        for (int j = 0; n != 0; ++j, n >>= 1)
            if (n & 1u) r = r * b[j];
#else
        static_assert(is_binary64<T>, "cxform math: unsupported long double format");
        T r = T(1);
#endif
        return r;
    }
}

/// 1.5 2^(p-1): for 0 <= v < 2^(p-2), (v + round_magic) - round_magic is v rounded to an integer
/// (CXFORM_DETAIL_NEAREST_INTEGER).
template <class T>
inline constexpr T round_magic = T(1.5) * pow2<T>(digits<T> - 1);

/// x * 2^k, exact unless the result is subnormal or overflows (rounded then, like std::ldexp).
/// The one helper for scaling by a power of two (vec.hpp adds the vector overload).
template <class T>
    requires std::is_floating_point_v<T>
[[nodiscard]] constexpr T scale_by_pow2(T x, int k) noexcept {
    constexpr int emax = std::numeric_limits<T>::max_exponent - 1;
    constexpr int emin = std::numeric_limits<T>::min_exponent - 1;
    while (k > emax) {
        x = x * pow2<T>(emax);
        k -= emax;
        if (!(x <= (std::numeric_limits<T>::max)() && x >= -(std::numeric_limits<T>::max)()))
            return x;  // already infinite or NaN: stop before inf * ... arithmetic
    }
    while (k < emin) {
        x = x * pow2<T>(emin);
        k -= emin;
        if (exactly_equal(x, T(0))) return x;
    }
    return x * pow2<T>(k);
}

/// For finite nonzero x: the integer e with 2^e <= |x| < 2^(e+1) (like std::ilogb).
template <class T>
[[nodiscard]] constexpr int exponent_of(T x) noexcept {
    if (x < T(0)) x = -x;
    if constexpr (is_binary64<T> && !std::is_same_v<T, double>) {
        return exponent_of(static_cast<double>(x));
    } else if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
        using U = std::conditional_t<std::is_same_v<T, float>, std::uint32_t, std::uint64_t>;
        constexpr int mbits = digits<T> - 1;
        constexpr int bias = std::numeric_limits<T>::max_exponent - 1;
        int adjust = 0;
        if (x < (std::numeric_limits<T>::min)()) {
            x = x * pow2<T>(digits<T> + 1);
            adjust = digits<T> + 1;
        }
        const U b = std::bit_cast<U>(x);
        return static_cast<int>(b >> mbits) - bias - adjust;
    } else {
        // Within double's normal range (the usual case): double's exponent, corrected by one
        // comparison for the rounding of the conversion. Elsewhere: binary search on 2^(2^j).
        if (x >= T(0x1p-1021L) && x < T(0x1p1023L)) {
            int e = exponent_of(static_cast<double>(x));
            if (x < static_cast<T>(pow2<double>(e))) --e;
            return e;
        }
        int e = 0;
        if (x < T(1)) {
            // Subnormals: the loop below then reaches them (binary128's go 49 binades lower).
            constexpr int up = digits<T> > 64 ? 128 : 64;
            x = x * pow2<T>(up);
            e = -up;
            for (int s = 8192; s >= 1; s /= 2)
                if (x * pow2<T>(s) < T(1)) {
                    x = x * pow2<T>(s);
                    e -= s;
                }
            x = x * T(2);
            e -= 1;
        }
        for (int s = 8192; s >= 1; s /= 2)
            if (x >= pow2<T>(s)) {
                x = x * pow2<T>(-s);
                e += s;
            }
        return e;
    }
}

/// An unsigned 128-bit integer as two 64-bit limbs, arithmetic modulo 2^128: the wide word of
/// sqrt's midpoint test and of binary128 mantissas, on every target (no __int128 needed).
struct u128 {
    std::uint64_t hi;
    std::uint64_t lo;
};
[[nodiscard]] constexpr u128 operator+(u128 a, u128 b) noexcept {
    const std::uint64_t lo = a.lo + b.lo;
    return {a.hi + b.hi + (lo < a.lo ? 1u : 0u), lo};
}
[[nodiscard]] constexpr u128 operator-(u128 a, u128 b) noexcept {
    return {a.hi - b.hi - (a.lo < b.lo ? 1u : 0u), a.lo - b.lo};
}
/// The full product of two 64-bit integers.
[[nodiscard]] constexpr u128 mul_wide(std::uint64_t a, std::uint64_t b) noexcept {
    const std::uint64_t a0 = a & 0xffffffffu, a1 = a >> 32, b0 = b & 0xffffffffu, b1 = b >> 32;
    const std::uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
    const std::uint64_t mid = (p00 >> 32) + (p01 & 0xffffffffu) + (p10 & 0xffffffffu);
    return {p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32), (mid << 32) | (p00 & 0xffffffffu)};
}
/// a * b modulo 2^128.
[[nodiscard]] constexpr u128 operator*(u128 a, u128 b) noexcept {
    const u128 p = mul_wide(a.lo, b.lo);
    return {p.hi + a.hi * b.lo + a.lo * b.hi, p.lo};
}
/// a * 2^s modulo 2^128, 0 <= s < 128.
[[nodiscard]] constexpr u128 shl(u128 a, int s) noexcept {
    if (s == 0) return a;
    if (s >= 64) return {a.lo << (s - 64), 0};
    return {(a.hi << s) | (a.lo >> (64 - s)), a.lo << s};
}
[[nodiscard]] constexpr bool operator==(u128 a, u128 b) noexcept { return a.hi == b.hi && a.lo == b.lo; }
/// a mod n for a small n (n^2 < 2^64).
[[nodiscard]] constexpr std::uint64_t operator%(u128 a, std::uint64_t n) noexcept {
    const std::uint64_t two64 = (~std::uint64_t(0) % n + 1) % n;  // 2^64 mod n
    return ((a.hi % n) * two64 + a.lo % n) % n;
}
/// The integer-valued v in [0, 2^128) of a T with at least 64 bits of precision as a u128, and
/// back (exact: each 64-bit half is an integer T represents).
template <class T>
[[nodiscard]] constexpr u128 to_u128(T v) noexcept {
    const auto hi = static_cast<std::uint64_t>(v * T(0x1p-64L));  // floor: v >= 0
    return {hi, static_cast<std::uint64_t>(v - static_cast<T>(hi) * T(0x1p64L))};
}
template <class T>
[[nodiscard]] constexpr T from_u128(u128 a) noexcept {
    return static_cast<T>(a.hi) * T(0x1p64L) + static_cast<T>(a.lo);
}

/// x = m * 2^e with m an integer < 2^digits<T> (exact), for finite x > 0; m is a u128 for
/// binary128 (a type that offers `m % n` for small n, as std::uint64_t does).
template <class M = std::uint64_t>
struct int_decomposition {
    M m;
    int e;
};
template <class T>
    requires(digits<T> <= 64)
[[nodiscard]] constexpr int_decomposition<> decompose(T x) noexcept {
    const int ex = exponent_of(x) - (digits<T> - 1);
    return {static_cast<std::uint64_t>(scale_by_pow2(x, -ex)), ex};
}
template <class T>
    requires(digits<T> > 64)
[[nodiscard]] constexpr int_decomposition<u128> decompose(T x) noexcept {
    const int ex = exponent_of(x) - (digits<T> - 1);
    return {to_u128(scale_by_pow2(x, -ex)), ex};
}

}  // namespace cxform::detail

CXFORM_FP_END
