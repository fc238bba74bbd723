// static_assert suite (GCC): GCC's constant folding of __builtin_sin, __builtin_cos and
// __builtin_tan (MPFR: correctly rounded) gives the bits of cxform's own double code, which
// math/trig.hpp therefore leaves to the builtins in constant expressions on GCC. Here the
// builtins are turned off (CXFORM_DETAIL_NO_FOLDING_BUILTINS), so cxform::sin is cxform's code,
// and both are compared, bit for bit, on: inputs where cxform's fast path cannot decide and its
// accurate path does (from tests/math_mpfr/hard_cases/), large ones from CORE-MATH's lists
// (../shared/data/worst-cases/), and 2048 regular points per function.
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
constexpr double huge_inputs[] = {
    0x1.63f6ee4484cd2p+1021, 0x1.2dd92f12119a2p+1021, 0x1.9a018e4d34159p+1021, 0x1.bb1e60e089619p+1021, 0x1.5cba89af1f855p+52, 0x1.508ecb38f52f9p+52,
    0x1.8577cec54ab8p+53, 0x1.56a4aa740a5a7p+53, 0x1.12f3cd60b4bcdp+307, 0x1.320e91df0cac4p+819, 0x1.f76caea07b5acp+947, 0x1.e513b73c968ffp+562,
};

constexpr bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

enum class which { sin, cos, tan };
constexpr bool agrees(which f, double x) {
    switch (f) {
        case which::sin: return same(cxform::sin(x), __builtin_sin(x)) && same(cxform::sincos(x).sin, __builtin_sin(x));
        case which::cos: return same(cxform::cos(x), __builtin_cos(x)) && same(cxform::sincos(x).cos, __builtin_cos(x));
        default: return same(cxform::tan(x), __builtin_tan(x));
    }
}
// -1 if every input agrees (and its negation), else the index of the first that does not.
template <std::size_t N>
constexpr int first_disagreement(which f, const double (&x)[N]) {
    for (std::size_t i = 0; i < N; ++i)
        if (!agrees(f, x[i]) || !agrees(f, -x[i])) return static_cast<int>(i);
    return -1;
}
constexpr int first_disagreement_on_grid(which f) {
    for (int i = 0; i < 2048; ++i)
        if (!agrees(f, -8.0 + i * (16.0 / 2048) + 0x1p-40 * i)) return i;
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

}  // namespace
#else
// Clang does not fold the builtins in constant expressions: nothing to compare.
static_assert(CXFORM_DETAIL_NO_FOLDING_BUILTINS == 1);
#endif
