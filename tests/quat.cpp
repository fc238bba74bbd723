// Runtime tests for <cxform/quat.hpp> on inputs the compiler cannot fold (runtime_input.hpp):
// q and −q give the same matrix bit for bit, conversions and round trips within their stated
// bounds against long-double references, slerp's endpoints exact and |slerp| = 1 within bound,
// and the compile-time bits equal the run-time ones. The measured worst cases are printed
// ("measured: ..."; docs/orientation.md quotes them).
#include "catch.hpp"
#include "runtime_input.hpp"
#include "transform_testing.hpp"

#include <cxform/approx.hpp>
#include <cxform/classify.hpp>
#include <cxform/quat.hpp>
#include <cxform/rotation.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

using namespace cxform;
using cxform_test::opaque;

namespace {
template <class T>
quat<T> random_quat(std::mt19937_64& rng) {
    const auto v = cxform_test::random_unit<T, 4>(rng);
    return {v[0], v[1], v[2], v[3]};
}
template <class T>
long double eps_of() {
    return static_cast<long double>(std::numeric_limits<T>::epsilon());
}
// The book's eq. 8.20 in long double from the same (rounded) components, normalised by |q|².
template <class T>
mat<long double, 3, 3> reference_matrix(const quat<T>& q) {
    const long double w = q.w, x = q.x, y = q.y, z = q.z, n = w * w + x * x + y * y + z * z;
    return {{{1 - 2 * (y * y + z * z) / n, 2 * (x * y + w * z) / n, 2 * (x * z - w * y) / n},
             {2 * (x * y - w * z) / n, 1 - 2 * (x * x + z * z) / n, 2 * (y * z + w * x) / n},
             {2 * (x * z + w * y) / n, 2 * (y * z - w * x) / n, 1 - 2 * (x * x + y * y) / n}}};
}
template <class T>
long double qdist(const quat<T>& a, const quat<long double>& b) {  // up to sign, in ε of T
    long double dp = 0, dm = 0;
    const long double av[4] = {a.w, a.x, a.y, a.z}, bv[4] = {b.w, b.x, b.y, b.z};
    for (int i = 0; i < 4; ++i) {
        dp = std::fmax(dp, std::fabs(av[i] - bv[i]));
        dm = std::fmax(dm, std::fabs(av[i] + bv[i]));
    }
    return std::fmin(dp, dm) / eps_of<T>();
}
template <class T>
bool same_bits(const quat<T>& a, const quat<T>& b) {
    return ulp_distance(a.w, b.w) == 0 && ulp_distance(a.x, b.x) == 0 && ulp_distance(a.y, b.y) == 0 &&
           ulp_distance(a.z, b.z) == 0;
}

template <class T>
void conversions(int trials) {
    auto rng = cxform_test::make_rng(21);
    long double worst_m = 0, worst_q = 0, worst_back = 0, worst_rot = 0, worst_prod = 0;
    for (int i = 0; i < trials; ++i) {
        const quat<T> q = random_quat<T>(rng), p = random_quat<T>(rng);
        const auto m = to_matrix(q);
        REQUIRE(to_matrix(-q) == m);  // q and −q: the same matrix, bit for bit
        REQUIRE(is_rotation(m));
        const long double em = cxform_test::max_error_eps(m, reference_matrix(q));
        worst_m = std::fmax(worst_m, em);
        REQUIRE(em <= 3);
        const auto back = to_quat(m);
        REQUIRE(back.w >= T(0));
        const long double eq = qdist(back, quat<long double>{q.w, q.x, q.y, q.z});
        worst_q = std::fmax(worst_q, eq);
        REQUIRE(eq <= 4);
        const long double eb = cxform_test::max_error_eps(to_matrix(back), reference_matrix(q));
        worst_back = std::fmax(worst_back, eb);
        REQUIRE(eb <= 8);
        // Rotating a vector: the sandwich product and the matrix agree.
        const vec<T, 3> v{opaque(T(0.25)), opaque(T(-1.5)), opaque(T(0.75))};
        const auto rv = rotate(v, q), mv = v * m;
        for (std::size_t k = 0; k < 3; ++k)
            worst_rot = std::fmax(worst_rot, std::fabs(static_cast<long double>(rv[k] - mv[k])) / eps_of<T>() / 1.75L);
        REQUIRE(within_abs(rv, mv, static_cast<T>(12 * std::numeric_limits<T>::epsilon())));
        // The product composes like the matrices, in the opposite order.
        const long double ep = cxform_test::max_error_eps(to_matrix(normalize(p * q)), [&] {
            const auto a = to_matrix(q) * to_matrix(p);
            mat<long double, 3, 3> r{};
            for (std::size_t r0 = 0; r0 < 3; ++r0)
                for (std::size_t c = 0; c < 3; ++c) r[r0][c] = a[r0][c];
            return r;
        }());
        worst_prod = std::fmax(worst_prod, ep);
        REQUIRE(ep <= 16);
        REQUIRE(same_rotation(then(q, p), p * q));
    }
    std::printf("measured: %s to_matrix %.2Lf eps, to_quat(to_matrix(q)) %.2Lf eps, to_matrix(to_quat(m)) %.2Lf eps, "
                "rotate vs v*M %.2Lf eps|v|, to_matrix(p*q) vs M(q)M(p) %.2Lf eps (%d trials)\n",
                sizeof(T) == 4 ? "float" : "double", worst_m, worst_q, worst_back, worst_rot, worst_prod, trials);
}

// Reference slerp in long double with the std functions, ω from the same atan2 identity.
template <class T>
quat<long double> reference_slerp(const quat<T>& a, quat<T> b, long double t) {
    if (dot(a, b) < T(0)) b = -b;
    const long double A[4] = {a.w, a.x, a.y, a.z}, B[4] = {b.w, b.x, b.y, b.z};
    long double d2 = 0, s2 = 0;
    for (int i = 0; i < 4; ++i) {
        d2 += (B[i] - A[i]) * (B[i] - A[i]);
        s2 += (B[i] + A[i]) * (B[i] + A[i]);
    }
    const long double om = 2 * std::atan2(std::sqrt(d2), std::sqrt(s2));
    const long double k0 = std::sin((1 - t) * om) / std::sin(om), k1 = std::sin(t * om) / std::sin(om);
    return {k0 * A[0] + k1 * B[0], k0 * A[1] + k1 * B[1], k0 * A[2] + k1 * B[2], k0 * A[3] + k1 * B[3]};
}

template <class T>
void slerp_properties(int trials) {
    auto rng = cxform_test::make_rng(22);
    std::uniform_real_distribution<double> td(0.0, 1.0);
    std::uniform_real_distribution<double> small(-20, -1);
    long double worst_norm = 0, worst_ref = 0;
    for (int i = 0; i < trials; ++i) {
        const quat<T> a = random_quat<T>(rng);
        quat<T> b;
        switch (i % 4) {
            case 0: b = random_quat<T>(rng); break;
            case 1: {  // close to a: ω down to 1e-20 radians
                const auto n = cxform_test::random_unit<T, 3>(rng);
                b = normalize(a * to_quat(n, radians(static_cast<T>(std::pow(10.0, small(rng))))));
                break;
            }
            case 2: {  // close to −a: the same rotation, shorter arc through the sign flip
                const auto n = cxform_test::random_unit<T, 3>(rng);
                b = -normalize(a * to_quat(n, radians(static_cast<T>(std::pow(10.0, small(rng))))));
                break;
            }
            default: {  // a·b close to 0: rotations 180° apart
                const auto n = cxform_test::random_unit<T, 3>(rng);
                b = normalize(a * to_quat(n, radians(static_cast<T>(std::numbers::pi - std::pow(10.0, small(rng))))));
            }
        }
        const T t = opaque(static_cast<T>(td(rng)));
        REQUIRE(same_bits(slerp(a, b, opaque(T(0))), a));
        const auto e1 = slerp(a, b, opaque(T(1)));
        REQUIRE((same_bits(e1, b) || same_bits(e1, -b)));
        const auto s = slerp(a, b, t);
        const long double nrm = std::fabs(std::sqrt(static_cast<long double>(s.w) * s.w + static_cast<long double>(s.x) * s.x +
                                                    static_cast<long double>(s.y) * s.y + static_cast<long double>(s.z) * s.z) -
                                          1) / eps_of<T>();
        worst_norm = std::fmax(worst_norm, nrm);
        REQUIRE(nrm <= 4);
        const long double er = qdist(s, reference_slerp(a, b, t));
        worst_ref = std::fmax(worst_ref, er);
        REQUIRE(er <= 4);
        const auto nl = nlerp(a, b, t);
        REQUIRE(is_unit(nl));
    }
    std::printf("measured: %s slerp ||q|-1| %.2Lf eps, vs long-double reference %.2Lf eps (%d trials, near 0, pi/2, pi)\n",
                sizeof(T) == 4 ? "float" : "double", worst_norm, worst_ref, trials);
}
}  // namespace

