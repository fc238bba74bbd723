// EXPECT: quaternion_must_be_nonzero
#include <cxform/quat.hpp>

constexpr auto bad = cxform::inverse(cxform::quatd{0.0, 0.0, 0.0, 0.0});
