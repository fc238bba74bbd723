// static_assert suite (GCC): GCC's constant folding of __builtin_sin, cos, tan, asin, acos, atan
// and atan2 (MPFR: correctly rounded) gives the bits of cxform's own double code, which
// math/trig.hpp and math/inverse_trig.hpp therefore leave to the builtins in constant
// expressions on GCC. Here the builtins are turned off (CXFORM_DETAIL_NO_FOLDING_BUILTINS), so
// cxform::sin is cxform's code, and both are compared, bit for bit, on: inputs where cxform's
// fast path cannot decide and its accurate path does (from tests/math_mpfr/hard_cases/), large
// ones from CORE-MATH's lists (../shared/data/worst-cases/), and 2048 regular points per function.
#define CXFORM_DETAIL_NO_FOLDING_BUILTINS 1
#include <cxform/math.hpp>

#include <bit>
#include <cstddef>
#include <cstdint>

#if defined(__GNUC__) && !defined(__clang__)
namespace {

constexpr double sin_accurate_inputs[] = {
    0x1.005023d32fee5p+1, 0x1.039d88c480fccp-22, 0x1.062e42962e97cp-4, 0x1.093026e62d889p+1,
    0x1.0c907e3aeb72cp-2, 0x1.0f762971a1cfcp-13, 0x1.1240f1d37abd6p-14, 0x1.159ac70d764a8p-20,
    0x1.184a0aa58191fp-24, 0x1.1acbd0dc6d5c2p-1, 0x1.1e02cffedca63p-22, 0x1.21deffc5e2111p-2,
    0x1.23c6e8b864e2bp-14, 0x1.27102b6def321p-8, 0x1.2ae17e3001e63p-9, 0x1.2deeb2bb7fb7bp-23,
    0x1.3042c68b30203p-15, 0x1.3202fc34125edp-3, 0x1.34b19761f1f4bp+0, 0x1.3905b4a6d76dp-23,
    0x1.3b1f138b7d45bp-13, 0x1.3ea832c1ab128p-4, 0x1.417c85e64df2ap-22, 0x1.451d912fcd9f4p-17,
};
constexpr double cos_accurate_inputs[] = {
    0x1.0009effd4bedap-12, 0x1.0346a25a58d14p-20, 0x1.063c902c7efddp-7, 0x1.08d8dd3b1d9adp-23,
    0x1.0b99ca1f1a3a9p-16, 0x1.0e1d3ff0d689fp-10, 0x1.0fb3ca5264e51p-8, 0x1.12b8d27bbb801p-16,
    0x1.1587ffe289232p-16, 0x1.19ee501ca2ed8p-4, 0x1.1d3bd4c2d25bbp-6, 0x1.1f7ef6ffd562p+0,
    0x1.22aabfda0128bp-8, 0x1.2542754b8d66dp-6, 0x1.28954946ed8fcp-14, 0x1.2b63f2b841a49p-17,
    0x1.2dacf636e1032p-1, 0x1.3035e0474fff7p-22, 0x1.34363b3a0a6e9p-15, 0x1.38a17a50ca203p-19,
    0x1.3b8aa628d15c5p-18, 0x1.3e4eabac265fcp-13, 0x1.415503b361585p-14, 0x1.439d2cfa5fd75p-19,
};
constexpr double tan_accurate_inputs[] = {
    0x1.0004b89dcb553p-11, 0x1.01c9e4491e49p-6, 0x1.038d7f78e9a81p-7, 0x1.05801caaef5eap-7,
    0x1.07ab3a02f73c2p-4, 0x1.09ac2e861df5ep-4, 0x1.0a402fcc7929dp-25, 0x1.0be050cef9121p-17,
    0x1.0df17046afb6dp-4, 0x1.0ff1dda8e37e3p+0, 0x1.11a44d4f48d74p-6, 0x1.150cd90b323fep-8,
    0x1.16aa4b4fcb505p-18, 0x1.19751a7126bp-20, 0x1.1b7c32a905b2ep-21, 0x1.1dbe2d528229bp-7,
    0x1.1f987a000f39cp-2, 0x1.229784ff7ae81p-4, 0x1.25f9e3f0e3059p-4, 0x1.2859e0d538dc4p-16,
    0x1.2af79aaf83d6bp-16, 0x1.2dbacb6dbc8ebp-8, 0x1.3028484e1f16ap-11, 0x1.336f833e9413dp-12,
};
constexpr double asin_accurate_inputs[] = {
    0x1.7137449123e7fp-26, -0x1.7137449123e7fp-26, 0x1.7137449123e86p-26, -0x1.7137449123e86p-26,
    0x1.7137449123e8dp-26, -0x1.7137449123e8dp-26, 0x1.7137449123e94p-26, -0x1.7137449123e94p-26,
    0x1.7137449123e9bp-26, -0x1.7137449123e9bp-26, 0x1.7137449123ea2p-26, -0x1.7137449123ea2p-26,
    0x1.7137449123ea9p-26, -0x1.7137449123ea9p-26, 0x1.7137449123ebp-26, -0x1.7137449123ebp-26,
    0x1.7137449123eb7p-26, -0x1.7137449123eb7p-26, 0x1.7137449123ebep-26, -0x1.7137449123ebep-26,
    0x1.7137449123ec5p-26, -0x1.7137449123ec5p-26, 0x1.7137449123eccp-26, -0x1.7137449123eccp-26,
};
constexpr double acos_accurate_inputs[] = {
    0x1.c15aa293be744p-1, 0x1.edf0749f8c79cp-1, 0x1.fd2fc398ee733p-1, 0x1.ff9cd30816b5bp-1,
    0x1.ffedafc1338cap-1, 0x1.fffd345d09389p-1, 0x1.ffffb75c4d388p-1, 0x1.fffff3634acd6p-1,
    0x1.fffffe305b72ap-1, 0x1.ffffffc5f5121p-1, 0x1.fffffff3a0eabp-1, 0x1.fffffffe218d3p-1,
    -0x1.66860ed578e04p-2, 0x1.0c953231a6263p-26, 0x1.0c953d71a6263p-26, 0x1.0c9548b1a6263p-26,
    0x1.771540131a5ap-22, 0x1.6510e9f38d144p-21, 0x1.ad436b25c5cf7p-20, 0x1.d72b7de2df244p-19,
    0x1.e366be3c0d241p-16, 0x1.4260e1d717d15p-14, 0x1.6b0efca3109aap-13, 0x1.1ef82c206a04cp-10,
};
constexpr double atan_accurate_inputs[] = {
    0x1.000321dec01a8p-10, -0x1.000321dec01a8p-10, 0x1.002a1bf91d1aep+2, -0x1.002a1bf91d1aep+2,
    0x1.0071c365ee095p-10, -0x1.0071c365ee095p-10, 0x1.0098a695ebab1p-4, -0x1.0098a695ebab1p-4,
    0x1.00b36bdbd28c6p+12, -0x1.00b36bdbd28c6p+12, 0x1.00e60fc5197a9p+5, -0x1.00e60fc5197a9p+5,
    0x1.010996c1eb474p-21, -0x1.010996c1eb474p-21, 0x1.014a892ddba91p-15, -0x1.014a892ddba91p-15,
    0x1.017063346e1c5p+1, -0x1.017063346e1c5p+1, 0x1.0190c97fbc8bdp+42, -0x1.0190c97fbc8bdp+42,
    0x1.020e6d3f875bcp-20, -0x1.020e6d3f875bcp-20, 0x1.02355f5dccedbp+0, -0x1.02355f5dccedbp+0,
};
struct point {
    double y, x;
};
constexpr point atan2_accurate_inputs[] = {
    {0x1.49343d4e26bb6p+53, 0x1.d786165a1b544p+51}, {-0x1.49343d4e26bb6p+53, 0x1.d786165a1b544p+51},
    {0x1.4d4738e791002p+55, 0x1.189713441b2c9p+52}, {-0x1.4d4738e791002p+55, 0x1.189713441b2c9p+52},
    {0x1.3a8e56f4cdc2ap+61, 0x1.349e6e6c87897p+52}, {-0x1.3a8e56f4cdc2ap+61, 0x1.349e6e6c87897p+52},
    {0x1.a5620be00308ep+56, 0x1.53ab3665096b9p+52}, {-0x1.a5620be00308ep+56, 0x1.53ab3665096b9p+52},
    {0x1.e20a00feeb51ep+54, 0x1.30e170b66d49p+52}, {-0x1.e20a00feeb51ep+54, 0x1.30e170b66d49p+52},
    {0x1.664717269cafbp+63, 0x1.6c6fe3a02b34p+52}, {-0x1.664717269cafbp+63, 0x1.6c6fe3a02b34p+52},
    {0x1.f04c90deb4981p+63, 0x1.c9d4a77b99772p+53}, {-0x1.f04c90deb4981p+63, 0x1.c9d4a77b99772p+53},
    {0x1.9b0906387d4d1p+84, 0x1.f9d22173c810ap+52}, {-0x1.9b0906387d4d1p+84, 0x1.f9d22173c810ap+52},
    {0x1.ca0a2aeb08a14p+66, 0x1.db35a776352a9p+52}, {-0x1.ca0a2aeb08a14p+66, 0x1.db35a776352a9p+52},
    {0x1.3bbccf467bba8p+60, 0x1.ba43cded4f6b4p+50}, {-0x1.3bbccf467bba8p+60, 0x1.ba43cded4f6b4p+50},
    {0x1.5d73c861b73cbp+82, 0x1.304ce286c9a71p+53}, {-0x1.5d73c861b73cbp+82, 0x1.304ce286c9a71p+53},
    {0x1.8a63afecb7f4p+50, 0x1.38ec6ee33a5b8p+49}, {-0x1.8a63afecb7f4p+50, 0x1.38ec6ee33a5b8p+49},
};
constexpr double huge_inputs[] = {
    0x1.63f6ee4484cd2p+1021, 0x1.2dd92f12119a2p+1021, 0x1.9a018e4d34159p+1021, 0x1.bb1e60e089619p+1021, 0x1.5cba89af1f855p+52, 0x1.508ecb38f52f9p+52,
    0x1.8577cec54ab8p+53, 0x1.56a4aa740a5a7p+53, 0x1.12f3cd60b4bcdp+307, 0x1.320e91df0cac4p+819, 0x1.f76caea07b5acp+947, 0x1.e513b73c968ffp+562,
};

constexpr bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

enum class which { sin, cos, tan, asin, acos, atan };
constexpr bool agrees(which f, double x) {
    switch (f) {
        case which::sin: return same(cxform::sin(x), __builtin_sin(x)) && same(cxform::sincos(x).sin, __builtin_sin(x));
        case which::cos: return same(cxform::cos(x), __builtin_cos(x)) && same(cxform::sincos(x).cos, __builtin_cos(x));
        case which::tan: return same(cxform::tan(x), __builtin_tan(x));
        case which::asin: return same(cxform::asin(x), __builtin_asin(x));
        case which::acos: return same(cxform::acos(x), __builtin_acos(x));
        default: return same(cxform::atan(x), __builtin_atan(x));
    }
}
// -1 if every input agrees (and its negation), else the index of the first that does not.
template <std::size_t N>
constexpr int first_disagreement(which f, const double (&x)[N]) {
    for (std::size_t i = 0; i < N; ++i)
        if (!agrees(f, x[i]) || !agrees(f, -x[i])) return static_cast<int>(i);
    return -1;
}
// The grid: [-8, 8] for sin, cos, tan, atan; [-1, 1] for asin, acos.
constexpr int first_disagreement_on_grid(which f) {
    const double scale = f == which::asin || f == which::acos ? 0.125 : 1.0;
    for (int i = 0; i < 2048; ++i)
        if (!agrees(f, scale * (-8.0 + i * (16.0 / 2048) + 0x1p-40 * i))) return i;
    return -1;
}
template <std::size_t N>
constexpr int first_atan2_disagreement(const point (&p)[N]) {
    for (std::size_t i = 0; i < N; ++i)
        if (!same(cxform::atan2(p[i].y, p[i].x), __builtin_atan2(p[i].y, p[i].x))) return static_cast<int>(i);
    return -1;
}
// atan2 on a 64 x 32 grid of points over all four quadrants, at several scales.
constexpr int first_atan2_disagreement_on_grid() {
    for (int i = 0; i < 64; ++i)
        for (int j = 0; j < 32; ++j) {
            const double y = (i - 31.5) * (1.0 + 0x1p-37 * i), x = (j - 15.75) * 0x1p-3 * (1 << (j % 8));
            if (!same(cxform::atan2(y, x), __builtin_atan2(y, x))) return i * 32 + j;
        }
    return -1;
}

static_assert(first_disagreement(which::sin, sin_accurate_inputs) == -1);
static_assert(first_disagreement(which::cos, cos_accurate_inputs) == -1);
static_assert(first_disagreement(which::tan, tan_accurate_inputs) == -1);
static_assert(first_disagreement(which::sin, huge_inputs) == -1);
static_assert(first_disagreement(which::cos, huge_inputs) == -1);
static_assert(first_disagreement(which::tan, huge_inputs) == -1);
static_assert(first_disagreement_on_grid(which::sin) == -1);
static_assert(first_disagreement_on_grid(which::cos) == -1);
static_assert(first_disagreement_on_grid(which::tan) == -1);
static_assert(first_disagreement(which::asin, asin_accurate_inputs) == -1);
static_assert(first_disagreement(which::acos, acos_accurate_inputs) == -1);
static_assert(first_disagreement(which::atan, atan_accurate_inputs) == -1);
static_assert(first_atan2_disagreement(atan2_accurate_inputs) == -1);
static_assert(first_disagreement(which::atan, huge_inputs) == -1);
static_assert(first_disagreement_on_grid(which::asin) == -1);
static_assert(first_disagreement_on_grid(which::acos) == -1);
static_assert(first_disagreement_on_grid(which::atan) == -1);
static_assert(first_atan2_disagreement_on_grid() == -1);

}  // namespace
#else
// Clang does not fold the builtins in constant expressions: nothing to compare.
static_assert(CXFORM_DETAIL_NO_FOLDING_BUILTINS == 1);
#endif
