// Compile-time tables of cxform's math against the same values recomputed at run time, bit for
// bit. Built several times (tests/determinism/CMakeLists.txt): -O0, -O2, and
// -O2 -march=haswell -ffp-contract=fast (FMA contraction allowed everywhere it is not blocked).
// Exit status 0 when every bit matches; otherwise the mismatches are printed.
#include <cxform/angle.hpp>
#include <cxform/math.hpp>

#include <array>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "digest.hpp"

namespace {

template <class T>
T opaque(T x) {
    volatile T v = x;
    return v;
}

constexpr int n = 512;

// Inputs spread over the ranges that exercise every path: kernels, Cody–Waite, Payne–Hanek,
// inverse functions' table entries, sqrt's binades.
template <class T>
constexpr T input(int i) {
    const T t = T(i) / T(n);  // [0, 1)
    switch (i % 4) {
        case 0: return (t - T(0.5)) * T(14);                       // [-7, 7]
        case 1: return (t - T(0.5)) * T(2e5);                      // Cody–Waite range
        case 2: return cxform::ldexp(T(1) + t, (i % 97) * (sizeof(T) == 4 ? 1 : 9) - 40);  // Payne–Hanek
        default: return T(2) * t - T(1);                           // [-1, 1]
    }
}

template <class T>
struct row {
    T sin, cos, tan, sqrt, asin, acos, atan, atan2, sc_sin, sc_cos, deg_sin, deg_cos;
};

template <class T>
constexpr row<T> compute(T x) {
    const T u = x / (T(1) + cxform::abs(x));  // in (-1, 1)
    const auto sc = cxform::sincos(x);
    const auto dg = cxform::sincos(cxform::degrees(x));
    return {cxform::sin(x),  cxform::cos(x),   cxform::tan(x),      cxform::sqrt(cxform::abs(x)),
            cxform::asin(u), cxform::acos(u),  cxform::atan(x),     cxform::atan2(u, x),
            sc.sin,          sc.cos,           dg.sin,              dg.cos};
}

template <class T>
constexpr std::array<row<T>, n> table() {
    std::array<row<T>, n> t{};
    for (int i = 0; i < n; ++i) t[static_cast<std::size_t>(i)] = compute(input<T>(i));
    return t;
}

template <class T>
int compare(const char* type, const std::array<row<T>, n>& ct) {
    int bad = 0;
    constexpr std::size_t bytes = sizeof(T) > 8 ? 10 : sizeof(T);  // x87: 80 value bits
    const char* names[] = {"sin", "cos", "tan", "sqrt", "asin", "acos", "atan", "atan2",
                           "sincos.sin", "sincos.cos", "sin(deg)", "cos(deg)"};
    for (int i = 0; i < n; ++i) {
        const row<T> rt = compute(opaque(input<T>(i)));
        const row<T>& c = ct[static_cast<std::size_t>(i)];
        const T* a = &rt.sin;
        const T* b = &c.sin;
        for (int k = 0; k < 12; ++k) {
            const bool both_nan = a[k] != a[k] && b[k] != b[k];
            if (!both_nan && std::memcmp(&a[k], &b[k], bytes) != 0) {
                if (bad++ < 20)
                    std::printf("%s %s(%a): run time %La, compile time %La\n", type, names[k],
                                static_cast<double>(input<T>(i)), static_cast<long double>(a[k]),
                                static_cast<long double>(b[k]));
            }
        }
    }
    return bad;
}

constexpr auto float_table = table<float>();
constexpr auto double_table = table<double>();
#if CXFORM_LONG_DOUBLE_MATH
constexpr auto long_double_table = table<long double>();
#endif

// The digest of the float and double tables (NaNs canonical): equal digests from
// different compilers and targets mean identical values there too (tools/flag-matrix.sh).
template <class T, class U>
void add(cxform_test::digest& d, const std::array<row<T>, n>& t) {
    for (const row<T>& r : t)
        for (const T* v = &r.sin; v != &r.sin + 12; ++v)
            d.add(*v != *v ? U(0) : std::bit_cast<U>(*v), sizeof(U));
}

}  // namespace

int main() {
    cxform_test::digest d;
    add<float, std::uint32_t>(d, float_table);
    add<double, std::uint64_t>(d, double_table);
    std::printf("digest of the compile-time float and double tables: %016llx\n",
                static_cast<unsigned long long>(d.h));
    int bad = compare("float", float_table) + compare("double", double_table);
#if CXFORM_LONG_DOUBLE_MATH
    bad += compare("long double", long_double_table);
#else
    std::printf("long double skipped: CXFORM_LONG_DOUBLE_MATH is 0\n");
#endif
    std::printf("%d mismatches in %d x 12 x 3 values (%s)\n", bad, n, CXFORM_DETERMINISM_FLAGS);
    return bad == 0 ? 0 : 1;
}
