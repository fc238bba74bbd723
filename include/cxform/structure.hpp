// cxform — matrices whose structure (which entries are exactly 0, exactly 1, or general) is
// known at compile time and carried in the type.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <cstddef>
#include <limits>
#include <type_traits>
#include <utility>

#include "config.hpp"
#include "detail/preconditions.hpp"
#include "fixed.hpp"
#include "mat.hpp"
#include "scalar.hpp"
#include "vec.hpp"

CXFORM_DECLARE_VIOLATION(entry_does_not_match_structure)
CXFORM_DECLARE_VIOLATION(malformed_pattern_string)

CXFORM_FP_BEGIN

namespace cxform {

/// What is known at compile time about one matrix entry.
enum class entry : unsigned char {
    zero,    ///< exactly 0
    one,     ///< exactly 1
    general  ///< anything; stored
};

/// The compile-time structure of an R×C matrix: one `entry` per element, row-major. A structural
/// type, so it can be a template argument.
template <std::size_t R, std::size_t C>
struct pattern {
    entry e[R][C];

    [[nodiscard]] constexpr entry operator()(std::size_t i, std::size_t j) const noexcept {
        return e[i][j];
    }
    /// Number of general (stored) entries.
    [[nodiscard]] constexpr std::size_t general_count() const noexcept {
        std::size_t n = 0;
        for (std::size_t i = 0; i < R; ++i)
            for (std::size_t j = 0; j < C; ++j) n += e[i][j] == entry::general ? 1 : 0;
        return n;
    }
    /// Position of entry (i, j) among the stored entries (row-major order).
    [[nodiscard]] constexpr std::size_t storage_index(std::size_t i, std::size_t j) const noexcept {
        std::size_t n = 0;
        for (std::size_t a = 0; a < R; ++a)
            for (std::size_t b = 0; b < C; ++b) {
                if (a == i && b == j) return n;
                n += e[a][b] == entry::general ? 1 : 0;
            }
        return n;
    }
    friend constexpr bool operator==(const pattern&, const pattern&) noexcept = default;
};

/// The pattern with every entry general (a dense matrix).
template <std::size_t R, std::size_t C>
[[nodiscard]] constexpr pattern<R, C> general_pattern() noexcept {
    pattern<R, C> p{};
    for (auto& row : p.e)
        for (auto& x : row) x = entry::general;
    return p;
}

/// A pattern spelled as a string, rows separated by spaces or '/': '0' zero, '1' one, any other
/// letter general. E.g. R_z's structure: `pattern_from<3, 3>("gg0 gg0 001")`. A malformed
/// string is the compile error `malformed_pattern_string`.
template <std::size_t R, std::size_t C, std::size_t L>
[[nodiscard]] consteval pattern<R, C> pattern_from(const char (&text)[L]) noexcept {
    pattern<R, C> p{};
    std::size_t i = 0, j = 0;
    for (std::size_t k = 0; k + 1 < L; ++k) {
        const char ch = text[k];
        if (ch == ' ' || ch == '/') {
            CXFORM_EXPECTS(j == C, malformed_pattern_string);
            ++i;
            j = 0;
            continue;
        }
        CXFORM_EXPECTS(i < R && j < C, malformed_pattern_string);
        p.e[i][j++] = ch == '0' ? entry::zero : ch == '1' ? entry::one : entry::general;
    }
    CXFORM_EXPECTS(i + 1 == R && j == C, malformed_pattern_string);
    return p;
}

/// An R×C matrix of T with compile-time structure P. Stores only the general entries; reads as a
/// matrix (`m[i][j]`, `m(i, j)`), converts implicitly to the dense mat and works wherever a
/// matrix_like is accepted. Products with it cost only its general entries (see structure
/// products below); their values equal the dense product for finite inputs.
template <scalar T, std::size_t R, std::size_t C, pattern<R, C> P>
struct structured_mat {
    using value_type = T;
    static constexpr std::size_t row_count = R;
    static constexpr std::size_t col_count = C;
    static constexpr pattern<R, C> structure = P;
    static constexpr std::size_t stored_count = P.general_count();

    /// The general entries, row-major (one unused slot when there are none).
    T stored[stored_count == 0 ? 1 : stored_count];

