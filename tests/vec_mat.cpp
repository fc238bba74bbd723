// Runtime tests for <cxform/vec.hpp>, <cxform/mat.hpp> and <cxform/approx.hpp>: the same
// properties as the static suites, on inputs the compiler cannot fold.
#include "catch.hpp"
#include "runtime_input.hpp"

#include <cxform/approx.hpp>
#include <cxform/mat.hpp>
#include <cxform/vec.hpp>

#include <random>

using namespace cxform;
using cxform_test::opaque;

namespace {
template <std::size_t R, std::size_t C>
mat<double, R, C> random_mat(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> d(-10.0, 10.0);
    mat<double, R, C> m{};
    for (auto& row : m.rows)
        for (auto& e : row) e = d(rng);
    return m;
}
template <std::size_t N>
vec<double, N> random_vec(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> d(-10.0, 10.0);
    vec<double, N> v{};
    for (auto& e : v) e = d(rng);
    return v;
}
}  // namespace

TEST_CASE("vector arithmetic at run time", "[vec]") {
    const vec3d a{opaque(1.0), opaque(2.0), opaque(3.0)};
    const vec3d b{opaque(-4.0), opaque(0.5), opaque(2.0)};
    CHECK(a + b == vec3d{-3.0, 2.5, 5.0});
    CHECK(a - b == vec3d{5.0, 1.5, 1.0});
    CHECK(dot(a, b) == 3.0);
    CHECK(cross(a, b) == vec3d{2.0 * 2.0 - 3.0 * 0.5, 3.0 * -4.0 - 1.0 * 2.0, 1.0 * 0.5 - 2.0 * -4.0});
    CHECK(length(vec3d{opaque(2.0), opaque(3.0), opaque(6.0)}) == 7.0);
    CHECK_FALSE(try_normalize(vec3d{opaque(0.0), 0.0, 0.0}).has_value());
    const auto n = try_normalize(vec2d{opaque(3.0), opaque(4.0)});
    REQUIRE(n.has_value());
    CHECK(*n == vec2d{0.6, 0.8});
}

TEST_CASE("row-vector products and identities on random inputs", "[mat]") {
    auto rng = cxform_test::make_rng();
    for (int trial = 0; trial < 1000; ++trial) {
        const auto m = random_mat<3, 3>(rng);
        const auto a = random_mat<3, 3>(rng);
        const auto v = random_vec<3>(rng);
        // v * M == Mᵀ * v holds bit for bit: both sum the same products in the same order.
        CHECK(v * m == transpose(m) * v);
        // Associativity holds up to rounding only.
        CHECK(within_abs(v * (a * m), (v * a) * m, 1e-10));
        CHECK(within_abs(determinant(a * m), determinant(a) * determinant(m),
                         1e-9 * (1.0 + std::abs(determinant(a) * determinant(m)))));
        CHECK(determinant(transpose(m)) == Catch::Approx(determinant(m)).epsilon(1e-12).margin(1e-9));
        if (const auto inv = try_inverse(m); inv && std::abs(determinant(m)) > 1e-3) {
            CHECK(within_abs(*inv * m, identity<double, 3>(), 1e-8));
        }
        const auto m4 = random_mat<4, 4>(rng);
        if (std::abs(determinant(m4)) > 1e-3) {
            CHECK(within_abs(inverse(m4) * m4, identity<double, 4>(), 1e-8));
        }
    }
}

TEST_CASE("singular matrices have no inverse", "[mat]") {
    const double k = opaque(2.0);
    CHECK_FALSE(try_inverse(mat3d{{{1, 2, 3}, {k, 2 * k, 3 * k}, {0, 0, 1}}}).has_value());
    CHECK_FALSE(try_inverse(mat2d{{{opaque(std::numeric_limits<double>::quiet_NaN()), 0}, {0, 1}}})
                    .has_value());
}

TEST_CASE("ulp distance", "[approx]") {
    const double one = opaque(1.0);
    CHECK(ulp_distance(one, std::nextafter(one, 2.0)) == 1);
    CHECK(ulp_distance(-0.0, opaque(0.0)) == 0);
    CHECK(ulp_distance(opaque(1.0f), std::nextafter(1.0f, 0.0f)) == 1);
    const long double l = opaque(1.0L);
    CHECK(ulp_distance(l, std::nextafter(std::nextafter(l, 2.0L), 2.0L)) == 2);
}

TEST_CASE("extreme inputs: normalize, try_inverse, ulp_distance", "[vec][mat][approx]") {
    const double big = opaque(1e200), tiny = opaque(0x3p-1050);
    CHECK(normalize(vec3d{big, 0.0, 0.0}) == vec3d{1.0, 0.0, 0.0});
    CHECK(length(vec3d{opaque(0x3p600), opaque(0x4p600), 0.0}) == 0x5p600);
    CHECK(within_ulps(normalize(vec2d{tiny, opaque(0x4p-1050)}), vec2d{0.6, 0.8}, 1));
    const auto inv = try_inverse(mat2d{{{opaque(0x1p700), 0.0}, {0.0, opaque(0x1p700)}}});
    REQUIRE(inv.has_value());
    CHECK(*inv == mat2d{{{0x1p-700, 0.0}, {0.0, 0x1p-700}}});
    CHECK_FALSE(try_inverse(mat2d{{{opaque(1e-310), 0.0}, {0.0, opaque(1e-10)}}}).has_value());
    // Opposite signs far apart: no signed overflow (UBSan would stop this test).
    CHECK(ulp_distance(opaque(2.0), opaque(-2.0)) == 2 * ulp_distance(0.0, 2.0));
    CHECK(within_abs(opaque(std::numeric_limits<double>::infinity()),
                     std::numeric_limits<double>::infinity(), 0.0));
}

TEMPLATE_TEST_CASE("unit_vec, zero_mat, column, outer and trace on run-time values", "[vec_mat]",
                   float, double) {
    using T = TestType;
    auto rng = cxform_test::make_rng(1616);
    std::uniform_real_distribution<T> x(T(-8), T(8));
    for (int trial = 0; trial < 500; ++trial) {
        const vec<T, 3> a{opaque(x(rng)), opaque(x(rng)), opaque(x(rng))};
        const vec<T, 4> b{opaque(x(rng)), opaque(x(rng)), opaque(x(rng)), opaque(x(rng))};
        const std::size_t i = opaque(std::size_t(trial % 3));
        // e_i picks component i, exactly.
        CHECK(dot(a, unit_vec<T, 3>(i)) == a[i]);
        CHECK(unit_vec<T, 3>(i) * outer(a, b) == a[i] * b);  // row i of aᵀ b
        // Element (i, j) of the outer product is a_i b_j, exactly; its columns are b_j a.
        const mat<T, 3, 4> o = outer(a, b);
        for (std::size_t r = 0; r < 3; ++r)
            for (std::size_t c = 0; c < 4; ++c) CHECK(o[r][c] == a[r] * b[c]);
        CHECK(column(o, 2) == a * b[2]);
        CHECK(column(o, 0) == transpose(o)[0]);
        // zero_mat is the additive identity; trace is the sum of the diagonal, left to right.
        CHECK(o + zero_mat<T, 3, 4>() == o);
        const mat<T, 3, 3> sq = outer(a, a);
        CHECK(trace(sq) == sq[0][0] + sq[1][1] + sq[2][2]);  // additions only: nothing to contract
        CHECK(sq[1][1] == a[1] * a[1]);
        CHECK(trace(sq + zero_mat<T, 3, 3>()) == trace(sq));
    }
}
