// Built with -O2 -ffast-math and CXFORM_ACCEPT_FP_DIFFERENCES: the bits may differ from the
// constant evaluator's, but every call returns and finite inputs give the right results. An
// infinite input reaches cxform's special-value path (recognised by its encoding) and returns;
// what it returns is up to the compiler under -ffast-math (Clang 19 does not keep the NaN).
#include <cxform/cxform.hpp>

#include <cstdio>
#include <cstring>

namespace {
// From and to the encoding: no infinity() or NaN literal, which Clang 19 calls undefined
// under -ffast-math.
double from_bits(unsigned long long b) {
    double x;
    std::memcpy(&x, &b, sizeof x);
    return x;
}
bool nan_bits(double x) {
    unsigned long long b;
    std::memcpy(&b, &x, sizeof b);
    return (b & 0x7fffffffffffffffull) > 0x7ff0000000000000ull;
}
}  // namespace

int main(int argc, char**) {
    volatile double x = 0.3 * argc, two = 2.0 * argc, thirty = 30.0 * argc, big = 3e5 * argc,
                    inf = from_bits(0x7ff0000000000000ull);
    using namespace cxform;
    const double s = cxform::sin(degrees(double(x)));
    // Radians, through the table kernel (|x| <= pi/4) and Cody–Waite: GCC's -fassociative-math
    // folds a rounding-to-integer sum there unless it is written otherwise (fp.hpp,
    // CXFORM_DETAIL_NEAREST_INTEGER). MPFR's values; a few ulps are allowed here.
    auto near = [](double got, double want) { return got - want < 1e-14 && want - got < 1e-14; };
    const bool radians_ok = near(cxform::sin(double(x)), 0.29552020666133955) &&
                            near(cxform::sin(double(two)), 0.9092974268256817) &&
                            near(cxform::cos(double(two)), -0.4161468365471424) &&
                            near(cxform::tan(double(thirty)), -6.405331196646276) &&
                            near(cxform::sin(double(big)), 0.10706364941313236);
    const double a = cxform::atan2(double(x), 1.0), q = cxform::asin(double(x));
    const auto r = rotation(normalize(vec3d{double(x), 1.0, 2.0}), degrees(double(x) * 100));
    const double n = cxform::sin(double(inf));  // returns (NaN without fast-math)
    const bool ok = s > 0.005 && s < 0.006 && a > 0.29 && a < 0.30 && q > 0.30 && q < 0.31 &&
                    r[0][0] > -1.0 && r[0][0] < 1.0 && radians_ok;
    std::printf("fast-math opt-in: sin(0.3 deg) = %.17g, sin(inf) is %s: %s\n", s,
                nan_bits(n) ? "NaN" : "not NaN", ok ? "ok" : "WRONG");
    return ok ? 0 : 1;
}
