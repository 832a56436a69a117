// Large work buffers: sized once, backed by transparent huge pages where the kernel offers them.
//
// A 2048² render touches about a gigabyte of fresh memory; on virtual machines a page fault
// per 4 KiB page dominates such a render. Asking for huge pages (madvise MADV_HUGEPAGE, a hint
// the kernel may ignore) before the first touch cuts the number of faults by up to 512×.
#pragma once

#include <sys/mman.h>

#include <cstdint>
#include <vector>

namespace dcshape {

/// v.assign(n, value), with the new storage advised for huge pages before it is first written.
/// Keeps the existing storage when its capacity already suffices.
template <class T, class A>
void assign_big(std::vector<T, A>& v, std::size_t n, const T& value) {
  if (v.capacity() < n) {
    std::vector<T, A>().swap(v);
    v.reserve(n);
    constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= kHuge) {
      // The whole 2 MiB pages inside the allocation.
      const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(v.data()) + kHuge - 1) & ~(kHuge - 1);
      const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(v.data()) + bytes) & ~(kHuge - 1);
      if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
    }
  }
  v.assign(n, value);
}

}  // namespace dcshape
