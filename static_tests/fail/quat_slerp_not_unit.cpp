// EXPECT: quaternion_must_be_unit
#include <cxform/quat.hpp>

constexpr auto bad = cxform::slerp(cxform::quat_identity<double>(), cxform::quatd{0.0, 0.0, 0.0, 1.0001}, 0.5);
