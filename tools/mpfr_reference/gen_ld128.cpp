// Offline generator of the IEEE binary128 long double reference data (AArch64, RISC-V Linux),
// computed on the host with MPFR at 113 bits (MPFR rounds correctly, with binary128's
// subnormal range) through GCC's _Float128 and mpfr_set/get_float128:
//   g++ -std=gnu++20 -O2 tools/mpfr_reference/gen_ld128.cpp -o /tmp/gen_ld128 -lmpfr -lgmp
//   /tmp/gen_ld128 table > static_tests/data/math_reference_ld128.inc   (static + runtime suite)
//   /tmp/gen_ld128 sweep 2000 > tests/math_ld128/sweep.txt              (runtime sweep, qemu)
// Sweep lines: `fn x y r d` (y is `-` but for atan2), r = f(x) (atan2(y, x); sind/cosd/tand in degrees, sint/cost/tant
// in turns) correctly rounded, d = (exact - r) / ulp(r) so that a test measures its error in
// fractions of an ulp: |(got - r)/ulp(r) - d|.
// GCC 12's C++ has __float128 but not yet the _Float128 keyword (same type and ABI).
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#  define _Float128 __float128
#endif
#define MPFR_WANT_FLOAT128 1
#include <mpfr.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace {

using q = __float128;
constexpr int P = 113;

std::string hex(q v) {
    std::uint64_t w[2];
    std::memcpy(w, &v, 16);  // little-endian x86-64: w[1] is sign, exponent, top 48 bits
    const bool neg = w[1] >> 63;
    const int be = static_cast<int>((w[1] >> 48) & 0x7fff);
    const std::uint64_t fh = w[1] & 0xffffffffffffu, fl = w[0];
    char buf[96];
    if (be == 0 && fh == 0 && fl == 0) return neg ? "-0.0L" : "0.0L";
    if (be == 0)
        std::snprintf(buf, sizeof buf, "%s0x0.%012llx%016llxp-16382L", neg ? "-" : "",
                      (unsigned long long)fh, (unsigned long long)fl);
    else
        std::snprintf(buf, sizeof buf, "%s0x1.%012llx%016llxp%+dL", neg ? "-" : "",
                      (unsigned long long)fh, (unsigned long long)fl, be - 16383);
    return buf;
}

enum class fn { sin, cos, tan, asin, acos, atan, atan2, sqrt, sind, cosd, tand, sint, cost, tant };
const char* names[] = {"sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sqrt",
                       "sind", "cosd", "tand", "sint", "cost", "tant"};

void eval(fn f, mpfr_t r, q x, q y) {
    mpfr_t a, b;
    mpfr_inits2(P, a, b, static_cast<mpfr_ptr>(nullptr));
    mpfr_set_float128(a, x, MPFR_RNDN);
    mpfr_set_float128(b, y, MPFR_RNDN);
    switch (f) {
        case fn::sin: mpfr_sin(r, a, MPFR_RNDN); break;
        case fn::cos: mpfr_cos(r, a, MPFR_RNDN); break;
        case fn::tan: mpfr_tan(r, a, MPFR_RNDN); break;
        case fn::asin: mpfr_asin(r, a, MPFR_RNDN); break;
        case fn::acos: mpfr_acos(r, a, MPFR_RNDN); break;
        case fn::atan: mpfr_atan(r, a, MPFR_RNDN); break;
        case fn::atan2: mpfr_atan2(r, b, a, MPFR_RNDN); break;
        case fn::sqrt: mpfr_sqrt(r, a, MPFR_RNDN); break;
        case fn::sind: mpfr_sinu(r, a, 360, MPFR_RNDN); break;
        case fn::cosd: mpfr_cosu(r, a, 360, MPFR_RNDN); break;
        case fn::tand: mpfr_tanu(r, a, 360, MPFR_RNDN); break;
        case fn::sint: mpfr_sinu(r, a, 1, MPFR_RNDN); break;
        case fn::cost: mpfr_cosu(r, a, 1, MPFR_RNDN); break;
        case fn::tant: mpfr_tanu(r, a, 1, MPFR_RNDN); break;
    }
    mpfr_clears(a, b, static_cast<mpfr_ptr>(nullptr));
}

struct result {
    q r;
    double d;
};

