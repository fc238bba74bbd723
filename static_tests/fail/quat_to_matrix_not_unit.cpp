// EXPECT: quaternion_must_be_unit
#include <cxform/quat.hpp>

constexpr auto bad = cxform::to_matrix(cxform::quatd{1.0, 1.0, 0.0, 0.0});
