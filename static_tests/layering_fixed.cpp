// fixed.hpp is a scalar type: it includes no vector or matrix header (strictly downward
// includes). Each probe declares, in cxform's namespace, a variable named like an entity of a
// header that must not have been pulled in: had it been, the declaration would clash.
#include <cxform/fixed.hpp>

namespace cxform {
[[maybe_unused]] inline constexpr int vec = 0;
[[maybe_unused]] inline constexpr int mat = 0;
[[maybe_unused]] inline constexpr int structured_mat = 0;
}  // namespace cxform

// The scalar and its exact accumulator are there: 0.5 * 0.5 + 0.25 * 0.5 summed exactly.
constexpr cxform::q15 exact_sum() {
    cxform::exact_accumulator<cxform::q15>::type acc{};
    acc.add(cxform::q15(0.5), cxform::q15(0.5));
    acc.add(cxform::q15(0.25), cxform::q15(0.5));
    return acc.result();
}
static_assert(exact_sum() == cxform::q15(0.375));

int main() {}