TEST_CASE("quat <-> matrix: q and -q the same matrix, round trips within bounds", "[quat]") {
    conversions<double>(20000);
    conversions<float>(20000);
}

TEST_CASE("slerp: exact endpoints, unit length, accurate near 0, pi/2 and pi", "[quat]") {
    slerp_properties<double>(20000);
    slerp_properties<float>(20000);
}

TEST_CASE("quarter turns: exact at run time, the same bits as at compile time", "[quat]") {
    using namespace cxform::literals;
    const vec3d z{opaque(0.0), opaque(0.0), opaque(1.0)};
    const auto q = to_quat(z, degrees(opaque(90.0)));
    CHECK(to_matrix(q) == mat3d{{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}});
    CHECK(to_quat(to_matrix(q)) == q);
    constexpr auto qc = to_quat(vec3d{0, 0, 1}, 90_deg);
    CHECK(same_bits(q, qc));
    constexpr auto n = normalize(vec3d{1, 2, 3});
    constexpr auto qa = to_quat(n, 40_deg), qb = to_quat(vec3d{0, 1, 0}, -75_deg);
    constexpr auto sc = slerp(qa, qb, 0.3);
    constexpr auto mc = to_matrix(qa * qb);
    const auto qa_r = to_quat(vec3d{opaque(n[0]), opaque(n[1]), opaque(n[2])}, degrees(opaque(40.0)));
    const auto qb_r = to_quat(vec3d{opaque(0.0), opaque(1.0), opaque(0.0)}, degrees(opaque(-75.0)));
    CHECK(same_bits(slerp(qa_r, qb_r, opaque(0.3)), sc));
    CHECK(to_matrix(qa_r * qb_r) == mc);
}

