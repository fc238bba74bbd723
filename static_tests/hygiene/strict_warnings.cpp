// Header hygiene: cxform's headers, found with -I (not -isystem), and the instantiation of their
// whole API compile without a single warning of the strict set users turn on with -Werror:
// -Wfloat-equal (exact comparisons go through detail::exactly_equal, the one place that says an
// exact == is meant), -Wold-style-cast, -Wdouble-promotion, -Wsign-conversion, -Wundef. The flags
// come from hygiene/CMakeLists.txt; every public header alone is checked there as well.
#include <cxform/cxform.hpp>
#include <cxform/io.hpp>
#if !defined(_LIBCPP_VERSION)  // Boost 1.74's Hana needs std::result_of, gone from libc++'s C++20
#  include <cxform/bake.hpp>
#  include <cxform/pipeline.hpp>
#endif

#include "hygiene/use_everything.hpp"

int main() {}
