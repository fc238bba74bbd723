// EXPECT: look_at_eye_equals_target
#include <cxform/view.hpp>

using namespace cxform::literals;
constexpr auto bad = cxform::look_at_rh(cxform::vec3d{1, 2, 3}, cxform::vec3d{1, 2, 3}, cxform::vec3d{0, 1, 0});
