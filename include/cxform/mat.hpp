// cxform — mat<T, R, C>: a dense matrix value type; products in the book's row-vector
// convention; transpose, determinant, inverse.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <concepts>
#include <cstddef>
#include <optional>
#include <utility>

#include "config.hpp"
#include "detail/preconditions.hpp"
#include "math/bits.hpp"
#include "scalar.hpp"
#include "vec.hpp"

CXFORM_FP_BEGIN

namespace cxform {

/// An R×C matrix stored as R row vectors; `m[i][j]` is row i, column j. An aggregate and a
/// structural type: `mat2d{{{1, 2}, {3, 4}}}` (brace elision, `mat2d{1, 2, 3, 4}`, also works but Clang
/// warns under -Wmissing-braces).
/// Convention (the book's): vectors are rows and transform as v' = v * M, so in `v * A * B`
/// A applies first; the rows of a linear transform's matrix are the images of the basis vectors.
template <scalar T, std::size_t R, std::size_t C>
    requires(R > 0 && C > 0)
struct mat {
    using value_type = T;
    static constexpr std::size_t row_count = R;
    static constexpr std::size_t col_count = C;

    vec<T, C> rows[R];

    /// Row i. Precondition: i < R.
    [[nodiscard]] constexpr vec<T, C>& operator[](std::size_t i) noexcept {
        CXFORM_EXPECTS(i < R, index_out_of_range);
        return rows[i];
    }
    [[nodiscard]] constexpr const vec<T, C>& operator[](std::size_t i) const noexcept {
        CXFORM_EXPECTS(i < R, index_out_of_range);
        return rows[i];
    }

    /// The dense matrix itself: every matrix-like type in cxform offers dense().
    [[nodiscard]] constexpr const mat& dense() const noexcept { return *this; }