// Correctly rounded to binary128 (MPFR at 113 bits, binary128's exponent range, subnormalized),
// and the exact value's offset from it in ulps of r (from a 400-bit evaluation).
result reference(fn f, q x, q y) {
    const auto emin = mpfr_get_emin(), emax = mpfr_get_emax();
    mpfr_set_emin(-16381 - P + 1);
    mpfr_set_emax(16384);
    mpfr_t r;
    mpfr_init2(r, P);
    mpfr_clear_flags();
    eval(f, r, x, y);
    // eval rounded once at 113 bits with emin already in force; subnormalize fixes the
    // precision of subnormal results (ternary value from the first rounding is not kept here:
    // subnormal results are rounded again from a fresh 400-bit value below).
    mpfr_t e;
    mpfr_init2(e, 400);
    mpfr_set_emin(emin);
    mpfr_set_emax(emax);
    eval(f, e, x, y);
    mpfr_set_emin(-16381 - P + 1);
    mpfr_set_emax(16384);
    int t = mpfr_set(r, e, MPFR_RNDN);
    t = mpfr_check_range(r, t, MPFR_RNDN);
    mpfr_subnormalize(r, t, MPFR_RNDN);
    mpfr_set_emin(emin);
    mpfr_set_emax(emax);
    const q rq = mpfr_get_float128(r, MPFR_RNDN);
    double d = 0;
    if (mpfr_number_p(r) && !mpfr_zero_p(r)) {
        long ex = mpfr_get_exp(r) - P;  // ulp of r (MPFR exponents: r = 0.1... 2^exp)
        if (ex < -16494) ex = -16494;
        mpfr_t diff;
        mpfr_init2(diff, 400);
        mpfr_sub(diff, e, r, MPFR_RNDN);
        mpfr_mul_2si(diff, diff, -ex, MPFR_RNDN);
        d = mpfr_get_d(diff, MPFR_RNDN);
        mpfr_clear(diff);
    }
    mpfr_clears(r, e, static_cast<mpfr_ptr>(nullptr));
    return {rq, d};
}

std::mt19937_64 rng(20261213);

q pow2q(int k) {
    q v = 1;
    while (k > 0) { v *= 2; --k; }
    while (k < 0) { v /= 2; ++k; }
    return v;
}
// A random significand in [1, 2) with all 113 bits random.
q sig() {
    const std::uint64_t hi = rng() >> 16, lo = rng();  // 48 + 64 = 112 fraction bits
    return 1 + (q(hi) * pow2q(64) + q(lo)) * pow2q(-112);
}
q uni(q lo, q hi) { return lo + (hi - lo) * (sig() - 1); }
q logu(double lo_exp, double hi_exp, bool sign = true) {
    const int e = static_cast<int>(std::uniform_real_distribution<double>(lo_exp, hi_exp)(rng));
    const q m = sig() * pow2q(e);
    return sign && (rng() & 1) ? -m : m;
}
const q PIO2 = q(1.5707963267948966192313216916397514Q);

