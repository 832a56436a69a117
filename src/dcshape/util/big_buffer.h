// Large work buffers: sized once, backed by transparent huge pages where the kernel offers them,
// and first touched by all the threads of a pool.
//
// A 2048² render touches over half a gigabyte of fresh memory; on virtual machines a page fault
// per 4 KiB page dominates such a render. Asking for huge pages (madvise MADV_HUGEPAGE, a hint
// the kernel may ignore) before the first touch cuts the number of faults by up to 512×. What
// remains is the host backing each fresh page (about 1–2 ms per MiB on the development VM);
// two threads faulting at once do that about 1.6× as fast as one (300 MiB: median 289 → 178 ms).
// Processes that render once (the command-line tool) also keep freed blocks for reuse
// (reuse_freed_memory), so that later buffers land on pages already present.
#pragma once

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "dcshape/util/thread_pool.h"

namespace dcshape {

/// v.assign(n, value), with the new storage advised for huge pages before it is first written,
/// and (with a pool of several threads, for 8 MiB and more) its pages first touched by all the
/// pool's threads. Keeps the existing storage when its capacity already suffices.
template <class T, class A>
void assign_big(std::vector<T, A>& v, std::size_t n, const T& value, ThreadPool* pool = nullptr) {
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
    if (pool != nullptr && pool->size() > 1 && bytes >= (std::size_t(8) << 20)) {
      // One byte per 4 KiB page of the reserved (not yet constructed) storage, in 2 MiB pieces;
      // assign() below writes the values into pages that are then present.
      volatile unsigned char* raw = reinterpret_cast<unsigned char*>(v.data());
      const std::int64_t pieces = std::int64_t((bytes + kHuge - 1) / kHuge);
      pool->parallel_for(pieces, [&](std::int64_t a, std::int64_t b) {
        const std::size_t lo = std::size_t(a) * kHuge, hi = std::min(bytes, std::size_t(b) * kHuge);
        for (std::size_t at = lo; at < hi; at += 4096) raw[at] = 0;
      });
    }
  }
  v.assign(n, value);
}

/// Makes the C library's allocator keep freed memory for reuse by later allocations instead of
/// handing every block over 32 MiB back to the kernel as soon as it is freed (glibc: no mmap
/// for large blocks, no trimming of the heap; other C libraries: nothing). A one-shot render
/// frees and allocates several hundred MiB in turn (the link table, the solver's vectors, the
/// blur's scratch): kept, the later buffers need no fresh pages. `dcshape render` of poivron at
/// 2048²: 1.11–1.43 s → 0.71–0.77 s, peak 556 → 591 MiB. For processes that exit after their
/// job; a long-running one would hold its peak memory until it ends. Call before the first
/// large allocation.
void reuse_freed_memory();

}  // namespace dcshape
