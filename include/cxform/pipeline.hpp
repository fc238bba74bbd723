// cxform — pipeline(t1, t2, ...): a heterogeneous sequence of transforms held in a hana::tuple,
// applied in order to a row vector and folded into one matrix in a constant expression, keeping
// the compile-time structure where the types allow. Uses Boost.Hana (Boost >= 1.74), so it is
// NOT included by the umbrella <cxform/cxform.hpp>: include <cxform/pipeline.hpp> yourself.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <type_traits>
#include <utility>

#include <boost/hana/at.hpp>
#include <boost/hana/equal.hpp>
#include <boost/hana/fold_left.hpp>
#include <boost/hana/length.hpp>
#include <boost/hana/tuple.hpp>
#include <boost/hana/unpack.hpp>

#include "affine.hpp"
#include "approx.hpp"
#include "classify.hpp"
#include "config.hpp"
#include "kind.hpp"
#include "mat.hpp"
#include "scalar.hpp"
#include "structure.hpp"
#include "vec.hpp"

CXFORM_FP_BEGIN

namespace cxform {

namespace detail {
// The type of v * s1 * s2 * ..., or no `type` when some step does not apply to what precedes it.
template <class V, class... S>
struct chain_result {};
template <class V>
struct chain_result<V> {
    using type = V;
};
template <class V, class S, class... Rest>
    requires requires(const V& v, const S& s) { v * s; }
struct chain_result<V, S, Rest...>
    : chain_result<std::remove_cvref_t<decltype(std::declval<const V&>() * std::declval<const S&>())>,
                   Rest...> {};

struct times {
    template <class A, class B>
    constexpr auto operator()(const A& a, const B& b) const noexcept {
        return a * b;
    }
};
}  // namespace detail

/// True when the row vector (or matrix) V can be sent through the steps S... in order.
template <class V, class... S>
concept chainable = requires { typename detail::chain_result<V, S...>::type; };

/// A sequence of transforms applied in order, for row vectors: p(v) = v * t1 * t2 * ... (t1
/// first, the book's convention). The steps may have different types (structured rotations,
/// scales, shears, dense matrices, ...) and are held as a hana::tuple in `steps`. A literal type:
/// constexpr pipelines are inspected and folded at compile time. Build with cxform::pipeline.
template <class... Steps>
struct pipeline_of {
    static_assert(sizeof...(Steps) > 0, "a pipeline has at least one step");

    boost::hana::tuple<Steps...> steps;

    /// Number of steps.
    static constexpr std::size_t size = sizeof...(Steps);

