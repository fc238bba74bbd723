// Runtime accuracy test against MPFR (the oracle): random samples over every range, each result
// within 1 ulp of the correctly rounded value (sqrt: exactly it). Prints max/mean per row.
#include <cxform/math.hpp>

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <type_traits>
#include <cstdio>
#include <random>

#include "../../tools/mpfr_reference/mpfr_oracle.hpp"

using cxform_mpfr::fn;

namespace {

template <class T>
T call(fn f, T x, T y) {
    volatile T vx = x, vy = y;  // run time, whatever the optimiser knows
    switch (f) {
        case fn::sin: return cxform::sin(T(vx));
        case fn::cos: return cxform::cos(T(vx));
        case fn::tan: return cxform::tan(T(vx));
        case fn::asin: return cxform::asin(T(vx));
        case fn::acos: return cxform::acos(T(vx));
        case fn::atan: return cxform::atan(T(vx));
        case fn::atan2: return cxform::atan2(T(vy), T(vx));
        case fn::sqrt: return cxform::sqrt(T(vx));
    }
    return x;
}

int failures = 0;

template <class T>
bool same_bits(T a, T b) {
    return std::memcmp(&a, &b, sizeof(T) > 8 ? 10 : sizeof(T)) == 0 || (std::isnan(a) && std::isnan(b));
}

// Each listed float correction (math/detail/float_rounding.hpp) is MPFR's correctly rounded value,
// and the function returns it at run time (static_tests/math_special.cpp: in constant expressions).
template <std::size_t N>
void check_corrections(fn f, const std::array<cxform::detail::float_correction, N>& list) {
    for (const auto& c : list) {
        const float x = std::bit_cast<float>(c.x), want = std::bit_cast<float>(c.result);
        const float cr = cxform_mpfr::correctly_rounded(f, x, 1.0f);
        const float got = call(f, x, 1.0f);
        if (!same_bits(cr, want) || !same_bits(got, want)) {
            ++failures;
            std::printf("FAIL float %s(%a): listed %a, MPFR %a, run time %a\n", name(f).data(), double(x),
                        double(want), double(cr), double(got));
        }
    }
    std::printf("float %s: %zu listed corrections checked against MPFR\n", name(f).data(), N);
}

template <class T>
void check(const char* tname, fn f, double lo, double hi, bool log_scale, int n, std::mt19937_64& g) {
    std::uniform_real_distribution<double> d(lo, hi);
    double mx = 0, sum = 0;
    // sqrt and the unary float functions are correctly rounded (float: every input checked by
    // bench/math/exhaustive_float.sh); the rest within 1 ulp.
    const bool exact = f == fn::sqrt || (std::is_same_v<T, float> && f != fn::atan2);
    const double tol = exact ? 0.5 : 1.0;
    for (int i = 0; i < n; ++i) {
        T x = log_scale ? static_cast<T>(std::exp2(d(g))) : static_cast<T>(d(g));
        T y = log_scale ? static_cast<T>(std::exp2(d(g))) : static_cast<T>(d(g));
        if (log_scale && (g() & 1)) x = -x;
        if (log_scale && (g() & 1)) y = -y;
        if (f == fn::sqrt) x = std::fabs(x);
        if (!std::isfinite(x) || !std::isfinite(y)) continue;
        const double e = cxform_mpfr::ulp_error(f, call(f, x, y), x, y);
        if (e > mx) mx = e;
        sum += e;
        const T got = call(f, x, y);
        const bool wrong = exact ? !same_bits(got, cxform_mpfr::correctly_rounded(f, x, y)) : e > tol;
        if (wrong) {
            if (failures++ < 20)
                std::printf("FAIL %s %s(%La, %La): %.3f ulp\n", tname, name(f).data(),
                            static_cast<long double>(x), static_cast<long double>(y), e);
        }
    }
    std::printf("%-11s %-6s [%g, %g]%s: max %.3f mean %.4f ulp\n", tname, name(f).data(), lo, hi,
                log_scale ? " (2^U)" : "", mx, sum / n);
}

template <class T>
void suite(const char* tname, int n) {
    std::mt19937_64 g(99);
    const double emax = std::numeric_limits<T>::max_exponent - 2;
    for (fn f : {fn::sin, fn::cos, fn::tan}) {
        check<T>(tname, f, -4, 4, false, n, g);
        check<T>(tname, f, -1e5, 1e5, false, n, g);
        check<T>(tname, f, -60, std::min(emax, 1020.0), true, n, g);
    }
    for (fn f : {fn::asin, fn::acos}) check<T>(tname, f, -1, 1, false, n, g);
    for (fn f : {fn::atan, fn::atan2}) {
        check<T>(tname, f, -3, 3, false, n, g);
        check<T>(tname, f, -std::min(emax, 1020.0), std::min(emax, 1020.0), true, n, g);
    }
    check<T>(tname, fn::sqrt, -std::min(emax, 1020.0), std::min(emax, 1020.0), true, n, g);
}

}  // namespace

int main(int argc, char** argv) {
    const int n = argc > 1 ? std::atoi(argv[1]) : 2000;
    check_corrections(fn::sin, cxform::detail::sin_float_corrections);
    check_corrections(fn::cos, cxform::detail::cos_float_corrections);
    check_corrections(fn::tan, cxform::detail::tan_float_corrections);
    check_corrections(fn::asin, cxform::detail::asin_float_corrections);
    check_corrections(fn::acos, cxform::detail::acos_float_corrections);
    check_corrections(fn::atan, cxform::detail::atan_float_corrections);
    suite<float>("float", n);
    suite<double>("double", n);
    suite<long double>("long double", n);
    std::printf("%d failures\n", failures);
    return failures == 0 ? 0 : 1;
}
