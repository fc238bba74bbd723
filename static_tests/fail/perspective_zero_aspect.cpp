// EXPECT: aspect_must_be_positive
#include <cxform/perspective.hpp>

using namespace cxform::literals;
constexpr auto bad = cxform::perspective(60_deg, 0.0, 0.1, 100.0);
