// Inputs the compiler cannot fold: every value passes through a volatile, so the code under test
// runs at run time even when the test's literals are constants.
#pragma once

#include <cxform/config.hpp>

// The floating types whose scalar math the runtime tests exercise: long double only where
// cxform's long double math exists (CXFORM_LONG_DOUBLE_MATH: every long double format today).
#if CXFORM_LONG_DOUBLE_MATH
#  define CXFORM_TEST_MATH_TYPES float, double, long double
#else
#  define CXFORM_TEST_MATH_TYPES float, double
#endif

#include <cstdint>
#include <random>

namespace cxform_test {

/// x, laundered through a volatile so the optimiser cannot know it.
template <class T>
T opaque(T x) {
    volatile T v = x;
    return v;
}

/// A random engine with a fixed seed (reproducible runs), seeded through a volatile.
inline std::mt19937_64 make_rng(std::uint64_t seed = 0x5eed5eedULL) {
    return std::mt19937_64(opaque(seed));
}

}  // namespace cxform_test
