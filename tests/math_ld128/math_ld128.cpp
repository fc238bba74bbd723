// cxform's binary128 long double math against MPFR's correctly rounded results (sweep.txt,
// generated on the host by tools/mpfr_reference/gen_ld128.cpp), at run time on the target. Each
// line is `fn x y r d`: r = f(x) rounded to 113 bits, d = (exact - r) / ulp(r), so the error of
// cxform's result g is |(g - r) / ulp(r) - d| ulps. Fails above 1 ulp (sqrt: above 0.5).
#include <cxform/angle.hpp>
#include <cxform/math.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#if defined(__LDBL_MANT_DIG__) && __LDBL_MANT_DIG__ == 113
namespace {

const char* const names[] = {"sin",  "cos",  "tan",  "asin", "acos", "atan", "atan2",
                             "sqrt", "sind", "cosd", "tand", "sint", "cost", "tant"};
constexpr int nfn = 14;

long double launder(long double x) {
    volatile long double v = x;
    return v;
}

long double eval(int f, long double x, long double y) {
    x = launder(x);
    y = launder(y);
    switch (f) {
        case 0: return cxform::sin(x);
        case 1: return cxform::cos(x);
        case 2: return cxform::tan(x);
        case 3: return cxform::asin(x);
        case 4: return cxform::acos(x);
        case 5: return cxform::atan(x);
        case 6: return cxform::atan2(y, x);
        case 7: return cxform::sqrt(x);
        case 8: return cxform::sin(cxform::degrees(x));
        case 9: return cxform::cos(cxform::degrees(x));
        case 10: return cxform::tan(cxform::degrees(x));
        case 11: return cxform::sin(cxform::turns(x));
        case 12: return cxform::cos(cxform::turns(x));
        default: return cxform::tan(cxform::turns(x));
    }
}

// ulp of r as MPFR's generator measures it: 2^(ilogb(r) - 112), at least 2^-16494.
long double ulp(long double r) {
    if (r == 0.0L) return std::ldexp(1.0L, -16494);
    int e = std::ilogb(r);
    if (e < -16382) e = -16382;
    return std::ldexp(1.0L, e - 112);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s sweep.txt\n", argv[0]);
        return 2;
    }
    std::FILE* in = std::fopen(argv[1], "r");
    if (!in) {
        std::fprintf(stderr, "cannot open %s\n", argv[1]);
        return 2;
    }
    double max_err[nfn] = {}, sum[nfn] = {};
    long count[nfn] = {}, above_half[nfn] = {}, bad[nfn] = {};
    char line[512];
    while (std::fgets(line, sizeof line, in)) {
        if (line[0] == '#') continue;
        char name[16], xs[80], ys[80], rs[80];
        double d = 0;
        if (std::sscanf(line, "%15s %79s %79s %79s %lf", name, xs, ys, rs, &d) != 5) continue;
        int f = 0;
        while (f < nfn && std::strcmp(names[f], name) != 0) ++f;
        if (f == nfn) continue;
        const long double x = std::strtold(xs, nullptr);
        const long double y = ys[0] == '-' && ys[1] == 0 ? 1.0L : std::strtold(ys, nullptr);
        const long double r = std::strtold(rs, nullptr);
        const long double g = eval(f, x, y);
        double err = 0;
        if (std::isnan(g) || std::isinf(g) || std::isnan(r) || std::isinf(r)) {
            err = (std::isnan(g) && std::isnan(r)) || g == r ? 0.0 : 1e30;
        } else {
            err = std::fabs(static_cast<double>((g - r) / ulp(r)) - d);
        }
        ++count[f];
        sum[f] += err;
        if (err > max_err[f]) max_err[f] = err;
        if (err > 0.5) ++above_half[f];
        if (err > (f == 7 ? 0.5 : 1.0)) {
            ++bad[f];
            if (bad[f] <= 5)
                std::printf("FAIL %s x = %La y = %La: got %La, want %La (%.3f ulp)\n", name, x, y, g,
                            r, err);
        }
    }
    std::fclose(in);
    long total_bad = 0, total = 0;
    std::printf("binary128 long double against MPFR (113-bit correctly rounded)\n");
    std::printf("%-6s %7s %9s %9s %8s\n", "fn", "inputs", "max ulp", "mean ulp", "> 0.5");
    for (int f = 0; f < nfn; ++f) {
        std::printf("%-6s %7ld %9.4f %9.4f %8ld\n", names[f], count[f], max_err[f],
                    count[f] ? sum[f] / static_cast<double>(count[f]) : 0.0, above_half[f]);
        total_bad += bad[f];
        total += count[f];
    }
    std::printf("%ld inputs, %ld beyond the bound\n", total, total_bad);
    return total_bad == 0 && total > 0 ? 0 : 1;
}
#else
int main() {
    std::printf("skipped: long double is not IEEE binary128 on this target\n");
    return 77;
}
#endif
