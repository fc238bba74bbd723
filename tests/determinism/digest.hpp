// FNV-1a over the bits of values, byte by byte from the least significant (so the same on every
// byte order): the digest the determinism programs print, which tools/flag-matrix.sh compares
// across compilers and targets.
#pragma once

#include <cstdint>

namespace cxform_test {

struct digest {
    std::uint64_t h = 0xcbf29ce484222325u;
    /// Adds the low `bytes` bytes of `bits`.
    void add(std::uint64_t bits, int bytes) {
        for (int b = 0; b < bytes; ++b) {
            h ^= static_cast<unsigned char>(bits >> (8 * b));
            h *= 0x100000001b3u;
        }
    }
};

}  // namespace cxform_test
