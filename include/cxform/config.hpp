// cxform — configuration: version, precondition checks, floating-point contraction guards.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <type_traits>

/// Library version, as major * 10000 + minor * 100 + patch.
#define CXFORM_VERSION 100
#define CXFORM_VERSION_MAJOR 0
#define CXFORM_VERSION_MINOR 1
#define CXFORM_VERSION_PATCH 0

/// 1 where cxform's scalar math (trig, inverse trig, sqrt, angles and the rotations built on them)
/// supports long double: binary64 long double (Arm, MSVC) and x87 extended precision (x86). 0
/// where long double is IEEE binary128 (AArch64 and RISC-V Linux): not implemented yet, a call
/// stops with a static_assert that says so. float and double are supported everywhere.
#if defined(__LDBL_MANT_DIG__) && __LDBL_MANT_DIG__ == 113
#  define CXFORM_LONG_DOUBLE_MATH 0
#else
#  define CXFORM_LONG_DOUBLE_MATH 1
#endif

/// Run-time precondition checks (non-unit axis, singular inverse, ...). On by default unless
/// NDEBUG is defined; define CXFORM_ENABLE_CHECKS to 0 or 1 to choose explicitly. In a constant
/// expression a violated precondition is always a compile error, whatever this says.
#ifndef CXFORM_ENABLE_CHECKS
#  ifdef NDEBUG
#    define CXFORM_ENABLE_CHECKS 0
#  else
#    define CXFORM_ENABLE_CHECKS 1
#  endif
#endif
// CXFORM_DETAIL_CHECKS is CXFORM_ENABLE_CHECKS as 0 or 1 (a bare `#define CXFORM_ENABLE_CHECKS`
// means on).
#if (CXFORM_ENABLE_CHECKS + 0) || ((0 - CXFORM_ENABLE_CHECKS - 1) == 1)
#  define CXFORM_DETAIL_CHECKS 1
#else
#  define CXFORM_DETAIL_CHECKS 0
#endif

/// What a violated run-time precondition does. Define CXFORM_ASSERT_HANDLER(message) before
/// including cxform to log and halt your own way; `message` is a string literal naming the
/// violated precondition. It must not throw (cxform's functions are noexcept: an exception would
/// end in std::terminate); if it returns, the operation goes on with a meaningless result. The
/// default traps (freestanding-safe: no I/O, no exceptions).
#ifndef CXFORM_ASSERT_HANDLER
#  define CXFORM_ASSERT_HANDLER(message) __builtin_trap()
#endif

namespace cxform::detail {

/// Called when a precondition is violated at run time with checks on.
[[gnu::cold]] inline void precondition_failed([[maybe_unused]] const char* message) noexcept {
    CXFORM_ASSERT_HANDLER(message);
}

}  // namespace cxform::detail

/// Checks a precondition. `violation` names a non-constexpr function declared with
/// CXFORM_DECLARE_VIOLATION (see detail/preconditions.hpp): in a constant expression the
/// compiler rejects the call and its diagnostic shows that name (e.g. `axis_must_be_unit_length`);
/// at run time, with checks on, CXFORM_ASSERT_HANDLER receives the name as a string.
#define CXFORM_EXPECTS(cond, violation)                                                        \
    do {                                                                                       \
        if (!(cond)) {                                                                         \
            if (std::is_constant_evaluated()) {                                                \
                ::cxform::violations::violation();                                             \
            } else if constexpr (CXFORM_DETAIL_CHECKS) {                                       \
                ::cxform::detail::precondition_failed(#violation);                             \
            }                                                                                  \
        }                                                                                      \
    } while (false)

/// Declares a precondition violation: a deliberately non-constexpr function whose name is the
/// diagnostic a user sees when the precondition fails in a constant expression.
#define CXFORM_DECLARE_VIOLATION(name)                                                         \
    namespace cxform::violations {                                                             \
    inline void name() noexcept {}                                                             \
    }

// Floating-point semantics the same-bits guarantee needs (docs/determinism.md). A flag set that
// lets the compiler change results at run time but not in constant evaluation stops the build
// here, naming the flag and the way out; define CXFORM_ACCEPT_FP_DIFFERENCES to build anyway and
// accept run-time bits that differ from the compile-time ones (special values still never crash).
#if !defined(CXFORM_ACCEPT_FP_DIFFERENCES)
#  if defined(__FAST_MATH__)
#    error "cxform: -ffast-math / -Ofast let the compiler re-associate and drop special values, so run-time results would differ from compile-time ones. Build cxform's translation units without it (-O3 is fine), or define CXFORM_ACCEPT_FP_DIFFERENCES to accept different run-time bits (docs/determinism.md)."
#  elif defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__
#    error "cxform: -ffinite-math-only lets the compiler assume no NaN or infinity, so cxform's special-value handling would be compiled away. Build without it, or define CXFORM_ACCEPT_FP_DIFFERENCES (docs/determinism.md)."
#  elif defined(__ASSOCIATIVE_MATH__) || defined(__RECIPROCAL_MATH__)
#    error "cxform: -funsafe-math-optimizations / -fassociative-math / -freciprocal-math change floating-point results at run time only. Build without them, or define CXFORM_ACCEPT_FP_DIFFERENCES (docs/determinism.md)."
#  elif defined(__ROUNDING_MATH__)
#    error "cxform: -frounding-math makes inexact constant evaluation ill-formed on GCC and run-time results depend on the rounding mode; cxform assumes round-to-nearest. Build without it, or define CXFORM_ACCEPT_FP_DIFFERENCES (docs/determinism.md)."
#  elif (defined(__FLT_EVAL_METHOD__) && __FLT_EVAL_METHOD__ != 0 && __FLT_EVAL_METHOD__ != -1) || \
       (defined(__i386__) && !defined(__SSE2_MATH__))
#    error "cxform: x87 excess precision (32-bit x86 with -mfpmath=387, FLT_EVAL_METHOD == 2) rounds float and double twice at run time. Build with -msse2 -mfpmath=sse, or define CXFORM_ACCEPT_FP_DIFFERENCES (docs/determinism.md)."
#  endif
#endif

// Floating-point contraction guard. A compiler that fuses a * b + c into one FMA at run time
// (GCC by default on FMA targets, Clang within an expression) would give other bits than the
// constant evaluator, which never fuses. cxform keeps both worlds identical: every header that
// does arithmetic is wrapped in CXFORM_FP_BEGIN / CXFORM_FP_END (Clang: contraction off for the
// region, which survives inlining into user code) and routes products that feed a sum through
// detail::mul (GCC: __builtin_assoc_barrier, and an empty asm at run time that keeps the SLP
// vectorizer from packing and fusing products). No compiler flag needed (docs/determinism.md).
#if defined(__clang__)
#  define CXFORM_FP_BEGIN _Pragma("float_control(precise, on, push)") _Pragma("clang fp contract(off)")
#  define CXFORM_FP_END _Pragma("float_control(pop)")
#else
#  define CXFORM_FP_BEGIN
#  define CXFORM_FP_END
#endif
