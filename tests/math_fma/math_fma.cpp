// Where double's fused multiply-add is an instruction, cxform forms the exact error of a product
// with it at run time (CXFORM_DETAIL_FAST_FMA, math/detail/fp.hpp) and with Dekker's splits in
// constant evaluation. Both are exact, so every intermediate value must be the same: two_prod,
// the inverse functions' table kernel and sqrt(1 - x^2) in double-double, the double-double
// quotient, and the functions built on them (tan, asin, acos, atan, atan2), computed at run time
// on inputs the compiler cannot fold, against tables of the same calls built at compile time,
// bit for bit (hi and lo). Built with -mfma on x86-64 (CMakeLists.txt); exit 77 (skipped) where
// the CPU has no FMA.
#include <cxform/math.hpp>

#include <array>
#include <bit>
#include <cstdint>
#include <cstdio>

#include "runtime_input.hpp"

static_assert(CXFORM_DETAIL_FAST_FMA == 1, "math_fma must be built where FMA is an instruction");

namespace {

using cxform::detail::dd;

constexpr std::size_t n = 384;

// Deterministic inputs: a 64-bit LCG's top bits as mantissas, exponents spread over each
// kernel's range.
constexpr std::uint64_t lcg(std::uint64_t i) {
    std::uint64_t s = 0x9e3779b97f4a7c15ull * (i + 1);
    s ^= s >> 29;
    s *= 0xbf58476d1ce4e5b9ull;
    return s ^ (s >> 32);
}
// A double in [1, 2) times 2^e.
constexpr double value(std::uint64_t i, int e) {
    const double m = std::bit_cast<double>((lcg(i) >> 12) | 0x3ff0000000000000ull);
    return cxform::detail::scale_by_pow2(m, e);
}

struct sample {
    dd<double> prod, kernel, root, quotient;
    double tan, asin, acos, atan, atan2;
};

constexpr sample compute(double a, double b, double u, double v) {
    // n <= d for the kernel; u in (-1, 1) for asin, acos and the root.
    const double lo = a < b ? a : b, hi = a < b ? b : a;
    const double au = u < 0.0 ? -u : u;
    return {cxform::detail::two_prod(a, b),
            cxform::detail::atan_table_kernel({lo, 0.0}, {hi, 0.0}),
            cxform::detail::sqrt_one_minus_square(au),
            cxform::detail::dd_div(dd<double>{a, 0.0}, dd<double>{b, 0.0}),
            cxform::tan(v), cxform::asin(u), cxform::acos(u), cxform::atan(v), cxform::atan2(a, v)};
}

constexpr double arg_a(std::size_t i) { return value(4 * i, static_cast<int>(i % 200) - 100); }
constexpr double arg_b(std::size_t i) { return value(4 * i + 1, static_cast<int>(i % 190) - 95); }
constexpr double arg_u(std::size_t i) {
    const double x = value(4 * i + 2, -1 - static_cast<int>(i % 30));  // [2^-30, 1)
    return i % 2 ? -x : x;
}
constexpr double arg_v(std::size_t i) {
    const double x = value(4 * i + 3, static_cast<int>(i % 24) - 12);
    return i % 3 ? -x : x;
}

constexpr std::array<sample, n> table = [] {
    std::array<sample, n> t{};
    for (std::size_t i = 0; i < n; ++i) t[i] = compute(arg_a(i), arg_b(i), arg_u(i), arg_v(i));
    return t;
}();

bool same(double x, double y) { return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y); }
bool same(dd<double> x, dd<double> y) { return same(x.hi, y.hi) && same(x.lo, y.lo); }

}  // namespace

int main() {
#if defined(__x86_64__)
    if (!__builtin_cpu_supports("fma")) {
        std::puts("math_fma: this CPU has no FMA; skipped");
        return 77;
    }
#endif
    using cxform_test::opaque;
    int bad = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const sample r = compute(opaque(arg_a(i)), opaque(arg_b(i)), opaque(arg_u(i)), opaque(arg_v(i)));
        const sample& c = table[i];
        const bool ok = same(r.prod, c.prod) && same(r.kernel, c.kernel) && same(r.root, c.root) &&
                        same(r.quotient, c.quotient) && same(r.tan, c.tan) && same(r.asin, c.asin) &&
                        same(r.acos, c.acos) && same(r.atan, c.atan) && same(r.atan2, c.atan2);
        if (!ok && ++bad <= 10)
            std::printf("input %zu (a = %a, b = %a, u = %a, v = %a): run-time values differ\n", i,
                        arg_a(i), arg_b(i), arg_u(i), arg_v(i));
    }
    std::printf("math_fma: %d of %zu samples differ (two_prod, atan_table_kernel, "
                "sqrt_one_minus_square, dd_div, tan, asin, acos, atan, atan2)\n", bad, n);
    return bad == 0 ? 0 : 1;
}
