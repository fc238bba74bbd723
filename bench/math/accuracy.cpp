// Accuracy of cxform's math against MPFR (correctly rounded reference): max and mean error in
// ulps per function, type and input range, on random samples plus hard cases.
//   math_accuracy [samples-per-row]         (default 20000)
//   math_accuracy --exhaustive-float <fn> [part parts]   every float input (2^32) against the
//                                           correctly rounded value (glibc filter + MPFR); a part
//                                           of them for parallel runs (exhaustive_float.sh)
//   math_accuracy --float-sweep <fn> <k>    every k-th float encoding (a systematic sweep)
//   math_accuracy --exhaustive-float deg|turn [part parts]   sin, cos and tan of every float
//                                           as degrees / turns (MPFR sinu/cosu/tanu reference)
//   math_accuracy --exhaustive-float deg|turn <k>            every k-th encoding of those
//   math_accuracy --exhaustive-float sin_int|cos_int|tan_int|atan_int|asin_int|acos_int <part> <parts>: the integer float
//                                           functions (targets without a double FPU) vs the double path
//   math_accuracy --exhaustive-float deg_int|turn_int <part> <parts>   the same in degrees, turns
//   math_accuracy --atan2-float-error <n>   the float atan2's fast and accurate paths against MPFR
//   math_accuracy --trig-fast-error <n>     double sin/cos/tan: the fast path's and the accurate
//                                           path's errors against MPFR, and the fallback rate
//   math_accuracy --atan-fast-error <n>     the same for double atan, atan2, asin and acos
//   math_accuracy --float-trig-fast <n>     float sin/cos/tan's run-time fast path, separate and
//                                           fused: its reduction over every float, n random floats
//                                           against MPFR
//   math_accuracy --float-inverse-fast <n>  float atan/atan2/asin/acos's fast paths, separate and
//                                           fused: n random inputs each against MPFR
//   math_accuracy --double-cr-unit deg|turn <n>  double sin/cos/tan of degrees or turns: 4n
//                                           inputs of four kinds against MPFR's sinu/cosu/tanu
//   math_accuracy --double-cr <fn> <dir> <n>  double: a hard-to-round list (dir/<fn>.wc) and n
//                                           random inputs (half uniform over the encodings, half
//                                           in value on [-8, 8]) against the correctly rounded value
#include <cxform/angle.hpp>
#include <cxform/math.hpp>
#include <cxform/math/detail/float_trig_int.hpp>

#include <bit>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "../../tools/mpfr_reference/mpfr_oracle.hpp"

using cxform_mpfr::fn;

