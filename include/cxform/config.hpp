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
/// supports long double: binary64 long double (Arm, MSVC), x87 extended precision (x86) and IEEE
/// binary128 (AArch64 and RISC-V Linux). 0 for other formats (PowerPC's double-double): a call
/// stops with a static_assert. float and double are supported everywhere.
#if defined(__LDBL_MANT_DIG__) && __LDBL_MANT_DIG__ != 53 && __LDBL_MANT_DIG__ != 64 &&         \
    __LDBL_MANT_DIG__ != 113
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

// The floating-point semantics of every kernel: one mechanism, one header.
#include "detail/fp_semantics.hpp"