  private:
    // Where each general entry sits in `stored`, computed once per type (constant evaluation
    // then reads it instead of re-counting, which made dense() cost ~140 Clang steps).
    struct storage_map {
        std::size_t index[R][C];
    };
    static constexpr storage_map map = [] {
        storage_map m{};
        for (std::size_t i = 0; i < R; ++i)
            for (std::size_t j = 0; j < C; ++j) m.index[i][j] = P.storage_index(i, j);
        return m;
    }();

    template <std::size_t I, std::size_t... J>
    [[nodiscard]] constexpr vec<T, C> dense_row(std::index_sequence<J...>) const noexcept {
        return {{(P.e[I][J] == entry::zero  ? T(0)
                  : P.e[I][J] == entry::one ? T(1)
                                            : stored[map.index[I][J]])...}};
    }
    template <std::size_t... I>
    [[nodiscard]] constexpr mat<T, R, C> dense_rows(std::index_sequence<I...>) const noexcept {
        return {{dense_row<I>(std::make_index_sequence<C>{})...}};
    }

  public:
    /// Entry (i, j).
    [[nodiscard]] constexpr T operator()(std::size_t i, std::size_t j) const noexcept {
        CXFORM_EXPECTS(i < R && j < C, index_out_of_range);
        switch (P.e[i][j]) {
            case entry::zero: return T(0);
            case entry::one: return T(1);
            default: return stored[map.index[i][j]];
        }
    }

    /// Read-only view of row i: `m[i][j]`.
    struct row_view {
        const structured_mat* m;
        std::size_t i;
        [[nodiscard]] constexpr T operator[](std::size_t j) const noexcept { return (*m)(i, j); }
    };
    [[nodiscard]] constexpr row_view operator[](std::size_t i) const noexcept {
        CXFORM_EXPECTS(i < R, index_out_of_range);
        return {this, i};
    }

    /// The dense matrix with the same entries.
    [[nodiscard]] constexpr mat<T, R, C> dense() const noexcept {
        return dense_rows(std::make_index_sequence<R>{});
    }
    constexpr operator mat<T, R, C>() const noexcept { return dense(); }  // NOLINT: implicit by design

