// cxform — vec<T, N>: a fixed-size vector value type and its arithmetic.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <cstddef>
#include <optional>

#include "config.hpp"
#include "detail/preconditions.hpp"
#include "math/bits.hpp"
#include "math/sqrt.hpp"
#include "scalar.hpp"

CXFORM_FP_BEGIN

namespace cxform {

/// An N-component vector of scalars. An aggregate and a structural type (usable as a template
/// argument where the compiler accepts T there: GCC 12 for floating T), so `vec3d{1.0, 2.0, 3.0}`
/// works. In products with matrices it is a row vector: v' = v * M (the book's convention).
template <scalar T, std::size_t N>
    requires(N > 0)
struct vec {
    using value_type = T;
    static constexpr std::size_t size_v = N;

    T elems[N];

    /// Number of components.
    [[nodiscard]] static constexpr std::size_t size() noexcept { return N; }

    /// Component i (0-based). Precondition: i < N (checked like every cxform precondition).
    [[nodiscard]] constexpr T& operator[](std::size_t i) noexcept {
        CXFORM_EXPECTS(i < N, index_out_of_range);
        return elems[i];
    }
    [[nodiscard]] constexpr const T& operator[](std::size_t i) const noexcept {
        CXFORM_EXPECTS(i < N, index_out_of_range);
        return elems[i];
    }

    [[nodiscard]] constexpr T* begin() noexcept { return elems; }
    [[nodiscard]] constexpr T* end() noexcept { return elems + N; }
    [[nodiscard]] constexpr const T* begin() const noexcept { return elems; }
    [[nodiscard]] constexpr const T* end() const noexcept { return elems + N; }

    /// Exact component-wise equality (IEEE ==: NaN != NaN, -0 == +0). Written out rather than
    /// defaulted so that Clang's -Wfloat-equal does not flag this header for a user's v == w.
    friend constexpr bool operator==(const vec& a, const vec& b) noexcept {
        for (std::size_t i = 0; i < N; ++i)
            if (!detail::exactly_equal(a.elems[i], b.elems[i])) return false;
        return true;
    }

