// cxform — bake(): transforms a constexpr array of a user's vertex structs in a constant
// expression, member by member according to each member's type (Boost.Hana reflection).
// Needs Boost.Hana (link cxform::hana); not included by the umbrella header.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <array>
#include <cstddef>
#include <type_traits>

#include <boost/hana/accessors.hpp>
#include <boost/hana/concept/struct.hpp>
#include <boost/hana/for_each.hpp>
#include <boost/hana/second.hpp>

#include "affine.hpp"
#include "config.hpp"
#include "geometry.hpp"
#include "mat.hpp"

CXFORM_FP_BEGIN

namespace cxform {

namespace detail {

template <class X>
struct geometric_element {
    using type = void;
};
template <class T, std::size_t N>
struct geometric_element<point<T, N>> {
    using type = T;
    static constexpr std::size_t size = N;
};
template <class T, std::size_t N>
struct geometric_element<direction<T, N>> {
    using type = T;
    static constexpr std::size_t size = N;
};
template <class T, std::size_t N>
struct geometric_element<normal<T, N>> {
    using type = T;
    static constexpr std::size_t size = N;
};

/// One transform prepared for a whole array: its affine form and its normal matrix, computed
/// once (bake fills the normal matrix only when the vertex type has normals, and leaves it zero
/// otherwise: a projection, which has none, is fine for points and directions).
template <class T, std::size_t N>
struct prepared_transform {
    affine<T, N> a;
    mat<T, N, N> normals;
};

template <class Member, class T, std::size_t N>
constexpr void bake_member(Member& m, const prepared_transform<T, N>& x) noexcept {
    using M = std::remove_cvref_t<Member>;
    if constexpr (is_point_v<M> || is_direction_v<M> || is_normal_v<M>) {
        constexpr bool matches =
            std::is_same_v<typename geometric_element<M>::type, T> && geometric_element<M>::size == N;
        static_assert(matches,
                      "cxform::bake: a point/direction/normal member must have the transform's "
                      "element type and dimension (e.g. point<float, 3> with affine<float, 3>)");
        if constexpr (!matches) {
            // diagnosed above
        } else if constexpr (is_point_v<M>) {
            m = transform_point(m, x.a);
        } else if constexpr (is_direction_v<M>) {
            m = transform_direction(m, x.a);
        } else {
            m = apply_normal_matrix(m, x.normals);
        }
    }
    // Any other member (uv, colour, ids, plain vec) is copied untouched.
}

template <class V>
inline constexpr bool has_normal_member = [] {
    bool found = false;
    boost::hana::for_each(boost::hana::accessors<V>(), [&](auto acc) {
        using M = std::remove_cvref_t<decltype(boost::hana::second(acc)(std::declval<V&>()))>;
        found = found || is_normal_v<M>;
    });
    return found;
}();

/// True when every member accessor of the Hana Struct V yields a non-const lvalue reference to
/// the member (BOOST_HANA_DEFINE_STRUCT, BOOST_HANA_ADAPT_STRUCT), so bake can write it in
/// place. BOOST_HANA_ADAPT_ADT's accessors return values: such a type is not bakeable.
template <class V>
constexpr bool members_are_lvalues() {
    bool ok = true;
    boost::hana::for_each(boost::hana::accessors<V>(), [&](auto acc) {
        using R = decltype(boost::hana::second(acc)(std::declval<V&>()));
        ok = ok && std::is_lvalue_reference_v<R> && !std::is_const_v<std::remove_reference_t<R>>;
    });
    return ok;
}

template <class V>
constexpr bool is_bakeable_vertex() {
    if constexpr (boost::hana::Struct<V>::value) {
        return members_are_lvalues<V>();
    } else {
        return false;
    }
}

}  // namespace detail

/// True when V is a struct adapted for Boost.Hana with BOOST_HANA_DEFINE_STRUCT inside it or
/// BOOST_HANA_ADAPT_STRUCT after it, so bake can see and write its members. (BOOST_HANA_ADAPT_ADT
/// is not supported: its accessors return copies, not references to the members.)
template <class V>
inline constexpr bool is_bakeable_vertex_v = detail::is_bakeable_vertex<V>();

/// The vertices transformed by `transform` (an affine<T, N> or any N×N matrix_like: the
/// chapter-5 transforms, dense or structured), usable in a constant expression:
///     constexpr auto baked = cxform::bake(cube, rotation_y(30_deg) * translation(0.0f, 1.0f, 0.0f));
/// Each member is transformed according to its type: point<T, N> by the whole affine map,
/// direction<T, N> by its linear part, normal<T, N> by the inverse transpose of the linear part,
/// re-normalised; every other member (uv, colour, ids) is copied unchanged. The vertex type must
/// be adapted for Hana (a static_assert says so otherwise). Preconditions: with normal members,
/// the linear part is not singular (`matrix_is_singular`) and no normal maps to zero.
/// Bits: the same as the run-time evaluation of the same code (no contraction, see config.hpp).
template <class V, std::size_t K, class X>
[[nodiscard]] constexpr std::array<V, K> bake(const std::array<V, K>& vertices, const X& transform) noexcept {
    constexpr bool adapted = boost::hana::Struct<V>::value;
    static_assert(adapted,
                  "cxform::bake: the vertex type is not adapted for Boost.Hana; declare its "
                  "members with BOOST_HANA_DEFINE_STRUCT(...) or adapt it with "
                  "BOOST_HANA_ADAPT_STRUCT(Type, members...) at namespace scope");
    static_assert(!adapted || is_bakeable_vertex_v<V>,
                  "cxform::bake: every member accessor of the vertex type must yield a non-const "
                  "lvalue reference to the member (BOOST_HANA_DEFINE_STRUCT or "
                  "BOOST_HANA_ADAPT_STRUCT); BOOST_HANA_ADAPT_ADT accessors return copies and are "
                  "not supported");
    if constexpr (is_bakeable_vertex_v<V>) {
        const auto a = to_affine(transform);
        using A = std::remove_cvref_t<decltype(a)>;
        using T = typename A::value_type;
        constexpr std::size_t N = A::dimension;
        constexpr bool with_normals = detail::has_normal_member<V>;
        detail::prepared_transform<T, N> x{a, {}};
        if constexpr (with_normals) x.normals = normal_matrix(a);
        std::array<V, K> out = vertices;
        for (auto& vertex : out)
            boost::hana::for_each(boost::hana::accessors<V>(), [&](auto acc) {
                detail::bake_member(boost::hana::second(acc)(vertex), x);
            });
        return out;
    } else {
        return vertices;
    }
}

}  // namespace cxform

CXFORM_FP_END
