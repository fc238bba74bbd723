// EXPECT: view_volume_must_have_extent
#include <cxform/perspective.hpp>

using namespace cxform::literals;
constexpr auto bad = cxform::orthographic_clip(1.0, 1.0, -1.0, 1.0, 0.0, 10.0);
