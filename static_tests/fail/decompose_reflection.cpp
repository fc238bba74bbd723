// EXPECT: matrix_has_reflection
#include <cxform/decompose.hpp>
#include <cxform/scale.hpp>

constexpr auto bad = cxform::decompose(cxform::to_affine(cxform::scale(1.0, 1.0, -1.0)));
