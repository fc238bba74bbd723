// cxform — internals of the constexpr math: the plain (non-template) float, double and long
// double overloads of the functions that <cmath> also declares.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include "../../config.hpp"

// Why they exist. cxform's math functions are templates, `template <ieee_floating T> T sin(T)`.
// After `using namespace cxform;` an unqualified `sin(0.5)` also sees the C library's plain
// `double sin(double)` whenever <cmath> or <math.h> is around (glibc declares it globally; libc++
// adds float and long double overloads there too, and its <compare> pulls in <cmath> on its own).
// On an exact match C++ prefers a plain function to a template, so the call would leave cxform
// without a word: not constexpr on Clang, the C library's bits at run time. No template can
// outrank a plain function, so cxform declares plain overloads too, each forwarding to the
// template:
//  - where only cxform's name is visible, `sin(0.5)` calls cxform (as before);
//  - where the C library's `sin(double)` is visible as well, the two plain functions tie and the
//    call is ambiguous: a compile error that names both, never a silent switch (write
//    `cxform::sin` or `std::sin`); `sin(0.5f)` next to libstdc++'s <cmath>, which declares only
//    `double sin(double)` globally, is an exact match for cxform's float overload and stays cxform's;
//  - the templates remain for an explicit `cxform::sin<double>(x)`.
// The long double overloads exist where cxform has that long double math (CXFORM_LONG_DOUBLE_MATH;
// elsewhere a call reaches the template and its static_assert says why).

// name(T), name(T, T) and name(T, int) forwarding to name<T>.
#define CXFORM_DETAIL_PLAIN_1(T, name)                                                         \
    [[nodiscard]] constexpr auto name(T x) noexcept { return name<T>(x); }
#define CXFORM_DETAIL_PLAIN_2(T, name)                                                         \
    [[nodiscard]] constexpr auto name(T x, T y) noexcept { return name<T>(x, y); }
#define CXFORM_DETAIL_PLAIN_1i(T, name)                                                        \
    [[nodiscard]] constexpr auto name(T x, int e) noexcept { return name<T>(x, e); }

#if defined(__LDBL_MANT_DIG__) && (__LDBL_MANT_DIG__ == 53 || __LDBL_MANT_DIG__ == 64 ||       \
                                   __LDBL_MANT_DIG__ == 113)
#  define CXFORM_DETAIL_IF_LONG_DOUBLE_BITS(...) __VA_ARGS__
#else
#  define CXFORM_DETAIL_IF_LONG_DOUBLE_BITS(...)
#endif
#if defined(__LDBL_MANT_DIG__) &&                                                              \
    (__LDBL_MANT_DIG__ == 53 || __LDBL_MANT_DIG__ == 64 || __LDBL_MANT_DIG__ == 113) &&         \
    CXFORM_LONG_DOUBLE_MATH
#  define CXFORM_DETAIL_IF_LONG_DOUBLE_MATH(...) __VA_ARGS__
#else
#  define CXFORM_DETAIL_IF_LONG_DOUBLE_MATH(...)
#endif

/// The plain overloads of a bit tool (exact for every IEEE format: long double always).
#define CXFORM_DETAIL_BITS_OVERLOADS(arity, name)                                              \
    CXFORM_DETAIL_PLAIN_##arity(float, name) CXFORM_DETAIL_PLAIN_##arity(double, name)         \
        CXFORM_DETAIL_IF_LONG_DOUBLE_BITS(CXFORM_DETAIL_PLAIN_##arity(long double, name))
/// The plain overloads of sqrt, a trigonometric or an inverse trigonometric function.
#define CXFORM_DETAIL_MATH_OVERLOADS(arity, name)                                              \
    CXFORM_DETAIL_PLAIN_##arity(float, name) CXFORM_DETAIL_PLAIN_##arity(double, name)         \
        CXFORM_DETAIL_IF_LONG_DOUBLE_MATH(CXFORM_DETAIL_PLAIN_##arity(long double, name))
