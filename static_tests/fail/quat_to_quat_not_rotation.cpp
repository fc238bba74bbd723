// EXPECT: matrix_must_be_rotation
#include <cxform/quat.hpp>

constexpr auto bad = cxform::to_quat(cxform::mat3d{{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, -1.0}}});
