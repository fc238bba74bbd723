// EXPECT: homogeneous_w_must_be_nonzero
#include <cxform/homogeneous.hpp>

using namespace cxform::literals;
constexpr auto bad = cxform::from_homogeneous(cxform::vec4d{1, 2, 3, 0});
