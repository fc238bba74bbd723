// EXPECT: field_of_view_must_be_in_0_180
#include <cxform/perspective.hpp>

using namespace cxform::literals;
constexpr auto bad = cxform::perspective_infinite(180_deg, 1.0, 0.1);