namespace {

template <class T>
T call(fn f, T x, T y) {
    switch (f) {
        case fn::sin: return cxform::sin(x);
        case fn::cos: return cxform::cos(x);
        case fn::tan: return cxform::tan(x);
        case fn::asin: return cxform::asin(x);
        case fn::acos: return cxform::acos(x);
        case fn::atan: return cxform::atan(x);
        case fn::atan2: return cxform::atan2(y, x);
        case fn::sqrt: return cxform::sqrt(x);
    }
    return x;
}

template <class T>
T random_finite(std::mt19937_64& g) {  // uniform over the encodings: every binade alike
    for (;;) {
        T x;
        if constexpr (sizeof(T) == 4) {
            x = std::bit_cast<float>(static_cast<std::uint32_t>(g()));
        } else if constexpr (sizeof(T) == 8) {
            x = std::bit_cast<double>(g());
        } else {
            const int e = static_cast<int>(g() % 32766) - 16382;
            x = std::ldexp(static_cast<long double>(g() | (1ull << 63)) * 0x1p-64L, e);
            if (g() & 1) x = -x;
        }
        if (std::isfinite(x)) return x;
    }
}

struct range {
    const char* label;
    double lo, hi;  // uniform in [lo, hi]; lo > hi means "all finite encodings"
};

struct stats {
    double max = 0, sum = 0;
    long n = 0, over_half = 0;
    double worst_x = 0, worst_y = 0;
};

template <class T>
stats measure(fn f, const range& r, int samples, std::mt19937_64& g) {
    stats s;
    std::uniform_real_distribution<double> d(r.lo, r.hi);
    for (int i = 0; i < samples; ++i) {
        T x, y = T(1);
        if (r.lo > r.hi) {
            x = random_finite<T>(g);
            y = random_finite<T>(g);
        } else {
            x = static_cast<T>(d(g));
            y = static_cast<T>(d(g));
            if constexpr (sizeof(T) > 8) x += static_cast<T>(d(g)) * 0x1p-53L;  // use all 64 bits
        }
        if (f == fn::sqrt) x = std::fabs(x);
        const T got = call(f, x, y);
        const double e = cxform_mpfr::ulp_error(f, got, x, y);
        if (e > s.max) {
            s.max = e;
            s.worst_x = static_cast<double>(x);
            s.worst_y = static_cast<double>(y);
        }
        s.sum += e;
        s.over_half += e > 0.5;
        ++s.n;
    }
    return s;
}

template <class T>
void table(const char* tname, int samples) {
    std::mt19937_64 g(12345);
    const range trig[] = {{"[-pi/4,pi/4]", -0.785398, 0.785398}, {"[-pi,pi]", -M_PI, M_PI},
                          {"[-1e5,1e5]", -1e5, 1e5}, {"[-1e22,1e22]", -1e22, 1e22},
                          {"all finite", 1, 0}};
    const range unit[] = {{"[-1,1]", -1, 1}, {"[-0.01,0.01]", -0.01, 0.01}};
    const range line[] = {{"[-1,1]", -1, 1}, {"[-100,100]", -100, 100}, {"all finite", 1, 0}};
    auto row = [&](fn f, const range& r) {
        const stats s = measure<T>(f, r, samples, g);
        std::printf("| %-6s | %-11s | %-13s | %8.3f | %8.4f | %7.3f%% | %a %a\n", name(f).data(), tname,
                    r.label, s.max, s.sum / double(s.n), 100.0 * double(s.over_half) / double(s.n),
                    s.worst_x, s.worst_y);
    };
    for (fn f : {fn::sin, fn::cos, fn::tan})
        for (const auto& r : trig) row(f, r);
    for (fn f : {fn::asin, fn::acos})
        for (const auto& r : unit) row(f, r);
    for (fn f : {fn::atan, fn::atan2})
        for (const auto& r : line) row(f, r);
    row(fn::sqrt, range{"all finite", 1, 0});
    row(fn::sqrt, range{"[0,4]", 0, 4});
}

template <class T>
void hard_cases(const char* tname) {
    // Inputs closest to multiples of pi/2 (worst cancellation), huge and tiny arguments.
    const T xs[] = {T(6381956970095103.0 * std::ldexp(1.0, 797)), T(5.319372648326541e+255),
                    T(0x1.6ac5b262ca1ffp+849), T(1e22), T(1e300), T(0x1.921fb54442d18p0),
                    T(0x1.921fb54442d18p1), T(0x1.921fb54442d18p2), T(1e-300),
                    std::numeric_limits<T>::max(), std::numeric_limits<T>::denorm_min(),
                    T(355.0), T(103993.0), T(0x1.fffffffffffffp1023 / 2)};
    double worst = 0;
    for (const T x : xs)
        for (fn f : {fn::sin, fn::cos, fn::tan}) {
            const double e = cxform_mpfr::ulp_error(f, call(f, x, T(1)), x);
            if (e > worst) worst = e;
            if (e > 0.5) std::printf("  hard %s(%s %a) = %.3f ulp\n", name(f).data(), tname, double(x), e);
        }
    std::printf("hard cases (%s): max %.3f ulp\n", tname, worst);
}


// sin/cos/tan of angles in degrees and turns against MPFR's sinu/cosu/tanu (sin(2 pi x / u),
// correctly rounded), which take the unit as it is: no radian conversion in the reference.
template <class T>
double unit_error(int f, T got, T v, unsigned long u) {
    mpfr_t x, r, e, g;
    mpfr_inits2(256, x, r, e, g, static_cast<mpfr_ptr>(nullptr));
    cxform_mpfr::set(x, v);
    if (f == 0) mpfr_sinu(r, x, u, MPFR_RNDN);
    else if (f == 1) mpfr_cosu(r, x, u, MPFR_RNDN);
    else mpfr_tanu(r, x, u, MPFR_RNDN);
    cxform_mpfr::set(g, got);
    mpfr_sub(e, g, r, MPFR_RNDN);
    mpfr_abs(e, e, MPFR_RNDN);
    long ex = 0;
    mpfr_get_d_2exp(&ex, r, MPFR_RNDN);
    mpfr_mul_2si(e, e, -(ex - 1 - std::numeric_limits<T>::digits + 1), MPFR_RNDN);
    // A pole (tanu = inf at odd multiples of 90°): cxform returns NaN there, by design.
    const double d = mpfr_inf_p(r) ? (got != got ? 0.0 : INFINITY)
                   : mpfr_zero_p(r) ? (got == T(0) ? 0.0 : INFINITY) : mpfr_get_d(e, MPFR_RNDN);
    mpfr_clears(x, r, e, g, static_cast<mpfr_ptr>(nullptr));
    return d;
}

template <class T>
void angle_table(const char* tname, int samples) {
    std::mt19937_64 g(777);
    for (double R : {360.0, 1e6, 1e15})
        for (int turn = 0; turn < 2; ++turn) {
            std::uniform_real_distribution<double> d(-R, R);
            double m[3] = {0, 0, 0}, sum[3] = {0, 0, 0};
            for (int i = 0; i < samples; ++i) {
                T v = static_cast<T>(d(g));
                if (turn) v = v / T(360);
                const auto a = turn ? cxform::turns(v) : cxform::degrees(v);
                const T got[3] = {cxform::sin(a), cxform::cos(a), cxform::tan(a)};
                for (int f = 0; f < 3; ++f) {
                    const double e = unit_error(f, got[f], v, turn ? 1 : 360);
                    m[f] = e > m[f] ? e : m[f];
                    sum[f] += e;
                }
            }
            std::printf("| %-11s | %-7s | |v| <= %-8g | %.3f / %.4f | %.3f / %.4f | %.3f / %.4f |\n",
                        tname, turn ? "turns" : "degrees", turn ? R / 360 : R, m[0], sum[0] / samples,
                        m[1], sum[1] / samples, m[2], sum[2] / samples);
        }
}

// The float encodings [lo, hi) of part `part` of `parts` (parallel runs of the exhaustive checks).
struct encodings {
    std::uint64_t lo, hi;
};
encodings encoding_range(std::uint64_t part, std::uint64_t parts) {
    const std::uint64_t span = (std::uint64_t(1) << 32) / parts;
    return {part * span, part + 1 == parts ? (std::uint64_t(1) << 32) : (part + 1) * span};
}

// The correctly rounded float of f(x) (f unary, x float), fast: glibc's double f(x) is within
// 1 ulp of the exact value (glibc manual, "Known Maximum Errors in Math Functions", x86_64 and
// aarch64: sin cos tan asin acos atan <= 1 ulp), so where it lies more than 8 double ulps from
// every float rounding boundary (a midpoint between two floats), rounding it to float gives the
// correctly rounded float; elsewhere (about 2^-25 of the inputs) MPFR decides. An independent
// oracle either way: neither is cxform.
float reference_float(fn f, float x) {
    const double xd = x;
    double y = 0;
    switch (f) {
        case fn::sin: y = std::sin(xd); break;
        case fn::cos: y = std::cos(xd); break;
        case fn::tan: y = std::tan(xd); break;
        case fn::asin: y = std::asin(xd); break;
        case fn::acos: y = std::acos(xd); break;
        case fn::atan: y = std::atan(xd); break;
        default: return cxform_mpfr::correctly_rounded(f, x, 1.0f);
    }
    if (std::isnan(y)) return cxform_mpfr::correctly_rounded(f, x, 1.0f);
    const float r = static_cast<float>(y);
    const float up = std::nextafter(r, INFINITY), dn = std::nextafter(r, -INFINITY);
    if (!std::isfinite(r) || !std::isfinite(up) || !std::isfinite(dn) || std::fabs(y) < 0x1p-125)
        return cxform_mpfr::correctly_rounded(f, x, 1.0f);
    // Both neighbouring midpoints are exact in double (floats have 24 bits).
    const double mid_up = (double(r) + double(up)) / 2, mid_dn = (double(r) + double(dn)) / 2;
    const double ulp = std::nextafter(std::fabs(y), INFINITY) - std::fabs(y);
    if (std::fabs(y - mid_up) <= 8 * ulp || std::fabs(y - mid_dn) <= 8 * ulp)
        return cxform_mpfr::correctly_rounded(f, x, 1.0f);
    return r;
}

// Every k-th float encoding from `first` (all of them for k = 1) against the correctly rounded
// value: prints the count and each input that is not correctly rounded (up to 50).
// `part`/`parts` split the encodings for parallel runs (bench/math/exhaustive_float.sh).
int exhaustive(const char* fname, std::uint64_t stride = 1, std::uint64_t part = 0,
               std::uint64_t parts = 1) {
    fn f = fn::sin;
    bool known = false;
    for (int i = 0; i < 8; ++i)
        if (name(fn(i)) == fname) f = fn(i), known = true;
    if (!known || f == fn::atan2) {
        std::fprintf(stderr, "math_accuracy: unknown or binary function '%s'\n", fname);
        return 2;
    }
    double mx = 0;
    std::uint64_t over = 0, n = 0;
    const auto [lo, hi] = encoding_range(part, parts);
    for (std::uint64_t b = lo; b < hi; b += stride) {
        const float x = std::bit_cast<float>(static_cast<std::uint32_t>(b));
        if (!std::isfinite(x)) continue;
        const float got = call(f, x, 1.0f);
        ++n;
        if (std::bit_cast<std::uint32_t>(got) == std::bit_cast<std::uint32_t>(x) && f != fn::cos &&
            f != fn::acos && std::fabs(x) < 0x1p-30f) {
            // f(x) = x (1 + O(x^2)): for |x| < 2^-30 the correctly rounded value is x itself
            // for sin, tan, asin, atan (|x^3|/3 < 2^-61 |x|, far below half an ulp).
            continue;
        }
        const float cr = f == fn::sqrt ? cxform_mpfr::correctly_rounded(f, x, 1.0f) : reference_float(f, x);
        if (std::bit_cast<std::uint32_t>(got) != std::bit_cast<std::uint32_t>(cr) &&
            !(std::isnan(got) && std::isnan(cr))) {
            const double e = cxform_mpfr::ulp_error(f, got, x, 1.0f);
            if (over < 50)
                std::printf("not correctly rounded: %s(%a) [0x%08x] = %a [0x%08x], correctly rounded "
                            "%a [0x%08x], %.6f ulp\n", fname, double(x), std::bit_cast<std::uint32_t>(x),
                            double(got), std::bit_cast<std::uint32_t>(got), double(cr),
                            std::bit_cast<std::uint32_t>(cr), e);
            ++over;
            if (e > mx) mx = e;
        }
    }
    std::printf("float %s, every %" PRIu64 "-th encoding of part %" PRIu64 "/%" PRIu64 ": %" PRIu64
                " inputs, %" PRIu64 " not correctly rounded, max %.6f ulp\n", fname, stride, part + 1,
                parts, n, over, mx);
    return over == 0 ? 0 : 1;
}

// The correctly rounded float sin, cos and tan of v degrees (u = 360) or v turns (u = 1), fast
// and independent of cxform: v is reduced exactly to r in [-u/8, u/8] and a quadrant q
// (remainder by u, then minus q quarters: both exact, the second by Sterbenz's lemma); in x87
// long double (64-bit significand) t = r * (2 pi / u) has a relative error below 2^-63 (the
// constant and the product, each rounded once), and glibc's sinl and cosl add at most 1 ulp
// (2^-63; glibc manual, x86_64); on |t| <= pi/4 that makes sin t and cos t good to 2^-62
// relative, their quotient (tan) to 2^-60.4. So where the result lies more than 2^-56 relative
// from every float rounding boundary, rounding it to float is correctly rounded; elsewhere
// MPFR's sinu/cosu/tanu decide.
struct unit_triple {
    float v[3];  // sin, cos, tan
};
unit_triple reference_unit(float x, unsigned long u) {
    const double full = double(u), quarter = full / 4;
    const double r0 = std::remainder(double(x), full);
    const double qd = std::nearbyint(r0 / quarter);
    const double r = r0 - qd * quarter;
    const int q = static_cast<int>(qd) & 3;
    if (r == 0) {  // an exact number of quarter turns: sin and cos are 0 or +-1, tan 0 or a pole
        const float sq[4] = {0, 1, 0, -1};
        return {{sq[q], sq[(q + 1) & 3], (q & 1) ? INFINITY : 0.0f}};
    }
    unit_triple out{};
    const long double k = u == 360 ? 0x8.efa351294e9c8aep-9L /* pi / 180 */ : 0xc.90fdaa22168c235p-1L /* 2 pi */;
    const long double t = static_cast<long double>(r) * k;
    const long double s = sinl(t), c = cosl(t);
    const long double y[3] = {q == 0 ? s : q == 1 ? c : q == 2 ? -s : -c,
                              q == 0 ? c : q == 1 ? -s : q == 2 ? -c : s,
                              (q & 1) ? -c / s : s / c};
    for (int f = 0; f < 3; ++f) {
        const float rf = static_cast<float>(y[f]);
        const float up = std::nextafter(rf, INFINITY), dn = std::nextafter(rf, -INFINITY);
        const long double mid_up = (static_cast<long double>(rf) + up) / 2, mid_dn = (static_cast<long double>(rf) + dn) / 2;
        const long double band = fabsl(y[f]) * 0x1p-56L;
        out.v[f] = (fabsl(y[f] - mid_up) <= band || fabsl(y[f] - mid_dn) <= band)
                       ? cxform_mpfr::correctly_rounded_unit(cxform_mpfr::unit_fn(f), x, u)
                       : rf;
    }
    return out;
}

// sin, cos and tan of every float as degrees or as turns against reference_unit: prints each
// function's count and each input not correctly rounded (up to 50). A pole (tan of an odd number
// of quarter turns) is NaN by design, inf in MPFR: accepted. Zeros compare as numbers (their sign
// follows IEEE 754's sinPi, checked in static_tests/angle.cpp).
int exhaustive_unit(const char* uname, std::uint64_t stride, std::uint64_t part, std::uint64_t parts) {
    const bool deg = std::strcmp(uname, "deg") == 0;
    if (!deg && std::strcmp(uname, "turn") != 0) {
        std::fprintf(stderr, "math_accuracy: unknown unit '%s' (deg or turn)\n", uname);
        return 2;
    }
    const unsigned long u = deg ? 360 : 1;
    const char* names[3] = {deg ? "sin_deg" : "sin_turn", deg ? "cos_deg" : "cos_turn", deg ? "tan_deg" : "tan_turn"};
    std::uint64_t over[3] = {0, 0, 0}, n = 0;
    const auto [lo, hi] = encoding_range(part, parts);
    for (std::uint64_t b = lo; b < hi; b += stride) {
        const float x = std::bit_cast<float>(static_cast<std::uint32_t>(b));
        if (!std::isfinite(x)) continue;
        ++n;
        const auto a = deg ? cxform::degrees(x) : cxform::turns(x);
        const float got[3] = {cxform::sin(a), cxform::cos(a), cxform::tan(a)};
        const unit_triple cr = reference_unit(x, u);
        for (int f = 0; f < 3; ++f) {
            const float g = got[f], c = cr.v[f];
            const bool ok = std::bit_cast<std::uint32_t>(g) == std::bit_cast<std::uint32_t>(c) ||
                            (g == 0 && c == 0) || (std::isnan(g) && (std::isnan(c) || std::isinf(c)));
            if (ok) continue;
            if (over[f] < 50)
                std::printf("not correctly rounded: %s(%a) [0x%08x] = %a [0x%08x], correctly rounded %a [0x%08x]\n",
                            names[f], double(x), std::bit_cast<std::uint32_t>(x), double(g),
                            std::bit_cast<std::uint32_t>(g), double(c), std::bit_cast<std::uint32_t>(c));
            ++over[f];
        }
    }
    for (int f = 0; f < 3; ++f)
        std::printf("float %s, every %" PRIu64 "-th encoding of part %" PRIu64 "/%" PRIu64 ": %" PRIu64
                    " inputs, %" PRIu64 " not correctly rounded\n", names[f], stride, part + 1, parts, n, over[f]);
    return over[0] + over[1] + over[2] == 0 ? 0 : 1;
}

// The integer float sin, cos, tan, atan, asin or acos (math/detail/float_trig_int.hpp, the run-time path of
// targets without a double FPU) on every float input against the double path, whose results are
// the correctly rounded ones (every input checked against MPFR: `--exhaustive-float sin` etc.):
// equal bits prove the integer path correctly rounded. For sin, cos and tan it also prints each
// input it leaves undecided (for its correction list) and their count.
int exhaustive_trig_int(const char* fname, std::uint64_t part, std::uint64_t parts) {
    constexpr const char* names[6] = {"sin_int", "cos_int", "tan_int", "atan_int", "asin_int", "acos_int"};
    int f = 0;
    while (std::strcmp(fname, names[f]) != 0) ++f;
    std::uint64_t n = 0, differ = 0, undecided = 0;
    const auto [lo, hi] = encoding_range(part, parts);
    for (std::uint64_t b = lo; b < hi; ++b) {
        const float x = std::bit_cast<float>(static_cast<std::uint32_t>(b));
        if (!std::isfinite(x)) continue;
        ++n;
        using namespace cxform::detail;
        const float got = f == 0 ? sin_float_int(x) : f == 1 ? cos_float_int(x) : f == 2 ? tan_float_int(x)
                        : f == 3 ? atan_float_int(x) : f == 4 ? asin_float_int(x) : acos_float_int(x);
        const float want = f == 0 ? cxform::sin(x) : f == 1 ? cxform::cos(x) : f == 2 ? cxform::tan(x)
                         : f == 3 ? cxform::atan(x) : f == 4 ? cxform::asin(x) : cxform::acos(x);
        if (f < 3 && (b & 0x7fffffffu) >= 0x39800000u) {
            const bool decided = f == 2 ? tan_float_int_rounded(x).decided
                                        : (f == 0 ? sincos_float_int(x).sin : sincos_float_int(x).cos).decided;
            if (!decided) {
                ++undecided;
                std::printf("undecided: %s(%a) [0x%08x], correctly rounded %a [0x%08x]\n", fname, double(x),
                            std::bit_cast<std::uint32_t>(x), double(want), std::bit_cast<std::uint32_t>(want));
            }
        }
        if (std::bit_cast<std::uint32_t>(got) != std::bit_cast<std::uint32_t>(want) &&
            !(std::isnan(got) && std::isnan(want)) && differ++ < 20)
            std::printf("not correctly rounded: %s(%a) = %a, correctly rounded %a\n", fname, double(x), double(got),
                        double(want));
    }
    std::printf("float %s, every 1-th encoding of part %" PRIu64 "/%" PRIu64 ": %" PRIu64 " inputs, %" PRIu64
                " not correctly rounded (%" PRIu64 " undecided)\n", fname, part + 1, parts, n, differ, undecided);
    return differ == 0 ? 0 : 1;
}

// The integer float sin, cos and tan of angles in degrees (`deg_int`) or turns (`turn_int`) on
// every float input against the double path (math/detail/float_trig_int.hpp vs angle.hpp),
// itself checked against MPFR's sinu/cosu/tanu (`--exhaustive-float deg`, `turn`). Equal bits,
// signed zeros and NaN at the poles included.
int exhaustive_unit_int(const char* uname, std::uint64_t part, std::uint64_t parts) {
    const bool turns = std::strcmp(uname, "turn_int") == 0;
    const char* names[3] = {turns ? "sin_turn_int" : "sin_deg_int", turns ? "cos_turn_int" : "cos_deg_int",
                            turns ? "tan_turn_int" : "tan_deg_int"};
    std::uint64_t n = 0, differ[3] = {0, 0, 0};
    const auto [lo, hi] = encoding_range(part, parts);
    for (std::uint64_t b = lo; b < hi; ++b) {
        const float x = std::bit_cast<float>(static_cast<std::uint32_t>(b));
        if (!std::isfinite(x)) continue;
        ++n;
        const auto a = turns ? cxform::turns(x) : cxform::degrees(x);
        const auto p = cxform::detail::sincos_unit_float_int(x, turns);
        const float got[3] = {p.sin, p.cos, cxform::detail::tan_unit_float_int(x, turns)};
        const float want[3] = {cxform::sin(a), cxform::cos(a), cxform::tan(a)};
        for (int f = 0; f < 3; ++f)
            if (std::bit_cast<std::uint32_t>(got[f]) != std::bit_cast<std::uint32_t>(want[f]) &&
                !(std::isnan(got[f]) && std::isnan(want[f])) && differ[f]++ < 20)
                std::printf("not correctly rounded: %s(%a) = %a, correctly rounded %a\n", names[f], double(x),
                            double(got[f]), double(want[f]));
    }
    for (int f = 0; f < 3; ++f)
        std::printf("float %s, every 1-th encoding of part %" PRIu64 "/%" PRIu64 ": %" PRIu64 " inputs, %" PRIu64
                    " not correctly rounded\n", names[f], part + 1, parts, n, differ[f]);
    return differ[0] + differ[1] + differ[2] == 0 ? 0 : 1;
}

// |(a.hi + a.lo) - exact| / |exact|, with t as scratch (t at least 107 bits more than exact needs).
double relative_error(cxform::detail::dd<double> a, mpfr_t exact, mpfr_t t) {
    mpfr_set_d(t, a.hi, MPFR_RNDN);
    mpfr_add_d(t, t, a.lo, MPFR_RNDN);
    mpfr_sub(t, t, exact, MPFR_RNDN);
    mpfr_div(t, t, exact, MPFR_RNDN);
    return std::fabs(mpfr_get_d(t, MPFR_RNDN));
}

// The float atan2's two paths (math/inverse_trig.hpp, atan2_float) against MPFR at 400 bits on
// n random float pairs of each kind (all encodings; quotients near 1; tiny and huge quotients;
// x < 0): the largest relative error of the fast path (atan_table_kernel in its octant), which
// must stay below half of atan_fast_bound, and of the accurate path (inverse_trig_wide, within
// 2^-182), and how often the accurate path runs.
int atan2_float_error(long n) {
    using namespace cxform::detail;
    std::mt19937_64 g(2024);
    double worst_fast = 0, worst_accurate = 0;
    long runs = 0, fallbacks = 0;
    mpfr_t e, t, h;
    mpfr_inits2(400, e, t, h, static_cast<mpfr_ptr>(nullptr));
    for (int kind = 0; kind < 4; ++kind)
        for (long i = 0; i < n; ++i) {
            float y = std::bit_cast<float>(static_cast<std::uint32_t>(g()) & 0x7fffffffu);
            float x = std::bit_cast<float>(static_cast<std::uint32_t>(g()));
            if (kind == 1) x = y * std::uniform_real_distribution<float>(0.5f, 2.0f)(g);
            if (kind == 2) x = std::ldexp(y, static_cast<int>(g() % 60) - 30);
            if (kind == 3) x = -std::fabs(x);
            if (!(y > 0 && std::isfinite(y) && std::isfinite(x) && x != 0)) continue;
            const double ay = y, ax = std::fabs(double(x));
            if (!(x < 0) && exponent_of(ax) - exponent_of(ay) >= 27) continue;  // the tiny-quotient branch
            const int ex = exponent_of(ax);
            const double ys = scale_by_pow2(ay, -ex), xs = scale_by_pow2(ax, -ex);
            mpfr_set_d(t, ys, MPFR_RNDN);
            mpfr_set_d(h, x < 0 ? -xs : xs, MPFR_RNDN);
            mpfr_atan2(e, t, h, MPFR_RNDN);
            const atan2_octant o = octant_of(ys, xs, x < 0);
            const dd<double> a = octant_angle(atan_table_kernel({o.n, 0.0}, {o.d, 0.0}), o.m, o.minus);
            worst_fast = std::max(worst_fast, relative_error(a, e, t));
            cxform_mpfr::set_wide(t, inverse_trig_wide(to_wide(o.n), to_wide(o.d), o.m, o.minus));
            mpfr_sub(t, t, e, MPFR_RNDN);
            mpfr_div(t, t, e, MPFR_RNDN);
            worst_accurate = std::max(worst_accurate, std::fabs(mpfr_get_d(t, MPFR_RNDN)));
            const float_split sp = split_at_midpoint(a.hi, a.lo);
            fallbacks += !(std::fabs(sp.dist) > a.hi * atan_fast_bound);
            ++runs;
        }
    mpfr_clears(e, t, h, static_cast<mpfr_ptr>(nullptr));
    std::printf("float atan2, %ld random pairs: fast path max relative error 2^%.2f (bound 2^%.0f), "
                "accurate path 2^%.2f; accurate path taken %ld times\n", runs, std::log2(worst_fast),
                std::log2(atan_fast_bound), std::log2(worst_accurate), fallbacks);
    return worst_fast < atan_fast_bound / 2 && worst_accurate < 0x1p-182 ? 0 : 1;
}

// Double atan, atan2, asin, acos (math/detail/atan_kernel.hpp): atan_table_kernel's error, and
// the octant's (octant_angle), against MPFR at 600 bits on n inputs of each kind: atan of [0, 1]
// (n / 1) and of (1, 2^56] (1 / x); atan2's n / d over all octants with ratios log-uniform in
// [2^-56, 1]; quotients within a few ulps of the table's k/256 and of the midpoints between
// them; asin's and acos's x / sqrt(1 - x^2) (sqrt_one_minus_square), x uniform and near 1; and
// the accurate path (wide_atan) on the same inputs. Reports the largest relative errors, which
// must stay below half of atan_fast_bound (2^-182 for the accurate path), and how often the
// rounding test sends a call to the accurate path.
int atan_fast_error(long n) {
    using namespace cxform::detail;
    std::mt19937_64 g(20261222);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double worst_kernel = 0, worst_octant = 0, worst_wide = 0;
    long runs = 0, fallbacks = 0;
    mpfr_t e, t, h;
    mpfr_inits2(600, e, t, h, static_cast<mpfr_ptr>(nullptr));
    auto rel_wide = [&](const wide_float& w) {
        cxform_mpfr::set_wide(t, w);
        mpfr_sub(t, t, e, MPFR_RNDN);
        mpfr_div(t, t, e, MPFR_RNDN);
        return std::fabs(mpfr_get_d(t, MPFR_RNDN));
    };
    for (int kind = 0; kind < 5; ++kind)
        for (long i = 0; i < n; ++i) {
            dd<double> num{}, den{1.0, 0.0};
            wide_float wn{}, wd = wide_one;
            if (kind == 0) num.hi = unit(g);
            if (kind == 1) num.hi = 1.0, den.hi = std::ldexp(1.0 + unit(g), static_cast<int>(g() % 56));
            if (kind == 2) {
                den.hi = 1.0 + unit(g);
                num.hi = std::ldexp(den.hi * unit(g), -static_cast<int>(g() % 56));
            }
            if (kind == 3) {
                const double c = static_cast<double>(g() % 513) / 512;  // table points and midpoints
                num.hi = std::nextafter(c, (g() & 1) ? 0.0 : 2.0);
                for (int u = static_cast<int>(g() % 8); u > 0; --u) num.hi = std::nextafter(num.hi, 2.0);
                if (!(num.hi <= 1.0)) continue;
            }
            if (kind == 4) {
                const double x = (g() & 1) ? unit(g) : 1.0 - std::ldexp(unit(g), -static_cast<int>(g() % 53));
                if (!(x >= 0x1p-27 && x < 1.0)) continue;
                const dd<double> s = sqrt_one_minus_square(x);
                const bool steep = x > s.hi;
                num = steep ? s : dd<double>{x, 0.0};
                den = steep ? dd<double>{x, 0.0} : s;
                const wide_float sw = wide_sqrt_one_minus_square(x, s.hi);
                wn = steep ? sw : to_wide(x);
                wd = steep ? to_wide(x) : sw;
                mpfr_set_d(t, x, MPFR_RNDN);
                (steep ? mpfr_acos : mpfr_asin)(e, t, MPFR_RNDN);
            } else {
                if (!(num.hi >= 0x1p-60)) continue;
                wn = to_wide(num.hi);
                wd = to_wide(den.hi);
                mpfr_set_d(t, num.hi, MPFR_RNDN);
                mpfr_set_d(h, den.hi, MPFR_RNDN);
                mpfr_atan2(e, t, h, MPFR_RNDN);
            }
            const dd<double> a = atan_table_kernel(num, den);
            worst_kernel = std::max(worst_kernel, relative_error(a, e, t));
            worst_wide = std::max(worst_wide, rel_wide(wide_atan(wn, wd)));
            // Each octant: m pi/2 -+ a against MPFR's m pi/2 -+ atan.
            for (int m = 0; m < 3; ++m)
                for (bool minus : {false, true}) {
                    if (m == 0 && minus) continue;
                    mpfr_const_pi(h, MPFR_RNDN);
                    mpfr_mul_d(h, h, 0.5 * m, MPFR_RNDN);
                    (minus ? mpfr_sub : mpfr_add)(h, h, e, MPFR_RNDN);
                    const dd<double> o = octant_angle(a, m, minus);
                    mpfr_swap(h, e);
                    worst_octant = std::max(worst_octant, relative_error(o, e, t));
                    mpfr_swap(h, e);
                    fallbacks += !rounds_clearly(o, atan_fast_bound);
                    ++runs;
                }
        }
    mpfr_clears(e, t, h, static_cast<mpfr_ptr>(nullptr));
    std::printf("double atan/atan2/asin/acos, %ld angles: fast path max relative error kernel 2^%.2f, with "
                "the octant 2^%.2f (bound 2^%.0f); accurate path 2^%.2f; accurate path taken %ld times\n", runs,
                std::log2(worst_kernel), std::log2(worst_octant), std::log2(atan_fast_bound), std::log2(worst_wide),
                fallbacks);
    return worst_kernel < atan_fast_bound / 2 && worst_octant < atan_fast_bound / 2 && worst_wide < 0x1p-182 ? 0
                                                                                                          : 1;
}

int trig_fast_error(long n) {
    using namespace cxform::detail;
    std::mt19937_64 g(20261221);
    double worst[3] = {}, worst_wide = 0;
    long runs = 0, fallbacks[3] = {};
    mpfr_t e, t;
    mpfr_inits2(600, e, t, static_cast<mpfr_ptr>(nullptr));
    auto rel_dd = [&](dd<double> a) { return relative_error(a, e, t); };
    auto rel_wide = [&](const wide_float& w) {
        cxform_mpfr::set_wide(t, w);
        mpfr_sub(t, t, e, MPFR_RNDN);
        mpfr_div(t, t, e, MPFR_RNDN);
        return std::fabs(mpfr_get_d(t, MPFR_RNDN));
    };
    const double pio2 = 1.5707963267948966;
    for (int kind = 0; kind < 5; ++kind)
        for (long i = 0; i < n; ++i) {
            double x = 0;
            if (kind == 0) x = std::uniform_real_distribution<double>(-0.78539816339744828, 0.78539816339744828)(g);
            if (kind == 1) x = std::uniform_real_distribution<double>(0, 6.283185307179586)(g);
            if (kind == 2) x = std::bit_cast<double>(g() % std::bit_cast<std::uint64_t>(0x1p20 * pio2));
            if (kind == 3) x = std::nextafter(static_cast<double>(g() % (1u << 20) + 1) * pio2, (g() & 1) ? 0.0 : 1e300);
            if (kind == 4) x = std::bit_cast<double>(g() & 0x7fffffffffffffffull);
            if (!std::isfinite(x) || std::fabs(x) < 0x1p-27) continue;
            const double ax = std::fabs(x);
            const reduced<double> r = ax <= 0.78539816339744830961 ? reduced<double>{ax, 0.0, 0} : reduce(ax);
            for (int f = 0; f < 3; ++f) {
                mpfr_set_d(t, ax, MPFR_RNDN);
                if (f == 0) mpfr_sin(e, t, MPFR_RNDN);
                if (f == 1) mpfr_cos(e, t, MPFR_RNDN);
                if (f == 2) mpfr_tan(e, t, MPFR_RNDN);
                const dd<double> k = f == 2 ? tan_table(r.q, r.hi, r.lo)
                                   : sin_cos_table_kernel(r.hi, r.lo, r.q + f);
                worst[f] = std::max(worst[f], rel_dd(k));
                fallbacks[f] += !rounds_clearly(k, f == 2 ? tan_fast_bound : sin_cos_fast_bound);
                worst_wide = std::max(worst_wide, rel_wide(trig_wide(ax, trig_fn(f))));
            }
            ++runs;
        }
    mpfr_clears(e, t, static_cast<mpfr_ptr>(nullptr));
    std::printf("double sin/cos/tan, %ld inputs: fast path max relative error sin 2^%.2f, cos 2^%.2f (bound "
                "2^%.0f), tan 2^%.2f (bound 2^%.0f); accurate path 2^%.2f; accurate path taken sin %ld, cos %ld, "
                "tan %ld times\n", runs, std::log2(worst[0]), std::log2(worst[1]), std::log2(sin_cos_fast_bound),
                std::log2(worst[2]), std::log2(tan_fast_bound), std::log2(worst_wide), fallbacks[0], fallbacks[1],
                fallbacks[2]);
    return worst[0] < sin_cos_fast_bound / 2 && worst[1] < sin_cos_fast_bound / 2 &&
                   worst[2] < tan_fast_bound / 2 && worst_wide < 0x1p-182 ? 0 : 1;
}

// The float fast path of sin, cos, tan (trig.hpp, reduce_pi32 and sin_pi32_row), separate and
// fused: every float x in [2^-12, medium_limit] reduced both ways (x = k pi/32 + y), with the
// smallest |y| where k != 0 (where the reduction's absolute error matters most) and the largest
// |y| (the polynomial's interval is |y| <= 0x1.96p-5), and n random floats of that range
// (uniform over the encodings) against MPFR: the largest relative errors of sin, cos and tan,
// each way (bounds 2^-38.3 and 2^-37.3; the fused evaluation through the C library's fma, the
// instruction's values), and how often the rounding tests leave them undecided. Exit status 0
// only if they hold, no |y| with k != 0 is below 2^-36 and none is beyond 0x1.96p-5.
int float_trig_fast(long n) {
    using namespace cxform::detail;
    double min_y[2] = {1, 1}, max_y[2] = {0, 0};
    float min_at[2] = {};
    for (std::uint32_t b = std::bit_cast<std::uint32_t>(0x1p-12f);; ++b) {
        const float x = std::bit_cast<float>(b);
        if (!(static_cast<double>(x) <= medium_limit<double>)) break;
        const pi32_reduction r[2] = {reduce_pi32<false>(x), reduce_pi32<true>(x)};
        for (int fused = 0; fused < 2; ++fused) {
            const double y = std::fabs(r[fused].y);
            if (r[fused].k != 0 && y < min_y[fused]) min_y[fused] = y, min_at[fused] = x;
            max_y[fused] = std::max(max_y[fused], y);
        }
    }
    std::mt19937_64 g(20261221);
    double worst[2][3] = {};
    long undecided[2][3] = {};
    mpfr_t e, t;
    mpfr_inits2(200, e, t, static_cast<mpfr_ptr>(nullptr));
    const std::uint32_t lo = std::bit_cast<std::uint32_t>(0x1p-12f),
                        hi = std::bit_cast<std::uint32_t>(static_cast<float>(medium_limit<double>)) - 1;
    for (long i = 0; i < n; ++i) {
        const float xa = std::bit_cast<float>(lo + static_cast<std::uint32_t>(g() % (hi - lo))),
                    xf = (i & 1) ? -xa : xa;
        const double x = static_cast<double>(xf);
        for (int fused = 0; fused < 2; ++fused) {
            const pi32_reduction r = fused ? reduce_pi32<true>(xf) : reduce_pi32<false>(xf);
            const double s = fused ? sin_pi32_row<true>(r.y, r.k) : sin_pi32_row<false>(r.y, r.k),
                         c = fused ? sin_pi32_row<true>(r.y, r.k + 16u) : sin_pi32_row<false>(r.y, r.k + 16u);
            const double got[3] = {s, c, s / c};
            undecided[fused][0] += !float_rounding_decided<sin_cos_float_window>(s);
            undecided[fused][1] += !float_rounding_decided<sin_cos_float_window>(c);
            undecided[fused][2] += !float_rounding_decided<tan_float_window>(s / c);
            for (int f = 0; f < 3; ++f) {
                mpfr_set_d(t, x, MPFR_RNDN);
                if (f == 0) mpfr_sin(e, t, MPFR_RNDN);
                if (f == 1) mpfr_cos(e, t, MPFR_RNDN);
                if (f == 2) mpfr_tan(e, t, MPFR_RNDN);
                worst[fused][f] = std::max(worst[fused][f], relative_error(dd<double>{got[f], 0.0}, e, t));
            }
        }
    }
    mpfr_clears(e, t, static_cast<mpfr_ptr>(nullptr));
    bool ok = true;
    for (int fused = 0; fused < 2; ++fused) {
        std::printf("float sin/cos/tan fast path, %s: reduced |y| over every float: smallest (k != 0) 2^%.2f at "
                    "%a, largest 2^%.4f; %ld random floats: max relative error sin 2^%.2f, cos 2^%.2f (bound "
                    "2^-38.3), tan 2^%.2f (bound 2^-37.3); undecided sin %ld, cos %ld, tan %ld\n",
                    fused ? "fused" : "separate", std::log2(min_y[fused]), static_cast<double>(min_at[fused]),
                    std::log2(max_y[fused]), n, std::log2(worst[fused][0]), std::log2(worst[fused][1]),
                    std::log2(worst[fused][2]), undecided[fused][0], undecided[fused][1], undecided[fused][2]);
        ok = ok && min_y[fused] >= 0x1p-36 && max_y[fused] <= 0x1.96p-5 && worst[fused][0] < std::exp2(-38.3) &&
             worst[fused][1] < std::exp2(-38.3) && worst[fused][2] < std::exp2(-37.3);
    }
    return ok ? 0 : 1;
}

// The float fast paths of atan, atan2, asin and acos (inverse_trig.hpp), separate and fused: n
// random inputs of each range (uniform over the encodings; atan2: x uniform, y/x of random
// magnitude in [2^-30, 2^30]) against MPFR, the largest relative errors each way (bounds: atan
// and atan2 2^-50.1, asin and acos 2^-40.9). Exit status 0 only if they hold.
int float_inverse_fast(long n) {
    using namespace cxform::detail;
    std::mt19937_64 g(20261222);
    double worst[2][4] = {};
    mpfr_t e, t, u;
    mpfr_inits2(200, e, t, u, static_cast<mpfr_ptr>(nullptr));
    const auto uniform = [&](float lo, float hi) {
        const std::uint32_t a = std::bit_cast<std::uint32_t>(lo), b = std::bit_cast<std::uint32_t>(hi);
        const float x = std::bit_cast<float>(a + static_cast<std::uint32_t>(g() % (b - a + 1)));
        return (g() & 1) ? -x : x;
    };
    for (long i = 0; i < n; ++i) {
        const float xa = uniform(0x1p-12f, 0x1p24f), xs = uniform(0x1p-12f, 0x1.fffffep-1f),
                    x2 = uniform(0x1p-60f, 0x1p60f),
                    y2 = static_cast<float>(x2 * std::ldexp(1.0 + static_cast<double>(g() % 1000) / 1000,
                                                            static_cast<int>(g() % 61) - 30) * ((g() & 1) ? -1 : 1));
        for (int fused = 0; fused < 2; ++fused) {
            const double got[4] = {fused ? atan_float_in_double<true>(xa) : atan_float_in_double<false>(xa),
                                   fused ? atan2_float_in_double<true>(y2, x2) : atan2_float_in_double<false>(y2, x2),
                                   fused ? asin_acos_float_in_double<true>(xs, false)
                                         : asin_acos_float_in_double<false>(xs, false),
                                   fused ? asin_acos_float_in_double<true>(xs, true)
                                         : asin_acos_float_in_double<false>(xs, true)};
            mpfr_set_flt(t, xa, MPFR_RNDN);
            mpfr_atan(e, t, MPFR_RNDN);
            worst[fused][0] = std::max(worst[fused][0], relative_error(dd<double>{got[0], 0.0}, e, t));
            mpfr_set_flt(t, y2, MPFR_RNDN);
            mpfr_set_flt(u, x2, MPFR_RNDN);
            mpfr_atan2(e, t, u, MPFR_RNDN);
            worst[fused][1] = std::max(worst[fused][1], relative_error(dd<double>{got[1], 0.0}, e, t));
            mpfr_set_flt(t, xs, MPFR_RNDN);
            mpfr_asin(e, t, MPFR_RNDN);
            worst[fused][2] = std::max(worst[fused][2], relative_error(dd<double>{got[2], 0.0}, e, t));
            mpfr_set_flt(t, xs, MPFR_RNDN);
            mpfr_acos(e, t, MPFR_RNDN);
            worst[fused][3] = std::max(worst[fused][3], relative_error(dd<double>{got[3], 0.0}, e, t));
        }
    }
    mpfr_clears(e, t, u, static_cast<mpfr_ptr>(nullptr));
    bool ok = true;
    for (int fused = 0; fused < 2; ++fused) {
        std::printf("float atan/atan2/asin/acos fast paths, %s, %ld random inputs each: max relative error atan "
                    "2^%.2f, atan2 2^%.2f (bound 2^-50.1), asin 2^%.2f, acos 2^%.2f (bound 2^-40.9)\n",
                    fused ? "fused" : "separate", n, std::log2(worst[fused][0]), std::log2(worst[fused][1]),
                    std::log2(worst[fused][2]), std::log2(worst[fused][3]));
        ok = ok && worst[fused][0] < std::exp2(-50.1) && worst[fused][1] < std::exp2(-50.1) &&
             worst[fused][2] < std::exp2(-40.9) && worst[fused][3] < std::exp2(-40.9);
    }
    return ok ? 0 : 1;
}

// Double correct rounding, measured (issue 13's proof for double): every input of the public
// hard-to-round list `dir/<fn>.wc` (CORE-MATH's; ../shared/data/worst-cases/), with -x (for
// atan2: the four sign variants and the swapped point), plus `n_random` random inputs over the
// whole range (uniform over the encodings; asin and acos over those in [-1, 1]; atan2: pairs),
// against MPFR's correctly rounded double. Prints the counts and the largest error in ulps; exit
// status 0 only if every result is correctly rounded.
int double_cr(const char* fname, const char* dir, long n_random) {
    fn f = fn::sin;
    bool known = false;
    for (int i = 0; i < 7; ++i)
        if (name(fn(i)) == fname) f = fn(i), known = true;
    if (!known) {
        std::fprintf(stderr, "math_accuracy: unknown function '%s'\n", fname);
        return 2;
    }
    long n = 0, bad = 0;
    double mx = 0;
    auto check = [&](double y, double x) {  // f(x), or atan2(y, x)
        const double got = call(f, x, y);
        const double cr = cxform_mpfr::correctly_rounded(f, x, y);
        ++n;
        if (std::bit_cast<std::uint64_t>(got) != std::bit_cast<std::uint64_t>(cr) && !(std::isnan(got) && std::isnan(cr))) {
            if (++bad <= 10)  // the first few, to stderr
                std::fprintf(stderr, "  %s(%a%s%a) = %a, correctly rounded %a\n", fname, f == fn::atan2 ? y : x,
                             f == fn::atan2 ? ", " : "", f == fn::atan2 ? x : 0.0, got, cr);
            mx = std::max(mx, cxform_mpfr::ulp_error(f, got, x, y));
        }
    };
    const std::string path = std::string(dir) + "/" + fname + ".wc";
    std::FILE* in = std::fopen(path.c_str(), "r");
    if (!in) {
        std::fprintf(stderr, "math_accuracy: cannot read %s\n", path.c_str());
        return 2;
    }
    char line[256];
    long listed = 0;
    while (std::fgets(line, sizeof line, in)) {
        if (line[0] == '#' || std::strstr(line, "snan")) continue;
        char* end = nullptr;
        const double a = std::strtod(line, &end);
        if (end == line) continue;
        ++listed;
        if (f == fn::atan2) {
            const double b = std::strtod(*end == ',' ? end + 1 : end, nullptr);
            for (double sy : {1.0, -1.0})
                for (double sx : {1.0, -1.0}) {
                    check(sy * a, sx * b);
                    check(sy * b, sx * a);
                }
        } else {
            check(0, a);
            check(0, -a);
        }
    }
    std::fclose(in);
    const long n_list = n, bad_list = bad;
    std::mt19937_64 g(20261219);
    // Half of the random inputs uniform over the encodings, half uniform in value on [-8, 8]
    // (asin, acos: [-1, 1]), where the kernels, not the limits, decide.
    const double span = f == fn::asin || f == fn::acos ? 1.0 : 8.0;
    std::uniform_real_distribution<double> value(-span, span);
    for (long i = 0; i < n_random;) {
        // asin, acos: bit 62 cleared keeps the exponent below 2^1, so x is uniform over the
        // encodings in (-2, 2); those in [-1, 1] are kept.
        const std::uint64_t mask = f == fn::asin || f == fn::acos ? 0xbfffffffffffffffull : ~0ull;
        const bool by_value = (i & 1) != 0;
        const double x = by_value ? value(g) : std::bit_cast<double>(g() & mask),
                     y = by_value ? value(g) : std::bit_cast<double>(g());
        if (!std::isfinite(x) || !std::isfinite(y) || (mask != ~0ull && !(std::fabs(x) <= 1))) continue;
        check(y, x);
        ++i;
    }
    std::printf("double %-5s: %ld listed inputs -> %ld results, %ld not correctly rounded; %ld random, %ld not "
                "correctly rounded; max %.4f ulp\n", fname, listed, n_list, bad_list, n - n_list, bad - bad_list, mx);
    return bad == 0 ? 0 : 1;
}

// Double sin, cos and tan of angles in degrees or turns, correct rounding measured: n inputs of
// each kind (uniform over the encodings; uniform in [-720, 720] units; within 20 ulps of the
// multiples of 15 degrees or 1/24 turn; tiny, down to the subnormals) against MPFR's sinu, cosu,
// tanu (no radian conversion in the reference). An exact pole is NaN in cxform and +-inf in
// MPFR: skipped. Exit status 0 only if every result is correctly rounded.
int double_cr_unit(const char* unit, long n) {
    const bool turns = std::strcmp(unit, "turn") == 0;
    const unsigned long u = turns ? 1 : 360;
    std::mt19937_64 g(20261221);
    long count = 0, bad = 0;
    for (int kind = 0; kind < 4; ++kind)
        for (long i = 0; i < n; ++i) {
            double x = 0;
            if (kind == 0) x = std::bit_cast<double>(g());
            if (kind == 1) x = std::uniform_real_distribution<double>(-720.0, 720.0)(g) / (turns ? 360.0 : 1.0);
            if (kind == 2) {
                x = static_cast<double>(static_cast<long>(g() % 97) - 48) * (turns ? 1.0 / 24 : 15.0);
                for (long j = static_cast<long>(g() % 41) - 20; j != 0; j += j < 0 ? 1 : -1)
                    x = std::nextafter(x, j < 0 ? -1e300 : 1e300);
            }
            if (kind == 3) x = std::ldexp(1.0 + static_cast<double>(g() >> 12) * 0x1p-52, -static_cast<int>(g() % 1100));
            if (!std::isfinite(x)) continue;
            const auto a = turns ? cxform::turns(x) : cxform::degrees(x);
            const double got[3] = {cxform::sin(a), cxform::cos(a), cxform::tan(a)};
            const cxform::sincos_result<double> sc = cxform::sincos(a);
            for (int f = 0; f < 3; ++f) {
                const double cr = cxform_mpfr::correctly_rounded_unit(cxform_mpfr::unit_fn(f), x, u);
                if (f == 2 && std::isinf(cr) && std::isnan(got[2])) continue;
                ++count;
                const bool ok = std::bit_cast<std::uint64_t>(got[f]) == std::bit_cast<std::uint64_t>(cr) &&
                                (f == 2 || std::bit_cast<std::uint64_t>(f == 0 ? sc.sin : sc.cos) ==
                                               std::bit_cast<std::uint64_t>(cr));
                if (!ok && bad++ < 10)
                    std::printf("  %s(%s(%a)) = %a, correctly rounded %a\n", f == 0 ? "sin" : f == 1 ? "cos" : "tan",
                                turns ? "turns" : "degrees", x, got[f], cr);
            }
        }
    std::printf("double sin, cos, tan of %s: %ld results, %ld not correctly rounded\n", turns ? "turns" : "degrees",
                count, bad);
    return bad == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 3 && std::strcmp(argv[1], "--atan2-float-error") == 0) return atan2_float_error(std::atol(argv[2]));
    if (argc == 3 && std::strcmp(argv[1], "--atan-fast-error") == 0) return atan_fast_error(std::atol(argv[2]));
    if (argc == 3 && std::strcmp(argv[1], "--trig-fast-error") == 0) return trig_fast_error(std::atol(argv[2]));
    if (argc == 3 && std::strcmp(argv[1], "--float-trig-fast") == 0) return float_trig_fast(std::atol(argv[2]));
    if (argc == 3 && std::strcmp(argv[1], "--float-inverse-fast") == 0) return float_inverse_fast(std::atol(argv[2]));
    if (argc == 4 && std::strcmp(argv[1], "--double-cr-unit") == 0 &&
        (std::strcmp(argv[2], "deg") == 0 || std::strcmp(argv[2], "turn") == 0))
        return double_cr_unit(argv[2], std::atol(argv[3]));
    if (argc == 5 && std::strcmp(argv[1], "--double-cr") == 0)
        return double_cr(argv[2], argv[3], std::atol(argv[4]));
    if (argc == 5 && std::strcmp(argv[1], "--exhaustive-float") == 0 &&
        (std::strcmp(argv[2], "sin_int") == 0 || std::strcmp(argv[2], "cos_int") == 0 ||
         std::strcmp(argv[2], "tan_int") == 0 || std::strcmp(argv[2], "atan_int") == 0 ||
         std::strcmp(argv[2], "asin_int") == 0 || std::strcmp(argv[2], "acos_int") == 0))
        return exhaustive_trig_int(argv[2], std::strtoull(argv[3], nullptr, 10), std::strtoull(argv[4], nullptr, 10));
    if (argc == 5 && std::strcmp(argv[1], "--exhaustive-float") == 0 &&
        (std::strcmp(argv[2], "deg_int") == 0 || std::strcmp(argv[2], "turn_int") == 0))
        return exhaustive_unit_int(argv[2], std::strtoull(argv[3], nullptr, 10), std::strtoull(argv[4], nullptr, 10));
    if (argc >= 3 && std::strcmp(argv[1], "--exhaustive-float") == 0 &&
        (std::strcmp(argv[2], "deg") == 0 || std::strcmp(argv[2], "turn") == 0)) {
        if (argc == 5) return exhaustive_unit(argv[2], 1, std::strtoull(argv[3], nullptr, 10), std::strtoull(argv[4], nullptr, 10));
        if (argc == 4) return exhaustive_unit(argv[2], std::strtoull(argv[3], nullptr, 10), 0, 1);  // a sweep
        return exhaustive_unit(argv[2], 1, 0, 1);
    }
    if (argc == 3 && std::strcmp(argv[1], "--exhaustive-float") == 0) return exhaustive(argv[2]);
    if (argc == 5 && std::strcmp(argv[1], "--exhaustive-float") == 0)
        return exhaustive(argv[2], 1, std::strtoull(argv[3], nullptr, 10), std::strtoull(argv[4], nullptr, 10));
    if (argc == 4 && std::strcmp(argv[1], "--float-sweep") == 0)
        return exhaustive(argv[2], std::strtoull(argv[3], nullptr, 10));
    const int samples = argc > 1 ? std::atoi(argv[1]) : 20000;
    std::printf("cxform math accuracy vs MPFR (256-bit), %d random samples per row\n", samples);
    std::printf("| fn     | type        | range         | max ulp  | mean ulp | > 0.5   | worst input\n");
    table<float>("float", samples);
    table<double>("double", samples);
    table<long double>("long double", samples);
    std::printf("\nangles vs MPFR sinu/cosu/tanu: max / mean ulp\n");
    std::printf("| type        | unit    | range          | sin | cos | tan |\n");
    angle_table<float>("float", samples);
    angle_table<double>("double", samples);
    angle_table<long double>("long double", samples);
    hard_cases<float>("float");
    hard_cases<double>("double");
    hard_cases<long double>("long double");
}
