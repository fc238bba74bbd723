// EXPECT: matrix_is_singular
#include <cxform/orthogonalize.hpp>

constexpr auto bad = cxform::gram_schmidt(cxform::mat3d{{{1.0, 2.0, 3.0}, {2.0, 4.0, 6.0}, {0.0, 0.0, 1.0}}});
