// Static tests for <cxform/fixed.hpp>: the scalar model, saturation, CMSIS-DSP truncation, and the
// wide-accumulator products, each against raw integers worked out by hand or by independent
// integer arithmetic (never by the code under test).
#include <cxform/fixed.hpp>
#include <cxform/mat.hpp>  // the dense products of fixed values (generic, exact accumulator)
#include <cxform/vec.hpp>

#include <cstdint>
#include <limits>
#include <type_traits>

using namespace cxform;

namespace {

constexpr q15 r15(std::int32_t raw) { return q15::from_raw(static_cast<std::int16_t>(raw)); }
constexpr q31 r31(std::int64_t raw) { return q31::from_raw(static_cast<std::int32_t>(raw)); }

// Independent reference for a wide-accumulator product: floor(sum / 2^F) clamped, in plain
// 64-bit integers (q15 only: every partial sum is far below 2^63).
template <std::size_t N>
constexpr std::int64_t ref_dot15(const std::int64_t (&a)[N], const std::int64_t (&b)[N]) {
    std::int64_t s = 0;
    for (std::size_t i = 0; i < N; ++i) s += a[i] * b[i];
    // floor division by 2^15 written with / and a correction, not with the shift under test
    std::int64_t q = s / 32768;
    if (s % 32768 != 0 && s < 0) --q;
    return q > 32767 ? 32767 : q < -32768 ? -32768 : q;
}

}  // namespace

// --- the scalar model ------------------------------------------------------------------------
static_assert(scalar<q15> && scalar<q31> && scalar<q16_16>);
static_assert(!field_scalar<q15>, "no division: normalize/inverse must not accept fixed");
static_assert(sizeof(q15) == 2 && sizeof(q31) == 4 && sizeof(q16_16) == 4);
static_assert(std::is_trivially_copyable_v<q15> && std::is_standard_layout_v<q15>);
static_assert(std::is_same_v<q15::rep, std::int16_t> && q15::frac_bits == 15);
static_assert(std::is_same_v<q31::rep, std::int32_t> && q31::frac_bits == 31);
static_assert(std::is_same_v<q16_16::rep, std::int32_t> && q16_16::frac_bits == 16);
static_assert(is_fixed_v<q15> && !is_fixed_v<double>);
static_assert(!std::is_convertible_v<double, q15> && !std::is_convertible_v<int, q15>,
              "conversions are explicit");
static_assert(!std::is_convertible_v<q15, double>);

// --- construction ----------------------------------------------------------------------------
static_assert(q15().raw() == 0 && q15(0).raw() == 0);
static_assert(q15(1).raw() == 32767, "q15 has no +1: T(1) saturates to 0x7FFF");
static_assert(q31(1).raw() == 2147483647, "q31 has no +1: T(1) saturates to 0x7FFFFFFF");
static_assert(q15(-1).raw() == -32768 && q31(-1).raw() == std::numeric_limits<std::int32_t>::min());
static_assert(q16_16(1).raw() == 65536 && q16_16(-3).raw() == -3 * 65536);
static_assert(q16_16(40000).raw() == std::numeric_limits<std::int32_t>::max());
static_assert(q16_16(-40000).raw() == std::numeric_limits<std::int32_t>::min());
static_assert(q16_16(std::numeric_limits<long long>::max()) == q16_16::max());
// Unsigned values above INT64_MAX saturate to max() (they used to wrap negative first).
static_assert(q16_16(std::numeric_limits<std::uint64_t>::max()) == q16_16::max());
static_assert(q15(std::uint64_t(1) << 63).raw() == 32767 && q31(std::uint64_t(1) << 63) == q31::max());
static_assert(q16_16((std::uint64_t(1) << 63) - 1) == q16_16::max());
static_assert(q16_16(std::uint64_t(3)).raw() == 3 * 65536 && q16_16(std::uint32_t(0xFFFFFFFFu)) == q16_16::max());
static_assert(q16_16(std::numeric_limits<long long>::min()) == q16_16::lowest());
static_assert(q15(true).raw() == 32767 && q16_16(false).raw() == 0 && q16_16('\x02').raw() == 2 * 65536);
static_assert(q15(0.5).raw() == 16384 && q15(-0.5f).raw() == -16384);
static_assert(q15::max().raw() == 32767 && q15::lowest().raw() == -32768 && q15::epsilon().raw() == 1);
static_assert(std::numeric_limits<q15>::max() == q15::max() && std::numeric_limits<q15>::is_exact);
static_assert(!std::numeric_limits<q31>::has_infinity && !std::numeric_limits<q31>::has_quiet_NaN);
static_assert(static_cast<double>(q15::lowest()) == -1.0);
static_assert(static_cast<double>(q15::max()) == 32767.0 / 32768.0);
static_assert(static_cast<double>(q16_16::from_raw(-98304)) == -1.5);

