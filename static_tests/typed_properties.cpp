// The property suites of support/properties.hpp (orthogonality, det = 1, R(θ) R(−θ) = I, inverse
// round trips, det S(n̂, k) = k, projections idempotent, reflections involutive, ...) instantiated
// over float, double and long double × 2D and 3D with Boost.Hana: one suite per dimension,
// written once, checked for every (type, dimension) pair of hana::cartesian_product.
// Tolerances are in epsilons of the type under test, so one number serves all three types.
#include <cxform/angle.hpp>
#include <cxform/classify.hpp>
#include <cxform/projection.hpp>
#include <cxform/reflection.hpp>
#include <cxform/rotation.hpp>
#include <cxform/scale.hpp>
#include <cxform/shear.hpp>

#include <boost/hana/at.hpp>
#include <boost/hana/cartesian_product.hpp>
#include <boost/hana/equal.hpp>
#include <boost/hana/for_each.hpp>
#include <boost/hana/integral_constant.hpp>
#include <boost/hana/length.hpp>
#include <boost/hana/tuple.hpp>
#include <boost/hana/type.hpp>

#include <cstddef>
#include <type_traits>

#include "support/properties.hpp"

namespace {
namespace hana = boost::hana;
namespace p = cxform_test::props;
using cxform::degrees;
using cxform::vec;

// Angles in degrees: exact cases (0, 90), generic ones, negative and beyond a turn.
constexpr double angles[] = {0.0, 30.0, 45.0, 90.0, 123.25, -200.0, 1000.0};

template <class T, std::size_t N>
struct suite;

template <class T>
struct suite<T, 2> {
    static constexpr vec<T, 2> n = cxform::normalize(vec<T, 2>{T(3), T(-4)});

    static constexpr bool rotations() {
        for (double a : angles) {
            const auto r = cxform::rotation(degrees(T(a)));
            if (!p::orthogonal(r) || !p::determinant_is(r, T(1), 4)) return false;
            if (!p::product_is_identity(r, cxform::rotation(degrees(T(-a))), 8)) return false;
            if (!cxform::is_rotation(r) || cxform::flips_handedness(r)) return false;
        }
        return true;
    }
    static constexpr bool scales() {
        for (T k : {T(0.5), T(2), T(-3), T(0.125)}) {
            const auto s = cxform::scale(n, k);
            if (!p::determinant_is(s, k, 8)) return false;                    // det S(n̂, k) = k
            if (!p::maps(n, s, k * n, 4)) return false;                        // n ↦ k n
            if (!p::product_is_identity(s, cxform::scale(n, T(1) / k), 16)) return false;
            if (!p::inverse_round_trips(s, 32)) return false;
            const auto c = cxform::scale(k, T(2) * k);                         // cardinal
            if (!p::determinant_is(c, T(2) * k * k, 1) || !p::inverse_round_trips(c, 1)) return false;
        }
        return true;
    }
    static constexpr bool projections() {
        const auto pr = cxform::projection(n);
        return p::idempotent(pr, 8) && p::determinant_is(pr, T(0), 4) &&
               p::maps(n, pr, vec<T, 2>{T(0), T(0)}, 4) && p::idempotent(cxform::projection_x<T>(), 0);
    }
    static constexpr bool reflections() {
        const auto f = cxform::reflection(n);
        return p::involutive(f, 8) && p::orthogonal(f) && p::determinant_is(f, T(-1), 4) &&
               cxform::flips_handedness(f) && p::maps(n, f, -n, 4) &&
               p::involutive(cxform::reflection_x<T>(), 0);
    }
    static constexpr bool shears() {
        const auto h = cxform::shear_x(T(0.75));
        return p::determinant_is(h, T(1), 0) && p::inverse_round_trips(h, 0) &&
               p::product_is_identity(h, cxform::shear_x(T(-0.75)), 0);
    }
};

template <class T>
struct suite<T, 3> {
    static constexpr vec<T, 3> n = cxform::normalize(vec<T, 3>{T(1), T(-2), T(2)});

