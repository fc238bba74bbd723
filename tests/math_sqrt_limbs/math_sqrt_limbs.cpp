// sqrt(long double) with the two-limb word forced (CXFORM_DETAIL_SQRT_LIMBS: the path of targets
// without __int128), against the C library's sqrtl (correctly rounded, IEEE) on random inputs
// over the whole range, and compile-time values equal to run-time ones.
#define CXFORM_DETAIL_SQRT_LIMBS 1
#include <cxform/math.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>

namespace {
constexpr long double ct[] = {cxform::sqrt(2.0L), cxform::sqrt(3.0e-4000L), cxform::sqrt(0.75L),
                              cxform::sqrt((std::numeric_limits<long double>::max)()),
                              cxform::sqrt(std::numeric_limits<long double>::denorm_min())};
constexpr long double ct_in[] = {2.0L, 3.0e-4000L, 0.75L, (std::numeric_limits<long double>::max)(),
                                 std::numeric_limits<long double>::denorm_min()};
static_assert(ct[0] * ct[0] > 1.99L && ct[0] * ct[0] < 2.01L);

bool same(long double a, long double b) {
    return std::memcmp(&a, &b, std::numeric_limits<long double>::digits == 64 ? 10 : sizeof a) == 0;
}
}  // namespace

int main() {
    std::uint64_t s = 0x9e3779b97f4a7c15u;
    auto next = [&s] {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        return s;
    };
    constexpr int emax = std::numeric_limits<long double>::max_exponent;
    constexpr int span = emax - std::numeric_limits<long double>::min_exponent +
                         std::numeric_limits<long double>::digits;
    long bad = 0;
    for (int i = 0; i < 200000; ++i) {
        const long double m = 1.0L + static_cast<long double>(next() >> 1) * 0x1p-63L +
                              static_cast<long double>(next() >> 1) * 0x1p-126L;
        const int e = static_cast<int>(next() % static_cast<std::uint64_t>(span)) - (span - emax);
        volatile long double vx = std::ldexp(m, e);
        const long double x = vx;
        if (!(x > 0.0L) || !(x <= (std::numeric_limits<long double>::max)())) continue;
        const long double got = cxform::sqrt(x), want = std::sqrt(x);
        if (!same(got, want) && bad++ < 5)
            std::printf("sqrt(%La): got %La, want %La\n", x, got, want);
    }
    for (std::size_t i = 0; i < sizeof ct / sizeof ct[0]; ++i) {
        volatile long double vx = ct_in[i];
        if (!same(cxform::sqrt(static_cast<long double>(vx)), ct[i])) {
            std::printf("compile time != run time for sqrt(%La)\n", ct_in[i]);
            ++bad;
        }
    }
    std::printf("sqrt(long double), two-limb midpoint test: %ld differences from sqrtl\n", bad);
    return bad == 0 ? 0 : 1;
}