    /// Builds one from a dense matrix. Precondition: m's zero and one entries are exactly 0 and 1
    /// where P says so (`entry_does_not_match_structure` otherwise).
    [[nodiscard]] static constexpr structured_mat from_dense(const mat<T, R, C>& m) noexcept {
        structured_mat s{};
        for (std::size_t i = 0; i < R; ++i)
            for (std::size_t j = 0; j < C; ++j) {
                const T& x = m.rows[i].elems[j];
                switch (P.e[i][j]) {
                    case entry::zero: CXFORM_EXPECTS(detail::exactly_equal(x, T(0)), entry_does_not_match_structure); break;
                    case entry::one: CXFORM_EXPECTS(detail::exactly_equal(x, T(1)), entry_does_not_match_structure); break;
                    default: s.stored[map.index[i][j]] = x;
                }
            }
        return s;
    }
};

/// structured_mat<T, R, C, P>::from_dense(m), with T, R and C deduced.
template <auto P, scalar T, std::size_t R, std::size_t C>
    requires std::same_as<decltype(P), const pattern<R, C>> || std::same_as<decltype(P), pattern<R, C>>
[[nodiscard]] constexpr structured_mat<T, R, C, P> make_structured(const mat<T, R, C>& m) noexcept {
    return structured_mat<T, R, C, P>::from_dense(m);
}

/// True for every structured_mat.
template <class M>
inline constexpr bool is_structured_v = false;
template <class T, std::size_t R, std::size_t C, pattern<R, C> P>
inline constexpr bool is_structured_v<structured_mat<T, R, C, P>> = true;
template <class M>
inline constexpr bool is_structured_v<const M> = is_structured_v<M>;

/// The compile-time structure of any matrix_like type: P for structured_mat<T, R, C, P>, all
/// general for anything else (a dense mat knows nothing at compile time).
template <matrix_like M>
inline constexpr pattern<M::row_count, M::col_count> structure_of_v =
    general_pattern<M::row_count, M::col_count>();
template <class T, std::size_t R, std::size_t C, pattern<R, C> P>
inline constexpr pattern<R, C> structure_of_v<structured_mat<T, R, C, P>> = P;
template <matrix_like M>
inline constexpr pattern<M::row_count, M::col_count> structure_of_v<const M> = structure_of_v<M>;

// ---------------------------------------------------------------------------------------------
// Structured products. Each entry of a product is the sum, in index order, of the terms whose
// factors are not structurally zero, exactly as mat.hpp's dense product sums all of them (left to
// right, through detail::mul). A term with a structural-one factor is added without a multiply
// when one_is_exact_v<T>; otherwise it is multiplied by T(1) like the dense product does.
//
// What holds (finite inputs, IEEE round-to-nearest): each entry compares equal (==) to the
// dense product's, and has the same bits unless it is zero. Skipped terms are x·0 = ±0, and
// adding ±0 changes no non-zero sum; but a sum that is zero may differ in the sign of that zero
// (−0 + +0 is +0, and an all-zero column gives +0 where the dense sum of the terms x·0 gives −0
// when every x is negative). Multiply by dense(S) when the sign of a zero result matters.
// ---------------------------------------------------------------------------------------------

/// True when T(1) * x == x (same bits) for every value x of T, so a structural one may be applied
/// without a multiply. True for the arithmetic types (IEEE: 1 · x is exact, NaN aside); false by
/// default for class types, whose T(1) may not be an exact unit (Q15 fixed point saturates T(1)
/// to 32767/32768). Specialize `one_is_exact` for your type to opt in.
template <class T>
struct one_is_exact : std::bool_constant<std::is_arithmetic_v<T>> {};
template <class T>
inline constexpr bool one_is_exact_v = one_is_exact<T>::value;
/// A structural one is exact for a fixed type that can represent 1 (q16_16: T(1) * x == x);
/// not for q15/q31, whose T(1) saturates to 1 − 2^-FracBits.
template <class Int, int F>
struct one_is_exact<fixed<Int, F>> : std::bool_constant<(F < std::numeric_limits<Int>::digits)> {};

/// The structure of A·B: entry (i, j) is zero when every term A(i,k)·B(k,j) has a zero factor;
/// one when exactly one term survives, both its factors are one and `exact_one` (the scalar's
/// one is exact, see one_is_exact); general otherwise.
template <std::size_t R, std::size_t K, std::size_t C>
[[nodiscard]] constexpr pattern<R, C> product_pattern(const pattern<R, K>& a,
                                                      const pattern<K, C>& b,
                                                      bool exact_one = true) noexcept {
    pattern<R, C> p{};
    for (std::size_t i = 0; i < R; ++i)
        for (std::size_t j = 0; j < C; ++j) {
            std::size_t live = 0;
            bool ones = true;
            for (std::size_t k = 0; k < K; ++k) {
                if (a.e[i][k] == entry::zero || b.e[k][j] == entry::zero) continue;
                ++live;
                ones = ones && a.e[i][k] == entry::one && b.e[k][j] == entry::one;
            }
            p.e[i][j] = live == 0                        ? entry::zero
                        : (live == 1 && ones && exact_one) ? entry::one
                                                           : entry::general;
        }
    return p;
}

/// The structure of the transpose.
template <std::size_t R, std::size_t C>
[[nodiscard]] constexpr pattern<C, R> transpose_pattern(const pattern<R, C>& a) noexcept {
    pattern<C, R> p{};
    for (std::size_t i = 0; i < R; ++i)
        for (std::size_t j = 0; j < C; ++j) p.e[j][i] = a.e[i][j];
    return p;
}

namespace detail {

// The compile-time kinds of the N factors on one side of a dot product.
template <std::size_t N>
struct kind_list {
    static constexpr std::size_t size = N;
    entry k[N];
};
template <std::size_t R, std::size_t C>
constexpr kind_list<C> row_kinds(const pattern<R, C>& p, std::size_t i) noexcept {
    kind_list<C> l{};
    for (std::size_t j = 0; j < C; ++j) l.k[j] = p.e[i][j];
    return l;
}
template <std::size_t R, std::size_t C>
constexpr kind_list<R> column_kinds(const pattern<R, C>& p, std::size_t j) noexcept {
    kind_list<R> l{};
    for (std::size_t i = 0; i < R; ++i) l.k[i] = p.e[i][j];
    return l;
}
template <std::size_t N>
constexpr kind_list<N> general_kinds() noexcept {
    kind_list<N> l{};
    for (auto& x : l.k) x = entry::general;
    return l;
}
template <std::size_t N>
constexpr std::size_t first_live_term(const kind_list<N>& a, const kind_list<N>& b,
                                      std::size_t from) noexcept {
    for (std::size_t k = from; k < N; ++k)
        if (a.k[k] != entry::zero && b.k[k] != entry::zero) return k;
    return N;
}

template <std::size_t K>
using index_c = std::integral_constant<std::size_t, K>;

// The value of a factor of compile-time kind `kind` (one or general).
template <class T, entry kind, std::size_t K, class G>
[[nodiscard, gnu::always_inline]] constexpr T structured_factor(const G& g) noexcept {
    if constexpr (kind == entry::one) {
        return T(1);
    } else {
        return g(index_c<K>{});
    }
}

// One term a_K · b_K with compile-time kinds A and B (neither zero). ga(index_c<K>) and
// gb(index_c<K>) return the factors' values; they are called only for general factors.
template <class T, entry A, entry B, std::size_t K, class GA, class GB>
[[nodiscard, gnu::always_inline]] constexpr T structured_term(const GA& ga, const GB& gb) noexcept {
    if constexpr (one_is_exact_v<T> && A == entry::one && B == entry::one) {
        return T(1);
    } else if constexpr (one_is_exact_v<T> && A == entry::one) {
        return gb(index_c<K>{});
    } else if constexpr (one_is_exact_v<T> && B == entry::one) {
        return ga(index_c<K>{});
    } else {
        return mul(structured_factor<T, A, K>(ga), structured_factor<T, B, K>(gb));
    }
}

// Σ a_k b_k for k = 0..N−1 in index order, terms with a structural-zero factor skipped; the first
// surviving term starts the sum (as the dense product starts it with its first term). KA and KB
// are kind_list<N> values. No surviving term gives T(0).
template <class T, auto KA, auto KB, class GA, class GB>
[[nodiscard, gnu::always_inline]] constexpr T structured_dot(const GA& ga, const GB& gb) noexcept {
    constexpr std::size_t n = decltype(KA)::size;
    constexpr std::size_t first = first_live_term(KA, KB, 0);
    if constexpr (first == n) {
        return T(0);
    } else if constexpr (has_exact_accumulator<T>) {
        // Fixed point: the surviving products summed exactly (exact_accumulator), rounded once,
        // as the dense products do. A skipped term adds exactly 0 to an exact sum and a
        // structural one is multiplied as T(1), like the dense product multiplies by it, so the
        // result is the dense one bit for bit.
        typename exact_accumulator<T>::type acc{};
        [&]<std::size_t... I>(std::index_sequence<I...>) {
            (
                [&] {
                    constexpr std::size_t k = first + I;
                    if constexpr (KA.k[k] != entry::zero && KB.k[k] != entry::zero)
                        acc.add(structured_factor<T, KA.k[k], k>(ga),
                                structured_factor<T, KB.k[k], k>(gb));
                }(),
                ...);
        }(std::make_index_sequence<n - first>{});
        return acc.result();
    } else {
        T s = structured_term<T, KA.k[first], KB.k[first], first>(ga, gb);
        [&]<std::size_t... I>(std::index_sequence<I...>) {
            (
                [&] {
                    constexpr std::size_t k = first + 1 + I;
                    if constexpr (KA.k[k] != entry::zero && KB.k[k] != entry::zero)
                        s = s + structured_term<T, KA.k[k], KB.k[k], k>(ga, gb);
                }(),
                ...);
        }(std::make_index_sequence<n - first - 1>{});
        return s;
    }
}

template <std::size_t N, class F>
[[gnu::always_inline]] constexpr void static_for(F&& f) noexcept {
    [&]<std::size_t... I>(std::index_sequence<I...>) { (f(index_c<I>{}), ...); }(
        std::make_index_sequence<N>{});
}

}  // namespace detail

namespace detail {
// v * S: element j sums v[i] · S(i, j) over the rows i where S(i, j) is not structurally zero.
template <class T, std::size_t R, std::size_t C, pattern<R, C> P>
[[nodiscard, gnu::always_inline]] constexpr vec<T, C> vec_times_structured(
    const vec<T, R>& v, const structured_mat<T, R, C, P>& s) noexcept {
    vec<T, C> r{};
    static_for<C>([&](auto j) {
        constexpr std::size_t J = decltype(j)::value;
        r.elems[J] = structured_dot<T, general_kinds<R>(), column_kinds(P, J)>(
            [&](auto i) -> const T& { return v.elems[decltype(i)::value]; },
            [&](auto i) -> const T& {
                constexpr std::size_t idx = P.storage_index(decltype(i)::value, J);
                return s.stored[idx];
            });
    });
    return r;
}
// S * v: element i sums S(i, k) · v[k] over the non-zero entries of row i.
template <class T, std::size_t R, std::size_t C, pattern<R, C> P>
[[nodiscard, gnu::always_inline]] constexpr vec<T, R> structured_times_vec(
    const structured_mat<T, R, C, P>& s, const vec<T, C>& v) noexcept {
    vec<T, R> r{};
    static_for<R>([&](auto i) {
        constexpr std::size_t I = decltype(i)::value;
        r.elems[I] = structured_dot<T, row_kinds(P, I), general_kinds<C>()>(
            [&](auto k) -> const T& {
                constexpr std::size_t idx = P.storage_index(I, decltype(k)::value);
                return s.stored[idx];
            },
            [&](auto k) -> const T& { return v.elems[decltype(k)::value]; });
    });
    return r;
}
}  // namespace detail

/// Row vector times structured matrix, v' = v S (the book's convention): element j sums
/// v[i] · S(i, j) over the rows i where S(i, j) is not structurally zero, multiplying only by the
/// general entries. Equals v * dense(S) as stated above (same bits but for the sign of a zero;
/// for fixed point, bit for bit: its exact_accumulator).
template <scalar T, std::size_t R, std::size_t C, pattern<R, C> P>
[[nodiscard]] constexpr vec<T, C> operator*(const vec<T, R>& v,
                                            const structured_mat<T, R, C, P>& s) noexcept {
    return detail::vec_times_structured(v, s);
}

/// Structured matrix times column vector (the column-vector convention): element i sums
/// S(i, k) · v[k] over the non-zero entries of row i. Equals dense(S) * v as stated above.
template <scalar T, std::size_t R, std::size_t C, pattern<R, C> P>
[[nodiscard]] constexpr vec<T, R> operator*(const structured_mat<T, R, C, P>& s,
                                            const vec<T, C>& v) noexcept {
    return detail::structured_times_vec(s, v);
}

/// The product of two structured matrices, structured: its pattern is product_pattern(PA, PB)
/// (computed at compile time), so `rotation_z(a) * scale(2.0, 3.0, 1.0)` keeps its zeros.
/// Only its general entries are computed, each costing only the terms that survive. With row
/// vectors v * (A * B) == (v * A) * B up to rounding: A applies first.
template <scalar T, std::size_t R, std::size_t K, std::size_t C, pattern<R, K> PA,
          pattern<K, C> PB>
[[nodiscard]] constexpr structured_mat<T, R, C, product_pattern(PA, PB, one_is_exact_v<T>)>
operator*(const structured_mat<T, R, K, PA>& a, const structured_mat<T, K, C, PB>& b) noexcept {
    constexpr pattern<R, C> P = product_pattern(PA, PB, one_is_exact_v<T>);
    structured_mat<T, R, C, P> r{};
    detail::static_for<R>([&](auto i) {
        constexpr std::size_t I = decltype(i)::value;
        detail::static_for<C>([&](auto j) {
            constexpr std::size_t J = decltype(j)::value;
            if constexpr (P.e[I][J] == entry::general) {
                r.stored[P.storage_index(I, J)] =
                    detail::structured_dot<T, detail::row_kinds(PA, I), detail::column_kinds(PB, J)>(
                        [&](auto k) -> const T& {
                            constexpr std::size_t idx = PA.storage_index(I, decltype(k)::value);
                            return a.stored[idx];
                        },
                        [&](auto k) -> const T& {
                            constexpr std::size_t idx = PB.storage_index(decltype(k)::value, J);
                            return b.stored[idx];
                        });
            }
        });
    });
    return r;
}

/// Structured times dense: a dense product that skips the structured factor's zeros and ones.
template <scalar T, std::size_t R, std::size_t K, std::size_t C, pattern<R, K> PA>
[[nodiscard]] constexpr mat<T, R, C> operator*(const structured_mat<T, R, K, PA>& a,
                                               const mat<T, K, C>& b) noexcept {
    mat<T, R, C> r{};
    detail::static_for<R>([&](auto i) {
        constexpr std::size_t I = decltype(i)::value;
        detail::static_for<C>([&](auto j) {
            constexpr std::size_t J = decltype(j)::value;
            r.rows[I].elems[J] =
                detail::structured_dot<T, detail::row_kinds(PA, I), detail::general_kinds<K>()>(
                    [&](auto k) -> const T& {
                        constexpr std::size_t idx = PA.storage_index(I, decltype(k)::value);
                        return a.stored[idx];
                    },
                    [&](auto k) -> const T& { return b.rows[decltype(k)::value].elems[J]; });
        });
    });
    return r;
}

/// Dense times structured: a dense product that skips the structured factor's zeros and ones.
template <scalar T, std::size_t R, std::size_t K, std::size_t C, pattern<K, C> PB>
[[nodiscard]] constexpr mat<T, R, C> operator*(const mat<T, R, K>& a,
                                               const structured_mat<T, K, C, PB>& b) noexcept {
    mat<T, R, C> r{};
    detail::static_for<R>([&](auto i) { r.rows[decltype(i)::value] = a.rows[decltype(i)::value] * b; });
    return r;
}

// ---------------------------------------------------------------------------------------------
// Element-wise arithmetic, so that a structured matrix works wherever a dense one does. Results
// keep what stays known (a zero plus a zero is zero, a one plus a zero is one, a multiple of a
// zero is zero); only the entries that are not known are computed. Values: as the dense
// operation's for finite inputs and finite results, bit for bit except the sign of a zero.
// ---------------------------------------------------------------------------------------------

/// The structure of A + B: zero + zero is zero, one + zero (either order) is one, else general.
template <std::size_t R, std::size_t C>
[[nodiscard]] constexpr pattern<R, C> sum_pattern(const pattern<R, C>& a, const pattern<R, C>& b) noexcept {
    pattern<R, C> p{};
    for (std::size_t i = 0; i < R; ++i)
        for (std::size_t j = 0; j < C; ++j) {
            const entry x = a.e[i][j], y = b.e[i][j];
            p.e[i][j] = x == entry::zero ? (y == entry::general ? entry::general : y)
                        : y == entry::zero ? (x == entry::general ? entry::general : x)
                                           : entry::general;
        }
    return p;
}

/// The structure of A − B: zero − zero is zero, one − zero is one, else general.
template <std::size_t R, std::size_t C>
[[nodiscard]] constexpr pattern<R, C> difference_pattern(const pattern<R, C>& a,
                                                         const pattern<R, C>& b) noexcept {
    pattern<R, C> p{};
    for (std::size_t i = 0; i < R; ++i)
        for (std::size_t j = 0; j < C; ++j) {
            const entry x = a.e[i][j], y = b.e[i][j];
            p.e[i][j] = y == entry::zero && x != entry::general ? x : entry::general;
        }
    return p;
}

/// The structure of k·A (and −A, A / k): the zeros stay, everything else is general.
template <std::size_t R, std::size_t C>
[[nodiscard]] constexpr pattern<R, C> scaled_pattern(const pattern<R, C>& a) noexcept {
    pattern<R, C> p{};
    for (std::size_t i = 0; i < R; ++i)
        for (std::size_t j = 0; j < C; ++j)
            p.e[i][j] = a.e[i][j] == entry::zero ? entry::zero : entry::general;
    return p;
}

namespace detail {
// Entry (I, J) of a structured matrix as a value (T(0), T(1) or the stored one).
template <std::size_t I, std::size_t J, class T, std::size_t R, std::size_t C, pattern<R, C> P>
[[nodiscard, gnu::always_inline]] constexpr T structured_entry(const structured_mat<T, R, C, P>& s) noexcept {
    if constexpr (P.e[I][J] == entry::zero) {
        return T(0);
    } else if constexpr (P.e[I][J] == entry::one) {
        return T(1);
    } else {
        return s.stored[P.storage_index(I, J)];
    }
}
// r's general entries from f(index_c<I>, index_c<J>).
template <class T, std::size_t R, std::size_t C, pattern<R, C> P, class F>
[[nodiscard, gnu::always_inline]] constexpr structured_mat<T, R, C, P> build_structured(F&& f) noexcept {
    structured_mat<T, R, C, P> r{};
    static_for<R>([&](auto i) {
        static_for<C>([&](auto j) {
            constexpr std::size_t I = decltype(i)::value, J = decltype(j)::value;
            if constexpr (P.e[I][J] == entry::general) r.stored[P.storage_index(I, J)] = f(i, j);
        });
    });
    return r;
}
}  // namespace detail

/// A + B, structured (sum_pattern): an entry where one side is a structural zero is copied.
template <scalar T, std::size_t R, std::size_t C, pattern<R, C> PA, pattern<R, C> PB>
[[nodiscard]] constexpr structured_mat<T, R, C, sum_pattern(PA, PB)> operator+(
    const structured_mat<T, R, C, PA>& a, const structured_mat<T, R, C, PB>& b) noexcept {
    return detail::build_structured<T, R, C, sum_pattern(PA, PB)>([&](auto i, auto j) -> T {
        constexpr std::size_t I = decltype(i)::value, J = decltype(j)::value;
        if constexpr (PA.e[I][J] == entry::zero) {
            return detail::structured_entry<I, J>(b);
        } else if constexpr (PB.e[I][J] == entry::zero) {
            return detail::structured_entry<I, J>(a);
        } else {
            return detail::structured_entry<I, J>(a) + detail::structured_entry<I, J>(b);
        }
    });
}

/// A − B, structured (difference_pattern): B's structural zeros copy A's entry.
template <scalar T, std::size_t R, std::size_t C, pattern<R, C> PA, pattern<R, C> PB>
[[nodiscard]] constexpr structured_mat<T, R, C, difference_pattern(PA, PB)> operator-(
    const structured_mat<T, R, C, PA>& a, const structured_mat<T, R, C, PB>& b) noexcept {
    return detail::build_structured<T, R, C, difference_pattern(PA, PB)>([&](auto i, auto j) -> T {
        constexpr std::size_t I = decltype(i)::value, J = decltype(j)::value;
        if constexpr (PB.e[I][J] == entry::zero) {
            return detail::structured_entry<I, J>(a);
        } else if constexpr (PA.e[I][J] == entry::zero) {
            return -detail::structured_entry<I, J>(b);
        } else {
            return detail::structured_entry<I, J>(a) - detail::structured_entry<I, J>(b);
        }
    });
}

/// −A, structured (scaled_pattern: the zeros stay).
template <scalar T, std::size_t R, std::size_t C, pattern<R, C> P>
[[nodiscard]] constexpr structured_mat<T, R, C, scaled_pattern(P)> operator-(
    const structured_mat<T, R, C, P>& a) noexcept {
    return detail::build_structured<T, R, C, scaled_pattern(P)>([&](auto i, auto j) -> T {
        return -detail::structured_entry<decltype(i)::value, decltype(j)::value>(a);
    });
}

/// A · k and k · A, structured (the zeros stay); a structural one becomes k without a multiply
/// when one_is_exact_v<T>.
template <scalar T, std::size_t R, std::size_t C, pattern<R, C> P>
[[nodiscard]] constexpr structured_mat<T, R, C, scaled_pattern(P)> operator*(
    const structured_mat<T, R, C, P>& a, const std::type_identity_t<T>& k) noexcept {
    return detail::build_structured<T, R, C, scaled_pattern(P)>([&](auto i, auto j) -> T {
        constexpr std::size_t I = decltype(i)::value, J = decltype(j)::value;
        if constexpr (one_is_exact_v<T> && P.e[I][J] == entry::one) {
            return k;
        } else {
            return detail::structured_entry<I, J>(a) * k;
        }
    });
}
template <scalar T, std::size_t R, std::size_t C, pattern<R, C> P>
[[nodiscard]] constexpr structured_mat<T, R, C, scaled_pattern(P)> operator*(
    const std::type_identity_t<T>& k, const structured_mat<T, R, C, P>& a) noexcept {
    return detail::build_structured<T, R, C, scaled_pattern(P)>([&](auto i, auto j) -> T {
        constexpr std::size_t I = decltype(i)::value, J = decltype(j)::value;
        if constexpr (one_is_exact_v<T> && P.e[I][J] == entry::one) {
            return k;
        } else {
            return k * detail::structured_entry<I, J>(a);
        }
    });
}

/// A / k, structured (the zeros stay: for k = 0 the dense quotient has NaN there instead).
template <field_scalar T, std::size_t R, std::size_t C, pattern<R, C> P>
[[nodiscard]] constexpr structured_mat<T, R, C, scaled_pattern(P)> operator/(
    const structured_mat<T, R, C, P>& a, const std::type_identity_t<T>& k) noexcept {
    return detail::build_structured<T, R, C, scaled_pattern(P)>([&](auto i, auto j) -> T {
        return detail::structured_entry<decltype(i)::value, decltype(j)::value>(a) / k;
    });
}

namespace detail {
// a ∘ m (StructuredLeft) or m ∘ a, ∘ being + or −, M dense: the dense result; where a has a
// structural zero, m's entry is copied (negated for a − m), with no arithmetic on it.
template <char Op, bool StructuredLeft, class T, std::size_t R, std::size_t C, pattern<R, C> P>
[[nodiscard, gnu::always_inline]] constexpr mat<T, R, C> plus_minus_dense(
    const structured_mat<T, R, C, P>& a, const mat<T, R, C>& m) noexcept {
    mat<T, R, C> r = m;
    static_for<R>([&](auto i) {
        static_for<C>([&](auto j) {
            constexpr std::size_t I = decltype(i)::value, J = decltype(j)::value;
            T& x = r.rows[I].elems[J];
            if constexpr (P.e[I][J] == entry::zero) {
                if constexpr (Op == '-' && StructuredLeft) x = -x;
            } else if constexpr (Op == '+') {
                x = StructuredLeft ? structured_entry<I, J>(a) + x : x + structured_entry<I, J>(a);
            } else {
                x = StructuredLeft ? structured_entry<I, J>(a) - x : x - structured_entry<I, J>(a);
            }
        });
    });
    return r;
}
}  // namespace detail

/// A + M, M + A, A − M, M − A with M dense: the dense result, A's structural zeros copying M.
template <scalar T, std::size_t R, std::size_t C, pattern<R, C> P>
[[nodiscard]] constexpr mat<T, R, C> operator+(const structured_mat<T, R, C, P>& a,
                                               const mat<T, R, C>& m) noexcept {
    return detail::plus_minus_dense<'+', true>(a, m);
}
template <scalar T, std::size_t R, std::size_t C, pattern<R, C> P>
[[nodiscard]] constexpr mat<T, R, C> operator+(const mat<T, R, C>& m,
                                               const structured_mat<T, R, C, P>& a) noexcept {
    return detail::plus_minus_dense<'+', false>(a, m);
}
template <scalar T, std::size_t R, std::size_t C, pattern<R, C> P>
[[nodiscard]] constexpr mat<T, R, C> operator-(const structured_mat<T, R, C, P>& a,
                                               const mat<T, R, C>& m) noexcept {
    return detail::plus_minus_dense<'-', true>(a, m);
}
template <scalar T, std::size_t R, std::size_t C, pattern<R, C> P>
[[nodiscard]] constexpr mat<T, R, C> operator-(const mat<T, R, C>& m,
                                               const structured_mat<T, R, C, P>& a) noexcept {
    return detail::plus_minus_dense<'-', false>(a, m);
}

/// The transpose, keeping the structure (transpose_pattern(P)); no arithmetic.
template <scalar T, std::size_t R, std::size_t C, pattern<R, C> P>
[[nodiscard]] constexpr structured_mat<T, C, R, transpose_pattern(P)> transpose(
    const structured_mat<T, R, C, P>& m) noexcept {
    constexpr pattern<C, R> Q = transpose_pattern(P);
    structured_mat<T, C, R, Q> t{};
    for (std::size_t i = 0; i < R; ++i)
        for (std::size_t j = 0; j < C; ++j)
            if (P.e[i][j] == entry::general) t.stored[Q.storage_index(j, i)] = m.stored[P.storage_index(i, j)];
    return t;
}

}  // namespace cxform

CXFORM_FP_END
