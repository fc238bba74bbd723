// The two C library routines GCC may call in freestanding code: "GCC requires the freestanding
// environment provide memcpy, memmove, memset and memcmp" (GCC manual, "C Language"). On a
// Cortex-M0 (Thumb-1) it copies and clears cxform's 32-byte accurate-path values (atan2's
// rarely taken 192-bit path) with them. A firmware image gets them from its C library (newlib,
// picolibc); this example links none, so it brings its own, byte by byte.
#include <cstddef>

extern "C" {
// Built without loop-to-library-call conversion, which would turn these loops into calls to
// themselves.
[[gnu::optimize("no-tree-loop-distribute-patterns")]] void* memcpy(void* dst, const void* src,
                                                                  std::size_t n) {
    auto* d = static_cast<unsigned char*>(dst);
    const auto* s = static_cast<const unsigned char*>(src);
    while (n-- != 0) *d++ = *s++;
    return dst;
}
[[gnu::optimize("no-tree-loop-distribute-patterns")]] void* memset(void* dst, int c, std::size_t n) {
    auto* d = static_cast<unsigned char*>(dst);
    while (n-- != 0) *d++ = static_cast<unsigned char>(c);
    return dst;
}
}
