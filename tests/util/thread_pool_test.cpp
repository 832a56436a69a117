#include "dcshape/util/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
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

// A thread that is slower on the jobs before (here: thread 1 sleeps 20 µs per item) gets a
// smaller chunk of the next one; the chunks still cover the range once each, in order.
TEST(ThreadPool, ChunksFollowTheThreadsMeasuredSpeed) {
  ThreadPool pool(2);
  const std::int64_t n = 1000;
  ASSERT_GE(n, ThreadPool::kBalanceFrom);
  EXPECT_EQ(pool.chunk(0).second - pool.chunk(0).first, 0);  // no job yet
  for (int job = 0; job < 30; ++job) {
    std::vector<std::atomic<int>> hits(static_cast<std::size_t>(n));
    pool.parallel_for(n, [&](std::int64_t a, std::int64_t b) {
      for (std::int64_t i = a; i < b; ++i) hits[std::size_t(i)]++;
      if (pool.chunk_index(n, a) == 1) std::this_thread::sleep_for(std::chrono::microseconds(20 * (b - a)));
    });
    for (auto& h : hits) ASSERT_EQ(h.load(), 1) << "job " << job;
    ASSERT_EQ(pool.chunk(0).first, 0);
    ASSERT_EQ(pool.chunk(0).second, pool.chunk(1).first);
    ASSERT_EQ(pool.chunk(1).second, n);
    ASSERT_GT(pool.chunk(1).second, pool.chunk(1).first);  // never empty
  }
  EXPECT_LT(pool.chunk(1).second - pool.chunk(1).first, n / 4);
  // Small jobs are split evenly whatever the speeds.
  pool.parallel_for(10, [](std::int64_t, std::int64_t) {});
  EXPECT_EQ(pool.chunk(0), (std::pair<std::int64_t, std::int64_t>{0, 5}));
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
