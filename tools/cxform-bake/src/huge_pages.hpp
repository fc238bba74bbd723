// cxform-bake — a hint that big buffers be backed by transparent huge pages.
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace cxform_bake {

/// Asks the kernel to back the 2 MiB blocks inside [p, p + bytes) with transparent huge pages
/// (Linux, when THP is in its usual "madvise" mode). A 1M-vertex bake writes about 200 MB of fresh
/// memory: one page fault per 2 MiB instead of one per 4 KiB saves most of its system time. Only a
/// hint (no effect elsewhere, or when THP is off): the contents never change.
inline void prefer_huge_pages(const void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t huge = std::uintptr_t(2) << 20;
    if (bytes < 2 * huge) return;
    const auto a = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t b = (a + huge - 1) & ~(huge - 1), e = (a + bytes) & ~(huge - 1);
    if (e > b) (void)madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#else
    (void)p;
    (void)bytes;
#endif
}

/// v.reserve(n) (growing geometrically past the current capacity) with the huge-page hint.
template <class V>
void reserve_huge(V& v, std::size_t n) {
    if (n <= v.capacity()) return;
    const std::size_t cap = v.capacity() == 0 ? n : (n > 2 * v.capacity() ? n : 2 * v.capacity());
    v.reserve(cap);
    prefer_huge_pages(v.data(), v.capacity() * sizeof(*v.data()));
}

}  // namespace cxform_bake