    /// v sent through every step in order: ((v * t1) * t2) * ... . Each product is the step's own
    /// (a structured step costs only its general entries).
    template <class V>
        requires chainable<V, Steps...>
    [[nodiscard]] constexpr auto operator()(const V& v) const noexcept {
        return typename detail::chain_result<V, Steps...>::type(
            boost::hana::fold_left(steps, v, detail::times{}));
    }
};

/// The pipeline of t1, t2, ... applied in that order: `pipeline(rotation_z(a), scale(2.0, 3.0,
/// 1.0))(v) == v * rotation_z(a) * scale(2.0, 3.0, 1.0)`.
template <class... Steps>
    requires(sizeof...(Steps) > 0)
[[nodiscard]] constexpr pipeline_of<std::remove_cvref_t<Steps>...> pipeline(Steps&&... steps) noexcept {
    return {boost::hana::make_tuple(std::forward<Steps>(steps)...)};
}

/// p(v), under a name that also meant apply<M>(v) (apply.hpp): write p(v). Kept one release.
template <class... Steps, class V>
    requires chainable<V, Steps...>
[[deprecated("use p(v)")]] [[nodiscard]] constexpr auto apply(const pipeline_of<Steps...>& p,
                                                              const V& v) noexcept {
    return p(v);
}

/// The number of steps, as a Hana integral constant (usable in constant expressions even when p
/// is not); p.size is the same number as a std::size_t.
template <class... Steps>
[[nodiscard]] constexpr auto step_count(const pipeline_of<Steps...>& p) noexcept {
    return boost::hana::length(p.steps);
}

/// step_count(p), under the name of vec.hpp's length(v) (the norm). Kept one release.
template <class... Steps>
[[deprecated("use step_count(p)")]] [[nodiscard]] constexpr auto length(
    const pipeline_of<Steps...>& p) noexcept {
    return step_count(p);
}

/// Step i (a Hana index: `step(p, hana::size_c<1>)`, or `step<1>(p)`).
template <std::size_t I, class... Steps>
[[nodiscard]] constexpr const auto& step(const pipeline_of<Steps...>& p) noexcept {
    return boost::hana::at_c<I>(p.steps);
}
template <class... Steps, class Index>
[[nodiscard]] constexpr const auto& step(const pipeline_of<Steps...>& p, Index i) noexcept {
    return boost::hana::at(p.steps, i);
}

/// A pipeline followed by one more step, or by another pipeline's steps.
template <class... Steps, class Next>
[[nodiscard]] constexpr auto then(const pipeline_of<Steps...>& p, const Next& next) noexcept {
    return boost::hana::unpack(p.steps, [&](const auto&... s) { return pipeline(s..., next); });
}
template <class... A, class... B>
[[nodiscard]] constexpr auto then(const pipeline_of<A...>& p, const pipeline_of<B...>& q) noexcept {
    return boost::hana::unpack(p.steps, [&](const auto&... a) {
        return boost::hana::unpack(q.steps, [&](const auto&... b) { return pipeline(a..., b...); });
    });
}

/// The single matrix t1 * t2 * ... equivalent to p (v * compose(p) == p(v) up to rounding),
/// folded left to right with the steps' own products: structured steps give a structured
/// result whose pattern is computed at compile time (rotation_z(a) * scale(2.0, 3.0, 1.0) keeps
/// its zeros); a dense step makes the rest dense.
template <class... Steps>
    requires(matrix_like<Steps> && ...)
[[nodiscard]] constexpr auto compose(const pipeline_of<Steps...>& p) noexcept {
    return boost::hana::fold_left(p.steps, detail::times{});
}

/// The kind of each step of p, in order (kind_of).
template <class... Steps>
    requires(square_matrix_like<Steps> && ...)
[[nodiscard]] constexpr std::array<transform_kind, sizeof...(Steps)> kinds(
    const pipeline_of<Steps...>& p) noexcept {
    return boost::hana::unpack(p.steps, [](const auto&... s) {
        return std::array<transform_kind, sizeof...(Steps)>{kind_of(s)...};
    });
}

/// The compile-time structure of each step's type (structure_of_v: all general for a dense
/// step), as a hana::tuple of patterns.
template <class... Steps>
[[nodiscard]] constexpr auto structures(const pipeline_of<Steps...>&) noexcept {
    return boost::hana::make_tuple(structure_of_v<Steps>...);
}

/// The determinant of compose(p): the factor by which p scales volume (area in 2D).
template <class... Steps>
    requires(square_matrix_like<Steps> && ...)
[[nodiscard]] constexpr auto determinant(const pipeline_of<Steps...>& p) noexcept {
    return determinant(compose(p));
}

/// True when p preserves handedness: no step is singular and an even number of them flip it
/// (det < 0). Decided step by step from the signs of their determinants, so the rounding of a
/// long product cannot change the answer.
template <class... Steps>
    requires(square_matrix_like<Steps> && ...)
[[nodiscard]] constexpr bool preserves_handedness(const pipeline_of<Steps...>& p) noexcept {
    return boost::hana::unpack(p.steps, [](const auto&... s) {
        bool singular = false;
        unsigned flips = 0;
        (
            [&] {
                using T = typename std::remove_cvref_t<decltype(s)>::value_type;
                const T d = determinant(s);
                singular = singular || !(d < T(0) || T(0) < d);
                flips += d < T(0) ? 1u : 0u;
            }(),
            ...);
        return !singular && flips % 2 == 0;
    });
}

}  // namespace cxform

CXFORM_FP_END