    constexpr vec& operator+=(const vec& o) noexcept {
        for (std::size_t i = 0; i < N; ++i) elems[i] = elems[i] + o.elems[i];
        return *this;
    }
    constexpr vec& operator-=(const vec& o) noexcept {
        for (std::size_t i = 0; i < N; ++i) elems[i] = elems[i] - o.elems[i];
        return *this;
    }
    constexpr vec& operator*=(const T& k) noexcept {
        for (std::size_t i = 0; i < N; ++i) elems[i] = elems[i] * k;
        return *this;
    }
    constexpr vec& operator/=(const T& k) noexcept
        requires field_scalar<T>
    {
        for (std::size_t i = 0; i < N; ++i) elems[i] = elems[i] / k;
        return *this;
    }
};

template <class T, class... U>
vec(T, U...) -> vec<T, 1 + sizeof...(U)>;

using vec2f = vec<float, 2>;
using vec3f = vec<float, 3>;
using vec4f = vec<float, 4>;
using vec2d = vec<double, 2>;
using vec3d = vec<double, 3>;
using vec4d = vec<double, 4>;

/// True for every vec<T, N>.
template <class V>
inline constexpr bool is_vec_v = false;
template <class T, std::size_t N>
inline constexpr bool is_vec_v<vec<T, N>> = true;

/// The zero vector.
template <scalar T, std::size_t N>
[[nodiscard]] constexpr vec<T, N> zero_vec() noexcept {
    vec<T, N> r{};
    for (auto& e : r) e = T(0);
    return r;
}

/// The unit vector along cardinal axis i (0 = x, 1 = y, ...).
template <scalar T, std::size_t N>
[[nodiscard]] constexpr vec<T, N> unit_vec(std::size_t i) noexcept {
    vec<T, N> r = zero_vec<T, N>();
    r[i] = T(1);
    return r;
}

template <scalar T, std::size_t N>
[[nodiscard]] constexpr vec<T, N> operator+(vec<T, N> a, const vec<T, N>& b) noexcept {
    return a += b;
}
template <scalar T, std::size_t N>
[[nodiscard]] constexpr vec<T, N> operator-(vec<T, N> a, const vec<T, N>& b) noexcept {
    return a -= b;
}
template <scalar T, std::size_t N>
[[nodiscard]] constexpr vec<T, N> operator-(vec<T, N> a) noexcept {
    for (auto& e : a) e = -e;
    return a;
}
template <scalar T, std::size_t N>
[[nodiscard]] constexpr vec<T, N> operator+(const vec<T, N>& a) noexcept {
    return a;
}
template <scalar T, std::size_t N>
[[nodiscard]] constexpr vec<T, N> operator*(vec<T, N> a, const std::type_identity_t<T>& k) noexcept {
    return a *= k;
}
template <scalar T, std::size_t N>
[[nodiscard]] constexpr vec<T, N> operator*(const std::type_identity_t<T>& k, vec<T, N> a) noexcept {
    for (auto& e : a) e = k * e;
    return a;
}
template <field_scalar T, std::size_t N>
[[nodiscard]] constexpr vec<T, N> operator/(vec<T, N> a, const std::type_identity_t<T>& k) noexcept {
    return a /= k;
}

/// Dot product a·b, summed left to right (index 0 first) with no fused multiply-add, so the
/// bits are the same in constant evaluation and at run time. A scalar with an exact_accumulator
/// (fixed point) sums the exact products and rounds once.
template <scalar T, std::size_t N>
[[nodiscard]] constexpr T dot(const vec<T, N>& a, const vec<T, N>& b) noexcept {
    if constexpr (has_exact_accumulator<T>) {
        typename exact_accumulator<T>::type acc{};
        for (std::size_t i = 0; i < N; ++i) acc.add(a.elems[i], b.elems[i]);
        return acc.result();
    } else {
        T s = CXFORM_MUL(a.elems[0], b.elems[0]);
        for (std::size_t i = 1; i < N; ++i) s = s + CXFORM_MUL(a.elems[i], b.elems[i]);
        return s;
    }
}

namespace detail {
// a_i b_j − a_j b_i: with an exact_accumulator, the difference of the exact products rounded once.
template <scalar T>
[[nodiscard, gnu::always_inline]] constexpr T cross_term(const T& ai, const T& bj, const T& aj,
                                                        const T& bi) noexcept {
    if constexpr (has_exact_accumulator<T>) {
        typename exact_accumulator<T>::type acc{};
        acc.add(ai, bj);
        acc.sub(aj, bi);
        return acc.result();
    } else {
        return CXFORM_MUL(ai, bj) - CXFORM_MUL(aj, bi);
    }
}
}  // namespace detail

/// Cross product a × b (right-handed formula; the book's eq. for 3D vectors).
template <scalar T>
[[nodiscard]] constexpr vec<T, 3> cross(const vec<T, 3>& a, const vec<T, 3>& b) noexcept {
    return {detail::cross_term(a[1], b[2], a[2], b[1]), detail::cross_term(a[2], b[0], a[0], b[2]),
            detail::cross_term(a[0], b[1], a[1], b[0])};
}

/// 2D cross product (perp-dot): a.x b.y − a.y b.x, the z of the 3D cross of (a, 0) and (b, 0).
template <scalar T>
[[nodiscard]] constexpr T cross(const vec<T, 2>& a, const vec<T, 2>& b) noexcept {
    return detail::cross_term(a[0], b[1], a[1], b[0]);
}

/// |v|², exact to the rounding of dot.
template <scalar T, std::size_t N>
[[nodiscard]] constexpr T length_squared(const vec<T, N>& v) noexcept {
    return dot(v, v);
}

namespace detail {
// The largest |component| of v, by comparisons only.
template <class T, std::size_t N>
constexpr T max_abs(const vec<T, N>& v) noexcept {
    T m = T(0);
    for (const auto& e : v) {
        const T a = e < T(0) ? -e : e;
        if (a > m) m = a;
    }
    return m;
}

// For an IEEE T, the binary exponent e that brings v's largest component into [0.5, 1) when
// v·v would overflow (largest |v_i| >= 2^(emax/2 - 2)) or lose precision to underflow (below
// 2^(emin/2)); 0 otherwise, so that ordinary vectors are used as they are and keep their bits.
template <class T, std::size_t N>
constexpr int length_exponent(const vec<T, N>& v) noexcept {
    if constexpr (ieee_floating<T>) {
        constexpr T big = cxform::ldexp(T(1), std::numeric_limits<T>::max_exponent / 2 - 2);
        constexpr T small = cxform::ldexp(T(1), std::numeric_limits<T>::min_exponent / 2);
        const T m = max_abs(v);
        if (!is_finite(m) || exactly_equal(m, T(0)) || (m < big && !(m < small))) return 0;
        return cxform::frexp(m).exponent;
    } else {
        return 0;
    }
}

// v * 2^k component by component (math/detail/fp.hpp's scale_by_pow2: exact unless a component
// becomes subnormal, any k).
template <class T, std::size_t N>
constexpr vec<T, N> scale_by_pow2(vec<T, N> v, int k) noexcept {
    for (auto& e : v) e = scale_by_pow2(e, k);
    return v;
}

// v, or v scaled by a power of two into the range where v·v is safe (see length_exponent).
template <class T, std::size_t N>
constexpr vec<T, N> range_scaled(const vec<T, N>& v) noexcept {
    if constexpr (ieee_floating<T>) {
        if (const int e = length_exponent(v); e != 0) return scale_by_pow2(v, -e);
    }
    return v;
}
}  // namespace detail

/// |v| = sqrt(v·v) with cxform::sqrt (correctly rounded), for ordinary vectors exactly that
/// expression. Components so large that v·v would overflow, or so small that it would underflow,
/// are first scaled by a power of two (exact), so the result is accurate over the whole range
/// (it overflows only when |v| itself exceeds the largest finite value).
template <field_scalar T, std::size_t N>
[[nodiscard]] constexpr T length(const vec<T, N>& v) noexcept {
    if constexpr (ieee_floating<T>) {
        if (const int e = detail::length_exponent(v); e != 0) {
            const T scaled = cxform::sqrt(length_squared(detail::scale_by_pow2(v, -e)));
            const int e1 = e / 2;
            return scaled * cxform::ldexp(T(1), e1) * cxform::ldexp(T(1), e - e1);
        }
    }
    return cxform::sqrt(length_squared(v));
}

/// v / |v|. Precondition: v is non-zero and finite (in a constant expression, a zero vector is
/// the compile error `vector_must_be_nonzero`). Any finite non-zero v works, however large or
/// small its components (they are scaled by a power of two first when v·v would overflow or
/// underflow). For untrusted input use try_normalize.
template <field_scalar T, std::size_t N>
[[nodiscard]] constexpr vec<T, N> normalize(const vec<T, N>& v) noexcept {
    const vec<T, N> w = detail::range_scaled(v);
    const T len = cxform::sqrt(length_squared(w));
    CXFORM_EXPECTS(len > T(0) && is_finite(len), vector_must_be_nonzero);
    return w / len;
}

/// True when every component is finite.
template <scalar T, std::size_t N>
[[nodiscard]] constexpr bool is_finite(const vec<T, N>& v) noexcept {
    for (const auto& e : v)
        if (!is_finite(e)) return false;
    return true;
}

/// v / |v|, or nullopt when v is zero or has a NaN or infinite component. Safe on any input, in
/// constant expressions too: huge and tiny components are scaled as in normalize.
template <field_scalar T, std::size_t N>
[[nodiscard]] constexpr std::optional<vec<T, N>> try_normalize(const vec<T, N>& v) noexcept {
    if (!is_finite(v)) return std::nullopt;
    const vec<T, N> w = detail::range_scaled(v);
    const T len = cxform::sqrt(length_squared(w));
    if (!(len > T(0)) || !is_finite(len)) return std::nullopt;
    return w / len;
}

}  // namespace cxform

CXFORM_FP_END
