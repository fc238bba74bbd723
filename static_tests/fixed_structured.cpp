// Static tests for fixed-point products with structured matrices (structure.hpp's products, whose
// fixed-point branch uses fixed.hpp's wide accumulator) and with apply<H>(v) (apply.hpp):
// bit-for-bit the dense fixed-point product, in every form.
#include <cxform/apply.hpp>
#include <cxform/fixed.hpp>
#include <cxform/structure.hpp>

#include <cstdint>
#include <type_traits>

using namespace cxform;

namespace {

constexpr auto rz_pattern = pattern_from<3, 3>("gg0 gg0 001");
constexpr auto sc_pattern = pattern_from<3, 3>("g00 0g0 00g");
constexpr auto sh_pattern = pattern_from<3, 3>("1g0 010 g01");

template <class Q>
constexpr Q raw(std::int64_t r) {
    return Q::from_raw(static_cast<typename Q::rep>(r));
}

template <class Q>
constexpr bool products_match_dense() {
    // Values chosen so that per-product truncation, saturation of partial sums and the T(1) of
    // the structural ones all show in the low bits.
    const auto rz = structured_mat<Q, 3, 3, rz_pattern>{
        {raw<Q>(28378), raw<Q>(16385), raw<Q>(-16385), raw<Q>(28378)}};
    const auto sc = structured_mat<Q, 3, 3, sc_pattern>{{raw<Q>(-3), raw<Q>(32767), raw<Q>(20001)}};
    const auto sh = structured_mat<Q, 3, 3, sh_pattern>{{raw<Q>(-7777), raw<Q>(12345)}};
    const vec<Q, 3> v{raw<Q>(30001), raw<Q>(-29999), raw<Q>(-32768)};
    const mat<Q, 3, 3> d{{{raw<Q>(1), raw<Q>(-2), raw<Q>(3)},
                          {raw<Q>(-32768), raw<Q>(32767), raw<Q>(-5)},
                          {raw<Q>(7), raw<Q>(17000), raw<Q>(-17000)}}};
    bool ok = true;
    ok = ok && v * rz == v * dense(rz) && v * sc == v * dense(sc) && v * sh == v * dense(sh);
    ok = ok && rz * v == dense(rz) * v && sh * v == dense(sh) * v;
    ok = ok && rz * d == dense(rz) * d && d * rz == d * dense(rz) && sh * d == dense(sh) * d;
    ok = ok && dense(rz * sh) == dense(rz) * dense(sh) && dense(sh * rz) == dense(sh) * dense(rz);
    ok = ok && dense(sc * sc) == dense(sc) * dense(sc) && dense(rz * rz) == dense(rz) * dense(rz);
    return ok;
}

}  // namespace

static_assert(products_match_dense<q15>());
static_assert(products_match_dense<q31>());
static_assert(products_match_dense<q16_16>());

// apply<H>(v) with a constant fixed-point matrix: the same bits as v * H::value. Sub-ulp products
// that only add up in the wide accumulator (3 × ½ ulp), zeros skipped, a saturating column.
template <class Q>
struct fixed_constant {
    static constexpr mat<Q, 3, 3> value{{{raw<Q>(16384), raw<Q>(0), raw<Q>(30000)},
                                         {raw<Q>(16384), raw<Q>(-1), raw<Q>(30000)},
                                         {raw<Q>(16384), raw<Q>(0), raw<Q>(30000)}}};
};
template <class Q>
constexpr bool apply_matches_dense() {
    const vec<Q, 3> tiny{raw<Q>(1), raw<Q>(1), raw<Q>(1)};
    const vec<Q, 3> big{raw<Q>(32767), raw<Q>(-32768), raw<Q>(32767)};
    return apply<fixed_constant<Q>>(tiny) == tiny * fixed_constant<Q>::value &&
           apply<fixed_constant<Q>>(big) == big * fixed_constant<Q>::value;
}
static_assert(apply_matches_dense<q15>() && apply_matches_dense<q31>() &&
              apply_matches_dense<q16_16>());
static_assert(apply<fixed_constant<q15>>(vec<q15, 3>{raw<q15>(1), raw<q15>(1), raw<q15>(1)})[0] ==
              raw<q15>(1), "3 × ½ ulp = 1.5 ulp → 1 ulp (per-product truncation would give 0)");

// A structural one is an exact unit only where the type can hold 1.
static_assert(!one_is_exact_v<q15> && !one_is_exact_v<q31> && one_is_exact_v<q16_16>);
// So the product of two structural ones stays `one` for q16_16 and becomes general for q15
// (0x7FFF · 0x7FFF >> 15 = 0x7FFE, as the dense product computes it).
constexpr auto eye = pattern_from<2, 2>("10 01");
static_assert(std::is_same_v<decltype(structured_mat<q16_16, 2, 2, eye>{} * structured_mat<q16_16, 2, 2, eye>{}),
                             structured_mat<q16_16, 2, 2, eye>>);
static_assert((structured_mat<q15, 2, 2, eye>{} * structured_mat<q15, 2, 2, eye>{})(0, 0).raw() == 32766);
static_assert(dense(structured_mat<q15, 2, 2, eye>{} * structured_mat<q15, 2, 2, eye>{}) ==
              dense(structured_mat<q15, 2, 2, eye>{}) * dense(structured_mat<q15, 2, 2, eye>{}));

int main() {}
