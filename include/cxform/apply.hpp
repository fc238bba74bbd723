// cxform — apply<M>(v): a row vector times a matrix VALUE known at compile time, generated from
// that value's actual zeros and ones (what the compiler itself may not drop: x·0, x + 0).
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <cstddef>
#include <type_traits>

#include "config.hpp"
#include "mat.hpp"
#include "scalar.hpp"
#include "structure.hpp"
#include "vec.hpp"

/// 1 when matrices of floating-point elements can be template arguments (`apply<M>(v)` with M a
/// `mat<double, 3, 3>` constant). C++20's class-type NTTPs with floating members: GCC 11+ (which
/// reports __cpp_nontype_template_args >= 201911) and, measured, Clang 14 (which reports 201411
/// because `template <double>` itself is missing, but accepts and mangles class types with
/// floating members). Elsewhere use the holder form `apply<H>(v)` (H::value the matrix), which
/// works on every C++20 compiler.
#ifndef CXFORM_HAS_FLOATING_CLASS_NTTP
#  if defined(__cpp_nontype_template_args) && __cpp_nontype_template_args >= 201911L
#    define CXFORM_HAS_FLOATING_CLASS_NTTP 1
#  elif defined(__clang__) && __clang_major__ >= 14
#    define CXFORM_HAS_FLOATING_CLASS_NTTP 1
#  else
#    define CXFORM_HAS_FLOATING_CLASS_NTTP 0
#  endif
#endif

CXFORM_FP_BEGIN

namespace cxform {

/// The structure a matrix value has: entry zero where m(i, j) == 0 (−0 too), one where
/// m(i, j) == 1 and one_is_exact_v<T> (an inexact one is kept general, so it is multiplied),
/// general elsewhere (NaN and infinities included).
template <matrix_like M>
[[nodiscard]] constexpr pattern<M::row_count, M::col_count> value_pattern(const M& m) noexcept {
    using T = typename M::value_type;
    const auto d = dense(m);
    pattern<M::row_count, M::col_count> p{};
    for (std::size_t i = 0; i < M::row_count; ++i)
        for (std::size_t j = 0; j < M::col_count; ++j) {
            const T& x = d.rows[i].elems[j];
            p.e[i][j] = detail::exactly_equal(x, T(0))                         ? entry::zero
                        : (one_is_exact_v<T> && detail::exactly_equal(x, T(1))) ? entry::one
                                                           : entry::general;
        }
    return p;
}

/// A matrix constant wrapped in a type: `value` is M. The holder form of apply.
template <auto M>
struct matrix_constant {
    static constexpr auto value = M;
};

namespace detail {
template <class H>
inline constexpr auto constant_dense_v = dense(H::value);
template <class H>
inline constexpr auto constant_pattern_v = value_pattern(H::value);

template <class H>
concept matrix_holder = requires {
    H::value;
    requires matrix_like<std::remove_cvref_t<decltype(H::value)>>;
};
}  // namespace detail

/// v * H::value for a type H whose static constexpr member `value` is a matrix_like constant:
/// the product is generated from the value's zeros and ones (value_pattern), so a zero entry
/// costs nothing, a one entry an add, and only the other entries a multiply (by the constant).
/// Works on every C++20 compiler: `struct rz30 { static constexpr auto value = ...; };
/// apply<rz30>(v)`. Values: those of v * H::value (same bits except the sign of a zero result,
/// as for the structured products of structure.hpp; fixed point: bit for bit, one wide
/// accumulator per element).
template <class H, scalar T, std::size_t R>
    requires detail::matrix_holder<H> &&
             (std::remove_cvref_t<decltype(H::value)>::row_count == R) &&
             std::same_as<typename std::remove_cvref_t<decltype(H::value)>::value_type, T>
[[nodiscard]] constexpr vec<T, std::remove_cvref_t<decltype(H::value)>::col_count> apply(
    const vec<T, R>& v) noexcept {
    constexpr std::size_t C = std::remove_cvref_t<decltype(H::value)>::col_count;
    constexpr auto P = detail::constant_pattern_v<H>;
    vec<T, C> r{};
    detail::static_for<C>([&](auto j) {
        constexpr std::size_t J = decltype(j)::value;
        r.elems[J] = detail::structured_dot<T, detail::general_kinds<R>(), detail::column_kinds(P, J)>(
            [&](auto i) -> const T& { return v.elems[decltype(i)::value]; },
            [](auto i) -> const T& { return detail::constant_dense_v<H>.rows[decltype(i)::value].elems[J]; });
    });
    return r;
}

#if CXFORM_HAS_FLOATING_CLASS_NTTP
/// v * M for a matrix constant M given as a template argument (a structural mat or
/// structured_mat: `apply<rotation_z(30_deg)>(v)`), generated from M's actual zeros and ones as
/// apply<H>(v) is. Declared when CXFORM_HAS_FLOATING_CLASS_NTTP is 1 (GCC 11+, Clang 14+);
/// elsewhere use the holder form, which takes any element type.
template <auto M, scalar T, std::size_t R>
    requires matrix_like<decltype(M)> && (decltype(M)::row_count == R) &&
             std::same_as<typename decltype(M)::value_type, T>
[[nodiscard]] constexpr vec<T, decltype(M)::col_count> apply(const vec<T, R>& v) noexcept {
    return apply<matrix_constant<M>>(v);
}
#endif

}  // namespace cxform

CXFORM_FP_END
