// EXPECT: use step_count\(p\)
// length(p) for a pipeline's step count is deprecated (length(v) is a vector's norm): a call
// warns, naming the replacement (made an error here so that the test sees it).
#pragma GCC diagnostic error "-Wdeprecated-declarations"
#include <cxform/pipeline.hpp>
#include <cxform/scale.hpp>

constexpr auto p = cxform::pipeline(cxform::scale(2.0, 3.0));
static_assert(decltype(cxform::length(p))::value == 1);
int main() {}
