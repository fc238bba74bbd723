// Catch2 v2's main, compiled by the project for the C++ library and target in use (libc++,
// cross builds), where Debian's prebuilt libCatch2WithMain.a (libstdc++, host) cannot link.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