    /// Exact element-wise equality (IEEE ==).
    friend constexpr bool operator==(const mat&, const mat&) noexcept = default;
};

using mat2f = mat<float, 2, 2>;
using mat3f = mat<float, 3, 3>;
using mat4f = mat<float, 4, 4>;
using mat2d = mat<double, 2, 2>;
using mat3d = mat<double, 3, 3>;
using mat4d = mat<double, 4, 4>;

/// Any matrix type cxform understands: it names value_type, row_count and col_count and can
/// produce its dense mat. Dense mat, the structured types of structure.hpp and user types that
/// offer the same members all model it, so algorithms need not demand a dense argument.
template <class M>
concept matrix_like = requires(const M& m) {
    typename M::value_type;
    { M::row_count } -> std::convertible_to<std::size_t>;
    { M::col_count } -> std::convertible_to<std::size_t>;
    { m.dense() } -> std::convertible_to<mat<typename M::value_type, M::row_count, M::col_count>>;
};

/// A matrix_like type with as many rows as columns.
template <class M>
concept square_matrix_like = matrix_like<M> && (M::row_count == M::col_count);

/// The dense value of any matrix_like m.
template <matrix_like M>
[[nodiscard]] constexpr mat<typename M::value_type, M::row_count, M::col_count> dense(
    const M& m) noexcept {
    return m.dense();
}

/// The N×N identity matrix.
template <scalar T, std::size_t N>
[[nodiscard]] constexpr mat<T, N, N> identity() noexcept {
    mat<T, N, N> m{};
    for (std::size_t i = 0; i < N; ++i)
        for (std::size_t j = 0; j < N; ++j) m.rows[i].elems[j] = T(i == j ? 1 : 0);
    return m;
}

/// The R×C zero matrix.
template <scalar T, std::size_t R, std::size_t C>
[[nodiscard]] constexpr mat<T, R, C> zero_mat() noexcept {
    mat<T, R, C> m{};
    for (auto& row : m.rows) row = zero_vec<T, C>();
    return m;
}

/// Column j of m.
template <matrix_like M>
[[nodiscard]] constexpr vec<typename M::value_type, M::row_count> column(const M& m,
                                                                          std::size_t j) noexcept {
    const auto d = dense(m);
    vec<typename M::value_type, M::row_count> c{};
    for (std::size_t i = 0; i < M::row_count; ++i) c.elems[i] = d.rows[i][j];
    return c;
}

/// The transpose: rows become columns. `v * M == transpose(M) * v`.
template <matrix_like M>
[[nodiscard]] constexpr mat<typename M::value_type, M::col_count, M::row_count> transpose(
    const M& m) noexcept {
    const auto d = dense(m);
    mat<typename M::value_type, M::col_count, M::row_count> t{};
    for (std::size_t i = 0; i < M::row_count; ++i)
        for (std::size_t j = 0; j < M::col_count; ++j) t.rows[j].elems[i] = d.rows[i].elems[j];
    return t;
}

/// The outer product aᵀ b (a as a column times b as a row): element (i, j) is a[i] * b[j].
template <scalar T, std::size_t R, std::size_t C>
[[nodiscard]] constexpr mat<T, R, C> outer(const vec<T, R>& a, const vec<T, C>& b) noexcept {
    mat<T, R, C> m{};
    for (std::size_t i = 0; i < R; ++i) m.rows[i] = a.elems[i] * b;
    return m;
}

namespace detail {
// Element j of v * d, as one straight-line sum v[0] d[0][j] + v[1] d[1][j] + ... (left to right,
// no fused multiply-add): expanded at compile time so no optimiser has to unroll a loop.
template <class T, std::size_t R, std::size_t C, std::size_t... I>
[[nodiscard, gnu::always_inline]] constexpr T column_sum(const vec<T, R>& v, const mat<T, R, C>& d,
                                                         std::size_t j,
                                                         std::index_sequence<I...>) noexcept {
    if constexpr (has_exact_accumulator<T>) {
        // Fixed point: the exact products summed, rounded once (arm_mat_mult_q15).
        typename exact_accumulator<T>::type acc{};
        acc.add(v.elems[0], d.rows[0].elems[j]);
        (acc.add(v.elems[I + 1], d.rows[I + 1].elems[j]), ...);
        return acc.result();
    } else {
        T s = mul(v.elems[0], d.rows[0].elems[j]);
        ((s = s + mul(v.elems[I + 1], d.rows[I + 1].elems[j])), ...);
        return s;
    }
}
template <class T, std::size_t R, std::size_t C, std::size_t... J>
[[nodiscard, gnu::always_inline]] constexpr vec<T, C> row_times(const vec<T, R>& v,
                                                                const mat<T, R, C>& d,
                                                                std::index_sequence<J...>) noexcept {
    return {column_sum(v, d, J, std::make_index_sequence<R - 1>{})...};
}
}  // namespace detail

/// Row vector times matrix, the book's v' = v M: element j is v[0] M[0][j] + v[1] M[1][j] + ...,
/// summed left to right with no fused multiply-add. Sizes must agree (otherwise it does not
/// compile).
template <scalar T, std::size_t R, matrix_like M>
    requires(M::row_count == R && std::same_as<typename M::value_type, T>)
[[nodiscard]] constexpr vec<T, M::col_count> operator*(const vec<T, R>& v, const M& m) noexcept {
    // A reference for mat; for other matrix_like types, their dense() converted to mat.
    const mat<T, R, M::col_count>& d = m.dense();
    return detail::row_times(v, d, std::make_index_sequence<M::col_count>{});
}

/// What a wrong product says. A product whose sizes or scalar types do not fit selects one of the
/// declarations below instead of failing overload resolution: its return type is one of these
/// class templates, declared and never defined, so the call does not compile and the first (and
/// only) error names the mistake with its numbers, e.g. `incomplete type
/// cxform::diagnostics::vector_size_must_equal_matrix_rows<2, 3>` for vec2d * rotation_z(θ),
/// instead of a list of every operator* cxform has. Where nothing calls the product (a
/// `requires { v * m; }`, a concept) it is as ill-formed as before: such checks stay false.
namespace diagnostics {
/// v * M for row vectors (v' = v M): M needs as many rows as v has components.
template <std::size_t VectorSize, std::size_t MatrixRows>
struct vector_size_must_equal_matrix_rows;
/// M * v for column vectors: M needs as many columns as v has components.
template <std::size_t MatrixColumns, std::size_t VectorSize>
struct matrix_columns_must_equal_vector_size;
/// A product needs one scalar type on both sides: cxform::cast<T>(x) converts explicitly.
template <class Left, class Right>
struct vector_and_matrix_must_have_the_same_scalar_type;
}  // namespace diagnostics

template <scalar T, std::size_t R, matrix_like M>
    requires(M::row_count != R)
diagnostics::vector_size_must_equal_matrix_rows<R, M::row_count> operator*(const vec<T, R>& v,
                                                                           const M& m) noexcept;
template <scalar T, std::size_t R, matrix_like M>
    requires(M::row_count == R && !std::same_as<typename M::value_type, T>)
diagnostics::vector_and_matrix_must_have_the_same_scalar_type<T, typename M::value_type> operator*(
    const vec<T, R>& v, const M& m) noexcept;

/// Matrix times column vector (the column-vector convention): element i is dot(row i, v).
template <matrix_like M, scalar T, std::size_t C>
    requires(M::col_count == C && std::same_as<typename M::value_type, T>)
[[nodiscard]] constexpr vec<T, M::row_count> operator*(const M& m, const vec<T, C>& v) noexcept {
    const mat<T, M::row_count, C>& d = m.dense();
    vec<T, M::row_count> r{};
    for (std::size_t i = 0; i < M::row_count; ++i) r.elems[i] = dot(d.rows[i], v);
    return r;
}
template <matrix_like M, scalar T, std::size_t C>
    requires(M::col_count != C)
diagnostics::matrix_columns_must_equal_vector_size<M::col_count, C> operator*(
    const M& m, const vec<T, C>& v) noexcept;
template <matrix_like M, scalar T, std::size_t C>
    requires(M::col_count == C && !std::same_as<typename M::value_type, T>)
diagnostics::vector_and_matrix_must_have_the_same_scalar_type<typename M::value_type, T> operator*(
    const M& m, const vec<T, C>& v) noexcept;

/// Matrix product. With row vectors, v * (A * B) == (v * A) * B: A applies first.
template <matrix_like A, matrix_like B>
    requires(A::col_count == B::row_count &&
             std::same_as<typename A::value_type, typename B::value_type>)
[[nodiscard]] constexpr mat<typename A::value_type, A::row_count, B::col_count> operator*(
    const A& a, const B& b) noexcept {
    using T = typename A::value_type;
    const mat<T, A::row_count, A::col_count>& da = a.dense();
    const mat<T, B::row_count, B::col_count>& db = b.dense();
    mat<typename A::value_type, A::row_count, B::col_count> r{};
    for (std::size_t i = 0; i < A::row_count; ++i) r.rows[i] = da.rows[i] * db;
    return r;
}

template <scalar T, std::size_t R, std::size_t C>
[[nodiscard]] constexpr mat<T, R, C> operator+(mat<T, R, C> a, const mat<T, R, C>& b) noexcept {
    for (std::size_t i = 0; i < R; ++i) a.rows[i] += b.rows[i];
    return a;
}
template <scalar T, std::size_t R, std::size_t C>
[[nodiscard]] constexpr mat<T, R, C> operator-(mat<T, R, C> a, const mat<T, R, C>& b) noexcept {
    for (std::size_t i = 0; i < R; ++i) a.rows[i] -= b.rows[i];
    return a;
}
template <scalar T, std::size_t R, std::size_t C>
[[nodiscard]] constexpr mat<T, R, C> operator-(mat<T, R, C> a) noexcept {
    for (auto& row : a.rows) row = -row;
    return a;
}
template <scalar T, std::size_t R, std::size_t C>
[[nodiscard]] constexpr mat<T, R, C> operator*(mat<T, R, C> a,
                                               const std::type_identity_t<T>& k) noexcept {
    for (auto& row : a.rows) row *= k;
    return a;
}
template <scalar T, std::size_t R, std::size_t C>
[[nodiscard]] constexpr mat<T, R, C> operator*(const std::type_identity_t<T>& k,
                                               mat<T, R, C> a) noexcept {
    for (auto& row : a.rows) row = k * row;
    return a;
}
template <field_scalar T, std::size_t R, std::size_t C>
[[nodiscard]] constexpr mat<T, R, C> operator/(mat<T, R, C> a,
                                               const std::type_identity_t<T>& k) noexcept {
    for (auto& row : a.rows) row /= k;
    return a;
}

/// True for every dense mat<T, R, C>.
template <class M>
inline constexpr bool is_mat_v = false;
template <class T, std::size_t R, std::size_t C>
inline constexpr bool is_mat_v<mat<T, R, C>> = true;

/// Equality of two matrix-like values of the same shape and element type, at least one of them
/// not a dense mat (mat == mat is its own defaulted operator), by their dense values.
template <matrix_like A, matrix_like B>
    requires(!(is_mat_v<A> && is_mat_v<B>) && A::row_count == B::row_count &&
             A::col_count == B::col_count &&
             std::same_as<typename A::value_type, typename B::value_type>)
[[nodiscard]] constexpr bool operator==(const A& a, const B& b) noexcept {
    return dense(a) == dense(b);
}

/// Sum of the diagonal.
template <square_matrix_like M>
[[nodiscard]] constexpr typename M::value_type trace(const M& m) noexcept {
    const auto d = dense(m);
    auto s = d.rows[0].elems[0];
    for (std::size_t i = 1; i < M::row_count; ++i) s = s + d.rows[i].elems[i];
    return s;
}

namespace detail {
template <class T>
constexpr T det2(const T& a, const T& b, const T& c, const T& d) noexcept {
    return mul(a, d) - mul(b, c);
}
template <class T, std::size_t N>
constexpr T det_dense(const mat<T, N, N>& m) noexcept {
    const auto& r = m.rows;
    if constexpr (N == 1) {
        return r[0].elems[0];
    } else if constexpr (N == 2) {
        return det2(r[0].elems[0], r[0].elems[1], r[1].elems[0], r[1].elems[1]);
    } else if constexpr (N == 3) {
        // Cofactor expansion along row 0 (the book's eq. for 3×3 determinants).
        return mul(r[0].elems[0], det2(r[1].elems[1], r[1].elems[2], r[2].elems[1], r[2].elems[2])) -
               mul(r[0].elems[1], det2(r[1].elems[0], r[1].elems[2], r[2].elems[0], r[2].elems[2])) +
               mul(r[0].elems[2], det2(r[1].elems[0], r[1].elems[1], r[2].elems[0], r[2].elems[1]));
    } else {
        // Laplace expansion along row 0; fine for the 4×4 of homogeneous transforms.
        T s = T(0);
        for (std::size_t k = 0; k < N; ++k) {
            mat<T, N - 1, N - 1> minor{};
            for (std::size_t i = 1; i < N; ++i)
                for (std::size_t j = 0, jj = 0; j < N; ++j)
                    if (j != k) minor.rows[i - 1].elems[jj++] = r[i].elems[j];
            const T term = mul(r[0].elems[k], det_dense(minor));
            s = (k % 2 == 0) ? s + term : s - term;
        }
        return s;
    }
}
template <class T, std::size_t N>
constexpr mat<T, N, N> adjugate(const mat<T, N, N>& m) noexcept {
    mat<T, N, N> adj{};
    if constexpr (N == 1) {
        adj.rows[0].elems[0] = T(1);
    } else {
        for (std::size_t i = 0; i < N; ++i)
            for (std::size_t j = 0; j < N; ++j) {
                mat<T, N - 1, N - 1> minor{};
                for (std::size_t a = 0, aa = 0; a < N; ++a) {
                    if (a == i) continue;
                    for (std::size_t b = 0, bb = 0; b < N; ++b)
                        if (b != j) minor.rows[aa].elems[bb++] = m.rows[a].elems[b];
                    ++aa;
                }
                const T c = det_dense(minor);
                adj.rows[j].elems[i] = ((i + j) % 2 == 0) ? c : -c;  // transposed cofactor
            }
    }
    return adj;
}
}  // namespace detail

/// Determinant (cofactor expansion; 1×1 to 4×4 and beyond). For a transform it is the factor by
/// which it scales volume (area in 2D); negative means it flips handedness.
template <square_matrix_like M>
[[nodiscard]] constexpr typename M::value_type determinant(const M& m) noexcept {
    return detail::det_dense(dense(m));
}

/// Inverse by the classical adjoint over the determinant (the book's method), or nullopt when the
/// matrix has a NaN or infinite entry, is singular to working precision, or its inverse is beyond
/// the finite range. Safe on any input, in constant expressions too (huge and tiny matrices are
/// scaled by a power of two first, exactly).
template <square_matrix_like M>
    requires field_scalar<typename M::value_type>
[[nodiscard]] constexpr std::optional<mat<typename M::value_type, M::row_count, M::row_count>>
try_inverse(const M& m) noexcept {
    using T = typename M::value_type;
    constexpr std::size_t N = M::row_count;
    mat<T, N, N> d = dense(m);
    for (const auto& row : d.rows)
        if (!is_finite(row)) return std::nullopt;
    if constexpr (ieee_floating<T>) {
        // Scale by 2^-e (exact) so the largest entry is in [0.5, 1): the determinant and the
        // cofactors of huge or tiny matrices then neither overflow nor underflow, and
        // inverse(M) = inverse(2^-e M) 2^-e, bit for bit what the unscaled formula gives when
        // it does not overflow. Results beyond the finite range give nullopt; every test is a
        // comparison before the arithmetic, so this holds in constant expressions too.
        T largest = T(0);
        for (const auto& row : d.rows) {
            const T a = detail::max_abs(row);
            if (a > largest) largest = a;
        }
        if (detail::exactly_equal(largest, T(0))) return std::nullopt;
        const int e = cxform::frexp(largest).exponent;
        for (auto& row : d.rows) row = detail::scale_by_pow2(row, -e);
        const T det = detail::det_dense(d);
        if (detail::exactly_equal(det, T(0))) return std::nullopt;
        mat<T, N, N> r = detail::adjugate(d);
        const int det_exp = cxform::frexp(det).exponent;
        for (auto& row : r.rows)
            for (auto& x : row) {
                // |x / det| < 2^(exp(x) - exp(det) + 1), and the result is that times 2^-e:
                // both must stay finite.
                const int q_exp = !detail::exactly_equal(x, T(0)) ? cxform::frexp(x).exponent - det_exp + 1 : 0;
                constexpr int limit = std::numeric_limits<T>::max_exponent;
                if (q_exp > limit || q_exp - e > limit) return std::nullopt;
            }
        r = r / det;
        for (auto& row : r.rows) row = detail::scale_by_pow2(row, -e);
        return r;
    } else {
        const T det = detail::det_dense(d);
        if (detail::exactly_equal(det, T(0)) || !is_finite(det)) return std::nullopt;
        return detail::adjugate(d) / det;
    }
}

/// Inverse: inverse(M) * M == I up to rounding. Precondition: M is not singular (det ≠ 0); in a
/// constant expression a singular matrix is the compile error `matrix_is_singular`, at run time
/// a checked precondition (the result is then NaN or infinite). Untrusted input: try_inverse.
template <square_matrix_like M>
    requires field_scalar<typename M::value_type>
[[nodiscard]] constexpr mat<typename M::value_type, M::row_count, M::row_count> inverse(
    const M& m) noexcept {
    using T = typename M::value_type;
    const auto d = dense(m);
    const T det = detail::det_dense(d);
    CXFORM_EXPECTS(!detail::exactly_equal(det, T(0)), matrix_is_singular);
    return detail::adjugate(d) / det;
}

}  // namespace cxform

CXFORM_FP_END
