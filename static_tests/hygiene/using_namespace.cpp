// Header hygiene: `using namespace cxform;` without <cmath>. Every unqualified call of a cxform
// function that <cmath> also names is cxform's (constexpr, same bits as the qualified call) or,
// where a standard header brings the C library's declarations anyway (libc++'s <compare> pulls
// in <cmath>), ambiguous: never a silent call of the C library.
#include "hygiene/using_namespace.hpp"

static_assert(hygiene::every_call_reaches_cxform_or_fails<float>);
static_assert(hygiene::every_call_reaches_cxform_or_fails<double>);
static_assert(hygiene::every_call_reaches_cxform_or_fails<long double>);

#if !defined(_LIBCPP_VERSION)  // libstdc++'s headers that cxform uses do not declare ::sin
static_assert(hygiene::every_call_compiles<float>);
static_assert(hygiene::every_call_compiles<double>);
static_assert(hygiene::every_call_compiles<long double>);
// The plain call a user writes, in a constant expression (the C library's sin is not constexpr).
constexpr double s = sin(0.5);
static_assert(s == cxform::sin(0.5));
#endif

int main() {}
