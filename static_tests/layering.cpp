// Headers include strictly downward. Each probe below declares, in the namespace of a header that
// must NOT have been pulled in, a variable with the name of one of that header's entities: if the
// header had been included, the declaration would clash and this file would not compile.
#include <cxform/cast.hpp>
#include <cxform/fixed.hpp>

// fixed.hpp (a scalar type) and cast.hpp include neither structure.hpp nor apply.hpp.
namespace cxform {
[[maybe_unused]] inline constexpr int structured_mat = 0;
[[maybe_unused]] inline constexpr int matrix_constant = 0;
}  // namespace cxform

// The scalar type and its dense products are all there.
static_assert(cxform::vec<cxform::q15, 2>{{cxform::q15(0.5), cxform::q15(0.25)}} *
                  cxform::mat<cxform::q15, 2, 1>{{{{cxform::q15(0.5)}}, {{cxform::q15(0.5)}}}} ==
              cxform::vec<cxform::q15, 1>{{cxform::q15(0.375)}});

int main() {}
