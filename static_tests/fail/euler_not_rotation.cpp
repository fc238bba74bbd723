// EXPECT: matrix_must_be_rotation
#include <cxform/euler.hpp>

constexpr auto bad = cxform::to_euler<cxform::intrinsic_zyx>(cxform::mat3d{{{2.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}});
