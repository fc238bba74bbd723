// cxform — what the correctly rounded double functions share: Ziv's rounding test, which decides
// whether a fast path's hi + lo is close enough to round correctly, and, on GCC, the compiler's
// own correctly rounded constant folding of the same functions.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include "fp.hpp"

CXFORM_FP_BEGIN

namespace cxform::detail {

// GCC folds __builtin_sin, cos, tan, asin, acos, atan and atan2 in constant expressions correctly
// rounded (with MPFR), so they give the bits of cxform's double functions, which are correctly
// rounded too, at a fraction of the constant-evaluation cost: a constant evaluation of a finite
// argument takes the builtin whenever GCC folds it (and cxform's own code where it declines, and
// always on Clang, which does not fold them). static_tests/math_gcc_folding.cpp checks the two
// against each other; CXFORM_DETAIL_NO_FOLDING_BUILTINS=1 turns the builtins off.
#ifndef CXFORM_DETAIL_NO_FOLDING_BUILTINS
#  define CXFORM_DETAIL_NO_FOLDING_BUILTINS 0
#endif
#if defined(__GNUC__) && !defined(__clang__) && !CXFORM_DETAIL_NO_FOLDING_BUILTINS
#  define CXFORM_DETAIL_FOLDED(builtin, ...)                                                       \
      if (__builtin_is_constant_evaluated() && __builtin_constant_p(builtin(__VA_ARGS__)))         \
          return builtin(__VA_ARGS__);
#else
#  define CXFORM_DETAIL_FOLDED(builtin, ...)
#endif

/// Ziv's rounding test: true when every value within rel |hi| of hi + lo rounds to the same
/// double as hi + lo, so that, f(x) being that close, hi + lo is f(x) correctly rounded. rel is
/// a power of two above the proved error bound by more than the 2^-106 |hi| that lo +- rel |hi|
/// may lose to rounding (|lo| <= 2^-53 |hi|). The macro is the same test as an expression, for
/// the functions that use it (a call costs Clang two constexpr steps).
#define CXFORM_DETAIL_ROUNDS_CLEARLY(k, rel)                                                       \
    ((k).hi + ((k).lo + (rel) * ((k).hi < 0.0 ? -(k).hi : (k).hi)) <=                              \
         (k).hi + ((k).lo - (rel) * ((k).hi < 0.0 ? -(k).hi : (k).hi)) &&                          \
     (k).hi + ((k).lo + (rel) * ((k).hi < 0.0 ? -(k).hi : (k).hi)) >=                              \
         (k).hi + ((k).lo - (rel) * ((k).hi < 0.0 ? -(k).hi : (k).hi)))
constexpr bool rounds_clearly(dd<double> k, double rel) noexcept {
    return CXFORM_DETAIL_ROUNDS_CLEARLY(k, rel);
}

}  // namespace cxform::detail

CXFORM_FP_END