    static constexpr bool rotations() {
        for (double a : angles) {
            const auto th = degrees(T(a)), minus = degrees(T(-a));
            const auto rx = cxform::rotation_x(th);
            const auto ry = cxform::rotation_y(th);
            const auto rz = cxform::rotation_z(th);
            const auto rn = cxform::rotation(n, th);
            if (!p::orthogonal(rx) || !p::orthogonal(ry) || !p::orthogonal(rz) || !p::orthogonal(rn))
                return false;
            if (!p::determinant_is(rz, T(1), 4) || !p::determinant_is(rn, T(1), 8)) return false;
            if (!p::product_is_identity(rz, cxform::rotation_z(minus), 8) ||
                !p::product_is_identity(rn, cxform::rotation(n, minus), 16))
                return false;
            if (!p::maps(n, rn, n, 8)) return false;                           // the axis is fixed
            if (!p::near(rn * cxform::transpose(rn), cxform::identity<T, 3>(), p::eps<T>(16))) return false;
        }
        return true;
    }
    static constexpr bool scales() {
        for (T k : {T(0.5), T(2), T(-3), T(0.125)}) {
            const auto s = cxform::scale(n, k);
            if (!p::determinant_is(s, k, 16)) return false;
            if (!p::maps(n, s, k * n, 8)) return false;
            if (!p::product_is_identity(s, cxform::scale(n, T(1) / k), 16)) return false;
            if (!p::inverse_round_trips(s, 32)) return false;
            const auto c = cxform::scale(k, T(2) * k, T(4));
            if (!p::determinant_is(c, T(8) * k * k, 1) || !p::inverse_round_trips(c, 1)) return false;
        }
        return true;
    }
    static constexpr bool projections() {
        const auto pr = cxform::projection(n);
        return p::idempotent(pr, 8) && p::determinant_is(pr, T(0), 8) &&
               p::maps(n, pr, vec<T, 3>{T(0), T(0), T(0)}, 8) &&
               p::idempotent(cxform::projection_xy<T>(), 0) && p::idempotent(cxform::projection_yz<T>(), 0);
    }
    static constexpr bool reflections() {
        const auto f = cxform::reflection(n);
        return p::involutive(f, 8) && p::orthogonal(f) && p::determinant_is(f, T(-1), 8) &&
               cxform::flips_handedness(f) && p::maps(n, f, -n, 8) &&
               p::involutive(cxform::reflection_xz<T>(), 0);
    }
    static constexpr bool shears() {
        const auto h = cxform::shear_xz(T(0.75), T(-0.5));
        return p::determinant_is(h, T(1), 0) && p::inverse_round_trips(h, 0) &&
               p::product_is_identity(h, cxform::shear_xz(T(-0.75), T(0.5)), 0);
    }
};

#if CXFORM_LONG_DOUBLE_MATH
constexpr auto types = hana::tuple_t<float, double, long double>;
constexpr std::size_t type_count = 3;
#else
constexpr auto types = hana::tuple_t<float, double>;
constexpr std::size_t type_count = 2;
#endif
constexpr auto dimensions = hana::tuple_c<std::size_t, 2, 3>;
constexpr auto cases = hana::cartesian_product(hana::make_tuple(types, dimensions));
static_assert(hana::length(cases) == hana::size_c<type_count * 2>);

// Each static_assert names the suite; the diagnostic's instantiation context names T and N.
constexpr bool all_suites = [] {
    hana::for_each(cases, [](auto c) {
        using T = typename std::remove_cvref_t<decltype(hana::at_c<0>(c))>::type;
        constexpr std::size_t N = std::remove_cvref_t<decltype(hana::at_c<1>(c))>::value;
        static_assert(suite<T, N>::rotations(), "rotation properties");
        static_assert(suite<T, N>::scales(), "scale properties");
        static_assert(suite<T, N>::projections(), "projection properties");
        static_assert(suite<T, N>::reflections(), "reflection properties");
        static_assert(suite<T, N>::shears(), "shear properties");
    });
    return true;
}();
static_assert(all_suites);
}  // namespace
