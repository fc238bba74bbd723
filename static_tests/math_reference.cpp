// static_assert suite: cxform's math at compile time against correctly rounded values computed
// offline with MPFR (static_tests/data/math_reference.inc, from tools/mpfr_reference/).
// Every point must be within 1 ulp (sqrt: exact); the first failing index is reported.
#include <cxform/approx.hpp>
#include <cxform/math.hpp>

#include "data/math_reference.hpp"

namespace {

using namespace cxform_reference;

// -1 when every point is within tolerance, else the index of the first that is not.
template <class T, std::size_t N>
constexpr int first_failure(const ref<T> (&table)[N]) {
    for (std::size_t i = 0; i < N; ++i) {
        const auto& e = table[i];
        const std::uint64_t tol = e.f == ref_fn::sqrt ? 0 : 1;
        if (!cxform::within_ulps(eval(e.f, e.x, e.y), e.r, tol)) return static_cast<int>(i);
    }
    return -1;
}

static_assert(sizeof(double_points) / sizeof(double_points[0]) > 200);
static_assert(first_failure(double_points) == -1);
static_assert(first_failure(float_points) == -1);
#if CXFORM_LONG_DOUBLE_MATH
static_assert(first_failure(long_double_points) == -1);
#endif

// The hardest double for reduction: 6381956970095103 * 2^797 is within 2^-61 of a multiple of pi/2.
static_assert(cxform::cos(0x1.6ac5b262ca1ffp+849) == -0x1.14ae72e6ba22fp-61);
static_assert(cxform::sin(0x1.6ac5b262ca1ffp+849) == 1.0);

}  // namespace
