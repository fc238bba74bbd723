// The check shared by the using_namespace*.cpp cases: after `using namespace cxform;`, an
// unqualified call of a cxform function that <cmath> also has (sin(x), sqrt(x), fmod(x, y), ...)
// either is ill-formed (ambiguous: it fails loudly at compile time) or is cxform's own, proved by
// evaluating it in a constant expression, where the C library's functions are rejected (Clang;
// GCC with -fno-builtin, which these cases get), and comparing its bits with the qualified call.
#pragma once

#include <cxform/math.hpp>

using namespace cxform;

namespace hygiene {

// UNQUALIFIED_OR_LOUD(name, args...) defines name_reaches_cxform_or_fails<T>() and
// name_compiles<T>, the call being name(args...) with x = 0.5, y = 0.25 of type T.
#define UNQUALIFIED_OR_LOUD(name, ...)                                                         \
    template <class T>                                                                         \
    concept name##_compiles = requires(T x, T y) { name(__VA_ARGS__); };                       \
    template <class T>                                                                         \
    constexpr bool name##_reaches_cxform_or_fails() {                                          \
        if constexpr (name##_compiles<T>) {                                                    \
            [[maybe_unused]] constexpr T x = T(0.5), y = T(0.25);                              \
            constexpr auto unqualified = name(__VA_ARGS__);                                    \
            return unqualified == cxform::name(__VA_ARGS__);                                   \
        } else {                                                                               \
            return true;                                                                       \
        }                                                                                      \
    }

UNQUALIFIED_OR_LOUD(sin, x)
UNQUALIFIED_OR_LOUD(cos, x)
UNQUALIFIED_OR_LOUD(tan, x)
UNQUALIFIED_OR_LOUD(asin, x)
UNQUALIFIED_OR_LOUD(acos, x)
UNQUALIFIED_OR_LOUD(atan, x)
UNQUALIFIED_OR_LOUD(atan2, y, x)
UNQUALIFIED_OR_LOUD(sqrt, x)
UNQUALIFIED_OR_LOUD(abs, x)
UNQUALIFIED_OR_LOUD(signbit, x)
UNQUALIFIED_OR_LOUD(copysign, x, y)
UNQUALIFIED_OR_LOUD(ldexp, x, 3)
UNQUALIFIED_OR_LOUD(trunc, x)
UNQUALIFIED_OR_LOUD(floor, x)
UNQUALIFIED_OR_LOUD(ceil, x)
UNQUALIFIED_OR_LOUD(round, x)
UNQUALIFIED_OR_LOUD(fmod, x, y)
UNQUALIFIED_OR_LOUD(remainder, x, y)

#undef UNQUALIFIED_OR_LOUD

template <class T>
constexpr bool every_call_reaches_cxform_or_fails =
    sin_reaches_cxform_or_fails<T>() && cos_reaches_cxform_or_fails<T>() &&
    tan_reaches_cxform_or_fails<T>() && asin_reaches_cxform_or_fails<T>() &&
    acos_reaches_cxform_or_fails<T>() && atan_reaches_cxform_or_fails<T>() &&
    atan2_reaches_cxform_or_fails<T>() && sqrt_reaches_cxform_or_fails<T>() &&
    abs_reaches_cxform_or_fails<T>() && signbit_reaches_cxform_or_fails<T>() &&
    copysign_reaches_cxform_or_fails<T>() && ldexp_reaches_cxform_or_fails<T>() &&
    trunc_reaches_cxform_or_fails<T>() && floor_reaches_cxform_or_fails<T>() &&
    ceil_reaches_cxform_or_fails<T>() && round_reaches_cxform_or_fails<T>() &&
    fmod_reaches_cxform_or_fails<T>() && remainder_reaches_cxform_or_fails<T>();

template <class T>
constexpr bool every_call_compiles =
    sin_compiles<T> && cos_compiles<T> && tan_compiles<T> && asin_compiles<T> &&
    acos_compiles<T> && atan_compiles<T> && atan2_compiles<T> && sqrt_compiles<T> &&
    abs_compiles<T> && signbit_compiles<T> && copysign_compiles<T> && ldexp_compiles<T> &&
    trunc_compiles<T> && floor_compiles<T> && ceil_compiles<T> && round_compiles<T> &&
    fmod_compiles<T> && remainder_compiles<T>;

template <class T>
constexpr bool no_call_compiles =
    !sin_compiles<T> && !cos_compiles<T> && !tan_compiles<T> && !asin_compiles<T> &&
    !acos_compiles<T> && !atan_compiles<T> && !atan2_compiles<T> && !sqrt_compiles<T> &&
    !copysign_compiles<T> && !ldexp_compiles<T> && !trunc_compiles<T> && !floor_compiles<T> &&
    !ceil_compiles<T> && !round_compiles<T> && !fmod_compiles<T> && !remainder_compiles<T>;

}  // namespace hygiene
