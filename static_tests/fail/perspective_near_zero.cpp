// EXPECT: near_must_be_positive
#include <cxform/perspective.hpp>

using namespace cxform::literals;
constexpr auto bad = cxform::perspective(60_deg, 1.5, 0.0, 100.0);
