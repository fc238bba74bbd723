// EXPECT: (overloaded [^ ]*sin.double.[^ ]* is ambiguous|call to 'sin' is ambiguous)
// `using namespace cxform;` next to <cmath>: the unqualified sin(0.5) sees cxform's plain
// sin(double) and the C library's, so it fails loudly instead of silently calling the C library
// (math/detail/overloads.hpp). Write cxform::sin or std::sin.
#include <cmath>

#include <cxform/math.hpp>

using namespace cxform;

constexpr double s = sin(0.5);

int main() {}
