// EXPECT: look_at_up_parallel_to_forward
#include <cxform/view.hpp>

using namespace cxform::literals;
constexpr auto bad = cxform::look_at_lh(cxform::vec3d{0, 0, 0}, cxform::vec3d{0, 5, 0}, cxform::vec3d{0, 1, 0});
