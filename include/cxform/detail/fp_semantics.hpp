// cxform — the floating-point semantics of every kernel, in one place: the flag sets that cannot
// keep compile-time and run-time bits equal (a named #error), the IEEE region every computing
// header is wrapped in, and the one contraction-proof product. docs/determinism.md explains it.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <type_traits>

// --- flag sets that cannot keep the bits -----------------------------------------------------
// A flag set that lets the compiler change results at run time but not in constant evaluation
// stops the build here, naming the flag and the way out. Define CXFORM_ACCEPT_FP_DIFFERENCES to
// build anyway and accept run-time bits that differ from the compile-time ones (special values
// still never crash: NaN and infinity are recognised from their encodings, scalar.hpp).
// -ffinite-math-only and -frounding-math keep the bits (tests/determinism; cxform classifies
// special values by their encoding, and assumes the default rounding mode at run time).
#if !defined(CXFORM_ACCEPT_FP_DIFFERENCES)
#  if defined(__FAST_MATH__)
#    error "cxform: -ffast-math / -Ofast let the compiler re-associate and drop special values, so run-time results would differ from compile-time ones. Build cxform's translation units without it (-O3 is fine), or define CXFORM_ACCEPT_FP_DIFFERENCES to accept different run-time bits (docs/determinism.md)."
#  elif defined(__ASSOCIATIVE_MATH__) || defined(__RECIPROCAL_MATH__)
#    error "cxform: -funsafe-math-optimizations / -fassociative-math / -freciprocal-math change floating-point results at run time only. Build without them, or define CXFORM_ACCEPT_FP_DIFFERENCES (docs/determinism.md)."
#  elif (defined(__FLT_EVAL_METHOD__) && __FLT_EVAL_METHOD__ != 0 && __FLT_EVAL_METHOD__ != -1) || \
       (defined(__i386__) && !defined(__SSE2_MATH__))
#    error "cxform: x87 excess precision (32-bit x86 with -mfpmath=387, FLT_EVAL_METHOD == 2) rounds float and double twice at run time. Build with -msse2 -mfpmath=sse, or define CXFORM_ACCEPT_FP_DIFFERENCES (docs/determinism.md)."
#  endif
#endif

// --- the IEEE region ---------------------------------------------------------------------------
// Every header that computes is wrapped in CXFORM_FP_BEGIN / CXFORM_FP_END. Clang: precise
// semantics (no re-association, reciprocal or approximate math) and contraction off for cxform's
// own expressions, whatever the user's flags; the region survives inlining into user code. Plain
// -ffp-contract=fast disregards pragmas by design (Clang's manual), and GCC has no such region
// that does not also stop inlining: against contraction, CXFORM_MUL does the work on both.
#if defined(__clang__)
#  define CXFORM_FP_BEGIN _Pragma("float_control(precise, on, push)") _Pragma("clang fp contract(off)")
#  define CXFORM_FP_END _Pragma("float_control(pop)")
#else
#  define CXFORM_FP_BEGIN
#  define CXFORM_FP_END
#endif

namespace cxform::detail {

/// p itself, held at run time in a floating-point register by an empty asm, so that no
/// optimiser can fuse the product it came from with the sum it feeds, nor pack it into a vector
/// operation: neither sees through the asm. float and double only (other types: p unchanged).
/// Never evaluated in a constant expression (the callers test for that first).
template <class T>
[[nodiscard, gnu::always_inline]] inline T pin(T p) noexcept {
    if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
#if defined(__x86_64__) || (defined(__i386__) && defined(__SSE2_MATH__))
        __asm__("" : "+x"(p));
#elif defined(__aarch64__)
        __asm__("" : "+w"(p));
#elif defined(__riscv) && defined(__riscv_flen) && __riscv_flen >= 64
        __asm__("" : "+f"(p));
#endif
    }
    return p;
}

/// a * b, never fused with the addition it feeds, so sums of products give the constant
/// evaluator's bits at run time (it never fuses). Any scalar type. At run time the product is
/// pinned (pin above): on Clang because plain -ffp-contract=fast fuses across statements
/// whatever the pragmas say (measured: 7 math and 2,497 of 8,448 core values differed), on GCC
/// because its SLP vectorizer packs products into vector multiplies and fuses those into FMAs
/// even through __builtin_assoc_barrier (1,822 of 8,448 at -O3 -march=haswell). GCC also gets
/// the barrier, against re-association.
template <class T>
[[nodiscard, gnu::always_inline]] constexpr T mul(const T& a, const T& b) noexcept {
#if defined(__clang__)
    return __builtin_is_constant_evaluated() ? a * b : pin(a * b);
#else
    if constexpr (std::is_floating_point_v<T>) {
        T p = __builtin_assoc_barrier(a * b);
        if (!std::is_constant_evaluated()) p = pin(p);
        return p;
    } else {
        return a * b;
    }
#endif
}

}  // namespace cxform::detail

/// The contraction-proof product every kernel writes for a product that feeds a sum: detail::mul.
/// It is spelt out as a conditional expression instead of a call, so that a constant evaluation
/// multiplies directly: on Clang it spends no step on it (Clang counts one per statement, so two
/// per call) and kernels stay long single expressions; on GCC, whose constant evaluator pays
/// for every call, a sine costs 34 µs instead of 55 (docs/math.md, "Compile-time cost"). Run
/// time is unchanged (the same pinned product; GCC -O2/-O3 machine code identical). Its
/// operands appear twice in the text, so a chain of nested products (a Horner polynomial) is
/// written once as EXPR(M, ...) with M(a, b) for each product and expanded by
/// CXFORM_POLY(EXPR, ...): once with plain products for the constant evaluator and once with
/// pinned ones for run time, instead of doubling the text at every level.
#if defined(__clang__)
#  define CXFORM_DETAIL_MUL_RUN_TIME(a, b) ::cxform::detail::pin((a) * (b))
#else
#  define CXFORM_DETAIL_MUL_RUN_TIME(a, b) ::cxform::detail::mul(a, b)
#endif
#define CXFORM_DETAIL_MUL_CONSTANT(a, b) ((a) * (b))
#define CXFORM_MUL(a, b)                                        \
    (__builtin_is_constant_evaluated() ? CXFORM_DETAIL_MUL_CONSTANT(a, b) \
                                       : CXFORM_DETAIL_MUL_RUN_TIME(a, b))
#define CXFORM_POLY(EXPR, ...)                                                     \
    (__builtin_is_constant_evaluated() ? EXPR(CXFORM_DETAIL_MUL_CONSTANT, __VA_ARGS__) \
                                       : EXPR(CXFORM_DETAIL_MUL_RUN_TIME, __VA_ARGS__))
