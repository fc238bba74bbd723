// Header hygiene: function-like min/max macros (the windows.h habit, without NOMINMAX) defined
// after the standard headers and before cxform's, so no standard header can #undef them:
// cxform must spell every numeric_limits<T>::max() and std::min call so that the macros do not
// expand (`(std::numeric_limits<T>::max)()`), in the headers and in every instantiation.
#include <array>
#include <bit>
#include <compare>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <ostream>
#include <type_traits>
#include <utility>
#if !defined(_LIBCPP_VERSION)  // Boost 1.74's Hana needs std::result_of, gone from libc++'s C++20
#  include <boost/hana.hpp>
#endif

#define min(a, b) ((a) < (b) ? (a) : (b))
#define max(a, b) ((a) > (b) ? (a) : (b))

#include <cxform/cxform.hpp>
#include <cxform/io.hpp>
#if !defined(_LIBCPP_VERSION)
#  include <cxform/bake.hpp>
#  include <cxform/pipeline.hpp>
#endif

#include "hygiene/use_everything.hpp"

int main() {}