// --- + − and unary −: exact in range, saturated outside --------------------------------------
static_assert(q15(0.5) + q15(0.25) == q15(0.75));
static_assert(q15(0.25) - q15(0.5) == q15(-0.25));
static_assert(q15::max() + q15::epsilon() == q15::max());
static_assert(q15(0.75) + q15(0.75) == q15::max());
static_assert(q15::lowest() - q15::epsilon() == q15::lowest());
static_assert(q15(-0.75) - q15(0.75) == q15::lowest());
static_assert(-q15::lowest() == q15::max(), "−(−1) saturates, like __QSUB16(0, x)");
static_assert(-q15::max() == r15(-32767));
static_assert(q31::max() + q31::max() == q31::max() && q31::lowest() + q31::lowest() == q31::lowest());
static_assert(-q31::lowest() == q31::max());
static_assert(q16_16(30000) + q16_16(30000) == q16_16::max());
static_assert([] {
    q15 a(0.5);
    a += q15(0.25);
    a -= q15(0.125);
    a *= q15(0.5);
    return a == q15(0.3125);
}());

// --- * : (a * b) >> F, i.e. truncation toward −∞, then saturation (arm_mult_q15) --------------
static_assert(q15(0.5) * q15(0.5) == q15(0.25), "exact products stay exact");
static_assert((r15(1) * r15(16384)).raw() == 0, "1 * 16384 / 32768 = 0.5 → 0");
static_assert((r15(-1) * r15(16384)).raw() == -1, "−0.5 ulp → −1: toward −∞, not toward zero");
static_assert((r15(3) * r15(-16384)).raw() == -2, "−1.5 ulp → −2");
static_assert((r15(32767) * r15(32767)).raw() == 32766, "1073676289 >> 15 = 32766.000030...");
static_assert((r15(-32768) * r15(32767)).raw() == -32767);
static_assert(q15::lowest() * q15::lowest() == q15::max(), "the only saturating q15 product");
static_assert(q31::lowest() * q31::lowest() == q31::max());
static_assert((r31(-1) * r31(1073741824)).raw() == -1, "q31: floor too (CMSIS's M0 path)");
static_assert((r31(2147483647) * r31(2147483647)).raw() == 2147483646);
static_assert(q16_16(2.5) * q16_16(-1.5) == q16_16(-3.75));
static_assert(q16_16(300) * q16_16(300) == q16_16::max());
static_assert(q16_16(-300) * q16_16(300) == q16_16::lowest());

// --- wide-accumulator dot and products: one truncation, one saturation -----------------------
// dot of (0.5, 0.5, 0.5)·(0.75, 0.75, 0.75) = 1.125: saturates once, at the end.
static_assert(dot(vec<q15, 3>{q15(0.5), q15(0.5), q15(0.5)},
                  vec<q15, 3>{q15(0.75), q15(0.75), q15(0.75)}) == q15::max());
// (0.75)² + (0.75)² − (0.75)²... with an intermediate sum above 1 that is not saturated:
// 0.5625 + 0.5625 − 0.5625 = 0.5625 exactly (the element-wise generic dot would give 0.4375+).
static_assert(dot(vec<q15, 3>{q15(0.75), q15(0.75), q15(0.75)},
                  vec<q15, 3>{q15(0.75), q15(0.75), q15(-0.75)}) == q15(0.5625));
// Sub-ulp products add up before the single truncation: 3 × (1/2 ulp) = 1.5 ulp → 1 ulp
// (per-product truncation would give 0).
static_assert(dot(vec<q15, 3>{r15(1), r15(1), r15(1)},
                  vec<q15, 3>{r15(16384), r15(16384), r15(16384)}) == r15(1));
