// Large work buffers: assign_big's contents, and reuse_freed_memory's effect on the allocator.
#include "dcshape/util/big_buffer.h"

#include <gtest/gtest.h>

#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

// Sanitizers replace the allocator (GCC defines the first macro, clang answers the second).
#if defined(__SANITIZE_ADDRESS__)
#define DCSHAPE_SANITIZED_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DCSHAPE_SANITIZED_ALLOCATOR 1
#endif
#endif

namespace dcshape {
namespace {

TEST(BigBuffer, AssignBigFillsAndKeepsCapacity) {
  ThreadPool pool(2);
  std::vector<float> v;
  assign_big(v, std::size_t(3) << 20, 1.5f, &pool);  // 12 MiB: pre-touched by both threads
  ASSERT_EQ(v.size(), std::size_t(3) << 20);
  for (std::size_t i = 0; i < v.size(); i += 4099) ASSERT_EQ(v[i], 1.5f);
  EXPECT_EQ(v.back(), 1.5f);
  const float* before = v.data();
  assign_big(v, 1000, -2.0f, &pool);  // smaller: same storage
  EXPECT_EQ(v.data(), before);
  ASSERT_EQ(v.size(), 1000u);
  EXPECT_EQ(v[999], -2.0f);
}

// After reuse_freed_memory a block far over glibc's mmap threshold (32 MiB at most) comes from
// the heap, and a block freed there serves the next allocation of its size.
TEST(BigBuffer, ReuseFreedMemoryKeepsBigBlocksInTheHeap) {
#if !defined(__GLIBC__) || defined(DCSHAPE_SANITIZED_ALLOCATOR)
  GTEST_SKIP() << "glibc's own allocator only";
#else
  reuse_freed_memory();
  const struct mallinfo2 before = mallinfo2();
  std::vector<char>* big = new std::vector<char>(std::size_t(96) << 20, 1);
  const struct mallinfo2 during = mallinfo2();
  EXPECT_EQ(during.hblkhd, before.hblkhd) << "the 96 MiB block was mapped on its own";
  const void* first = big->data();
  delete big;
  std::vector<char> again(std::size_t(96) << 20, 2);
  EXPECT_EQ(static_cast<const void*>(again.data()), first) << "the freed block was not reused";
  EXPECT_EQ(again[12345], 2);
#endif
}

}  // namespace
}  // namespace dcshape