TEST_CASE("log, exp, pow round trips", "[quat]") {
    auto rng = cxform_test::make_rng(23);
    std::uniform_real_distribution<double> td(-2.0, 2.0);
    for (int i = 0; i < 5000; ++i) {
        const auto q = random_quat<double>(rng);
        // Bound from the error analysis, not from a sample: |v| = sqrt(x² + y² + z²) is within
        // 2 ε relative; θ = atan2(|v|, w) within 1 ulp plus w |v| · 2 ε <= ε from |v| (w |v| <= 1/2),
        // so |Δθ| <= (π/2 + 1) ε; exp's cos θ adds 1/2 ulp and sin θ · v/|v| another 3 ε of
        // rounding: every component within 6 ε. (4 held on libstdc++'s draws; libc++'s
        // distributions draw other inputs, one at 4.5 ε.)
        REQUIRE(qdist(exp(log(q)), quat<long double>{q.w, q.x, q.y, q.z}) <= 6);
        REQUIRE(qdist(pow(q, opaque(1.0)), quat<long double>{q.w, q.x, q.y, q.z}) <= 4);
        const double t = td(rng);
        REQUIRE(same_rotation(pow(q, t), exp(log(q) * t), 16 * std::numeric_limits<double>::epsilon()));
        REQUIRE(is_unit(pow(q, t)));
        REQUIRE(same_rotation(difference(q, pow(q, 0.5)) * q, pow(q, 0.5)));
    }
}

TEST_CASE("bad input: checked preconditions and try_ forms", "[quat]") {
    const quatd bad{opaque(1.0), opaque(1.0), opaque(0.0), opaque(0.0)};
    CHECK(cxform_test::violates_precondition([&] { (void)to_matrix(bad); }));
    CHECK(cxform_test::violates_precondition([&] { (void)slerp(bad, quat_identity<double>(), 0.5); }));
    CHECK(cxform_test::violates_precondition([&] { (void)to_quat(mat3d{{{opaque(2.0), 0, 0}, {0, 1, 0}, {0, 0, 1}}}); }));
    CHECK(cxform_test::violates_precondition([&] { (void)inverse(quatd{opaque(0.0), 0, 0, 0}); }));
    CHECK(!try_to_matrix(quatd{opaque(std::numeric_limits<double>::quiet_NaN()), 0, 0, 0}).has_value());
    CHECK(try_to_matrix(bad).has_value());
    CHECK(!try_to_quat(mat3d{{{opaque(1.0), 0, 0}, {0, 1, 0}, {0, 0, -1}}}).has_value());
    CHECK(!try_normalize(quatd{opaque(0.0), 0, 0, 0}).has_value());
}
