#include "dcshape/util/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <numeric>

namespace dcshape {
namespace {

TEST(ThreadPool, CoversTheRangeExactlyOnceInOrderedChunks) {
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    for (std::int64_t n : {1, 2, 7, 1000}) {
      std::vector<std::atomic<int>> hits(static_cast<std::size_t>(n));
      pool.parallel_for(n, [&](std::int64_t a, std::int64_t b) {
        for (std::int64_t i = a; i < b; ++i) hits[std::size_t(i)]++;
      });
      for (auto& h : hits) EXPECT_EQ(h.load(), 1);
    }
  }
}

TEST(ThreadPool, ChunkIndexNamesEachChunkOnce) {
  for (int threads : {1, 2, 3, 4}) {
    ThreadPool pool(threads);
    for (std::int64_t n : {4, 7, 633, 1000}) {
      std::vector<std::atomic<int>> seen(static_cast<std::size_t>(pool.size()));
      pool.parallel_for(n, [&](std::int64_t a, std::int64_t) { seen[std::size_t(pool.chunk_index(n, a))]++; });
      for (auto& s : seen) EXPECT_EQ(s.load(), 1) << threads << " threads, n = " << n;
    }
  }
}

TEST(ThreadPool, ManyShortJobs) {
  ThreadPool pool(2);
  std::atomic<long> sum{0};
  for (int k = 0; k < 2000; ++k)
    pool.parallel_for(10, [&](std::int64_t a, std::int64_t b) { sum += long(b - a); });
  EXPECT_EQ(sum.load(), 20000);
}

}  // namespace
}  // namespace dcshape