static_assert(dot(vec<q15, 3>{r15(-1), r15(-1), r15(-1)},
                  vec<q15, 3>{r15(16384), r15(16384), r15(16384)}) == r15(-2));
// q31: (+1)(+1) + (+1)(+1) + (−1)(+1) overflows a plain 64-bit accumulator of 2.62 products
// half way; the split accumulator keeps it exact: ≈ 1 → saturates to max, no wrap-around.
static_assert(dot(vec<q31, 3>{q31::lowest(), q31::lowest(), q31::lowest()},
                  vec<q31, 3>{q31::lowest(), q31::lowest(), -q31::lowest()}) ==
              r31(2147483647) /* 2^62 + 2^62 − (2^62 − 2^31) over 2^31 → saturated */);
static_assert(dot(vec<q31, 2>{r31(-1), r31(-1)}, vec<q31, 2>{r31(1), r31(1)}) == r31(-1));
static_assert(dot(vec<q31, 4>{r31(1), r31(1), r31(1), r31(1)},
                  vec<q31, 4>{r31(1 << 29), r31(1 << 29), r31(1 << 29), r31(1 << 29)}) == r31(1));

constexpr mat<q15, 3, 3> m15{{{r15(1000), r15(-2000), r15(3000)},
                              {r15(-4000), r15(5000), r15(-6000)},
                              {r15(7000), r15(-8000), r15(9000)}}};
constexpr vec<q15, 3> v15{r15(30000), r15(-20000), r15(10000)};
constexpr std::int64_t col0[3] = {1000, -4000, 7000}, col1[3] = {-2000, 5000, -8000},
                       col2[3] = {3000, -6000, 9000}, vraw[3] = {30000, -20000, 10000};
constexpr std::int64_t row0[3] = {1000, -2000, 3000}, row1[3] = {-4000, 5000, -6000},
                       row2[3] = {7000, -8000, 9000};
static_assert((v15 * m15)[0].raw() == ref_dot15(vraw, col0));
static_assert((v15 * m15)[1].raw() == ref_dot15(vraw, col1));
static_assert((v15 * m15)[2].raw() == ref_dot15(vraw, col2));
static_assert((m15 * v15)[0].raw() == ref_dot15(row0, vraw));
static_assert((m15 * v15)[1].raw() == ref_dot15(row1, vraw));
static_assert((m15 * v15)[2].raw() == ref_dot15(row2, vraw));
static_assert(v15 * m15 == transpose(m15) * v15);
// The matrix product of mat.hpp goes through the row-times-matrix overload above.
static_assert((m15 * m15)[1] == m15[1] * m15);
static_assert(v15 * identity<q15, 3>() == vec<q15, 3>{r15(29999), r15(-20000), r15(9999)},
              "identity<q15> has 0x7FFF on its diagonal: v * I truncates by < 1 ulp");

// cross: a_i b_j − a_j b_i exactly, one truncation.
static_assert(cross(vec<q15, 3>{q15(0.5), q15(0), q15(0)}, vec<q15, 3>{q15(0), q15(0.5), q15(0)}) ==
              vec<q15, 3>{q15(0), q15(0), q15(0.25)});
static_assert(cross(vec<q15, 3>{q15::lowest(), q15::lowest(), q15(0)},
                    vec<q15, 3>{q15::lowest(), -q15::lowest(), q15(0)}) ==
              vec<q15, 3>{q15(0), q15(0), r15(-32768)} /* (−1)(0x7FFF) − (−1)(−1) → −2 → −1 */);
static_assert(cross(vec<q31, 3>{r31(3), r31(0), r31(0)}, vec<q31, 3>{r31(0), r31(-1), r31(0)})[2] ==
              r31(-1));

// The vector operations of vec.hpp work unchanged on fixed.
static_assert(vec<q15, 2>{q15(0.5), q15(-0.5)} + vec<q15, 2>{q15(0.75), q15(-0.75)} ==
              vec<q15, 2>{q15::max(), q15::lowest()});
static_assert(vec<q15, 2>{q15(0.5), q15(-0.5)} * q15(0.5) == vec<q15, 2>{q15(0.25), q15(-0.25)});

int main() {}
