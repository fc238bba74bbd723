// EXPECT: far_must_exceed_near
#include <cxform/perspective.hpp>

using namespace cxform::literals;
constexpr auto bad = cxform::perspective(60_deg, 1.5, 10.0, 10.0, cxform::direct3d);
