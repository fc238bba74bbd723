// Header hygiene: `using namespace cxform;` together with <cmath>, which declares the C library's
// plain `double sin(double)` (and its kin) in the global namespace. Before cxform had plain
// overloads too, that plain function beat cxform's template and `sin(0.5)` silently left cxform.
// Now every such call is ambiguous for double (a compile error naming both functions), and any
// call that does compile (float next to libstdc++, which declares only the double overloads
// globally) is cxform's. static_tests/fail/using_namespace_cmath.cpp shows the error itself.
#include <cmath>

#include "hygiene/using_namespace.hpp"

static_assert(hygiene::every_call_reaches_cxform_or_fails<float>);
static_assert(hygiene::every_call_reaches_cxform_or_fails<double>);
static_assert(hygiene::every_call_reaches_cxform_or_fails<long double>);

// The C library's double functions are visible: every double call is ambiguous (abs and signbit
// are not declared for double in the global namespace by libstdc++, so not listed).
static_assert(hygiene::no_call_compiles<double>);

#if !defined(_LIBCPP_VERSION)
// libstdc++ declares only `double sin(double)` globally: float calls stay cxform's.
static_assert(hygiene::every_call_compiles<float>);
#endif

int main() {}