std::vector<std::pair<q, q>> inputs(fn f, int n) {
    std::vector<std::pair<q, q>> v;
    auto add = [&](q x, q y = 1) { v.emplace_back(x, y); };
    switch (f) {
        case fn::sin: case fn::cos: case fn::tan:
            for (int i = 0; i < n * 3 / 10; ++i) add(uni(-4, 4));
            for (int i = 0; i < n / 10; ++i) add(uni(-PIO2 / 2, PIO2 / 2));
            for (int i = 0; i < n / 10; ++i) add(logu(-70, 2));
            for (int i = 0; i < n / 10; ++i) add(logu(2, 30));      // Cody-Waite
            for (int i = 0; i < n / 10; ++i) add(logu(30, 120));    // Payne-Hanek
            for (int i = 0; i < n / 10; ++i) add(logu(120, 16383)); // Payne-Hanek, huge
            for (int i = 0; i < n / 10; ++i) {  // near multiples of pi/2
                const int k = static_cast<int>(rng() % 2000000) - 1000000;
                const q x = q(k) * PIO2;
                add(x + x * logu(-112, -100));
            }
            for (int i = 0; i < n / 10; ++i) {  // the nearest binary128 to k pi/2
                const int k = static_cast<int>(rng() % 20000) - 10000;
                add(q(k) * PIO2);
            }
            break;
        case fn::asin: case fn::acos:
            for (int i = 0; i < n / 2; ++i) add(uni(-1, 1));
            for (int i = 0; i < n / 4; ++i) add(logu(-70, -1));
            for (int i = 0; i < n / 4; ++i) {  // near +-1
                const q t = 1 - logu(-113, -1, false);
                add((rng() & 1) ? -t : t);
            }
            break;
        case fn::atan:
            for (int i = 0; i < n / 2; ++i) add(uni(-4, 4));
            for (int i = 0; i < n / 2; ++i) add(logu(-70, 130));
            break;
        case fn::atan2:
            for (int i = 0; i < n / 2; ++i) add(uni(-3, 3), uni(-3, 3));
            for (int i = 0; i < n / 4; ++i) add(logu(-100, 100), logu(-100, 100));
            for (int i = 0; i < n / 4; ++i) add(logu(-16000, 16000), logu(-16000, 16000));
            break;
        case fn::sqrt:
            for (int i = 0; i < n / 4; ++i) add(uni(0, 4));
            for (int i = 0; i < n / 2; ++i) add(logu(-16382, 16383, false));
            for (int i = 0; i < n / 8; ++i) add(logu(-16494, -16382, false));  // subnormal
            for (int i = 0; i < n / 8; ++i) {  // squares and their neighbours
                const q s = uni(1, 2);
                add(s * s);
            }
            break;
        case fn::sind: case fn::cosd: case fn::tand:
            for (int i = 0; i < n / 2; ++i) add(uni(-360, 360));
            for (int i = 0; i < n / 4; ++i) add(uni(-1e6, 1e6));
            for (int i = 0; i < n / 4; ++i) add(logu(20, 200));
            break;
        case fn::sint: case fn::cost: case fn::tant:
            for (int i = 0; i < n / 2; ++i) add(uni(-1, 1));
            for (int i = 0; i < n / 4; ++i) add(uni(-3000, 3000));
            for (int i = 0; i < n / 4; ++i) add(logu(-60, 100));
            break;
    }
    return v;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string mode = argc > 1 ? argv[1] : "table";
    if (mode == "table") {
        std::printf("// GENERATED by tools/mpfr_reference/gen_ld128.cpp (MPFR %s) -- do not edit.\n",
                    mpfr_get_version());
        std::printf("// IEEE binary128 long double: CXFORM_REF_Q(function, x, y, f(x) or atan2(y, x)\n"
                    "// correctly rounded to 113 bits).\n");
        std::printf("#ifndef CXFORM_REF_Q\n#define CXFORM_REF_Q(f, x, y, r)\n#endif\n");
        const q hard[] = {PIO2, 2 * PIO2, 4 * PIO2, 355, 1e22Q, 1e300Q, 1e4000Q, pow2q(16383) * (2 - pow2q(-112)),
                          pow2q(30), pow2q(30) * (1 + pow2q(-112)), 0x1p-16382Q, 0x1p-16494Q};
        for (q x : hard)
            for (fn f : {fn::sin, fn::cos, fn::tan}) {
                const result r = reference(f, x, 1);
                std::printf("CXFORM_REF_Q(%s, %s, 0x1p+0L, %s)\n", names[int(f)], hex(x).c_str(), hex(r.r).c_str());
            }
        for (fn f : {fn::sin, fn::cos, fn::tan, fn::asin, fn::acos, fn::atan, fn::atan2, fn::sqrt})
            for (auto [x, y] : inputs(f, 20)) {
                const result r = reference(f, x, y);
                std::printf("CXFORM_REF_Q(%s, %s, %s, %s)\n", names[int(f)], hex(x).c_str(),
                            hex(y).c_str(), hex(r.r).c_str());
            }
        std::printf("#undef CXFORM_REF_Q\n");
    } else {
        const int n = argc > 2 ? std::atoi(argv[2]) : 2000;
        std::printf("# GENERATED by tools/mpfr_reference/gen_ld128.cpp (MPFR %s): fn x y r d\n",
                    mpfr_get_version());
        for (int f = 0; f <= int(fn::tant); ++f)
            for (auto [x, y] : inputs(fn(f), f >= int(fn::sind) ? n / 4 : n)) {
                if ((fn(f) == fn::tand || fn(f) == fn::tant)) {
                    // poles (odd multiples of 90 degrees / a quarter turn) are NaN by design
                    const q u = fn(f) == fn::tand ? x / 90 : x * 4;
                    if (u == static_cast<q>(static_cast<long long>(u)) && (static_cast<long long>(u) & 1)) continue;
                }
                const result r = reference(fn(f), x, y);
                auto bare = [](q v) { std::string h = hex(v); h.pop_back(); return h; };  // no L
                std::printf("%s %s %s %s %.6f\n", names[f], bare(x).c_str(),
                            fn(f) == fn::atan2 ? bare(y).c_str() : "-", bare(r.r).c_str(), r.d);
            }
    }
}
