// ThreadPool: a small fixed pool for data-parallel loops.
//
// Workers sleep on a condition variable between jobs; after a job they spin for a few tens of
// microseconds first, since a solver issues its jobs back to back (no long busy waiting: on a
// shared 2-core machine spinning threads steal the cores they wait for). The calling thread
// takes part in every job, so a pool of N threads starts N−1 workers.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace dcshape {

class ThreadPool {
 public:
  /// threads ≤ 0: std::thread::hardware_concurrency(). threads = 1: everything runs inline.
  explicit ThreadPool(int threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  /// Calls body(begin, end) on disjoint chunks that cover [0, n), one chunk per thread, and
  /// returns when all are done. Chunks are contiguous and in order: chunk k of size() covers
  /// [n·k/size(), n·(k+1)/size()). Runs inline when n < min_parallel or the pool has one thread.
  void parallel_for(std::int64_t n, const std::function<void(std::int64_t, std::int64_t)>& body,
                    std::int64_t min_parallel = 1);

  /// The index k of the chunk of parallel_for(n, ...) that begins at `begin` (for per-chunk
  /// partial results): the k with n·k/size() == begin.
  int chunk_index(std::int64_t n, std::int64_t begin) const {
    const int k = size();
    for (int c = 0; c < k; ++c)
      if (n * c / k == begin) return c;
    return 0;
  }

 private:
  void worker_loop(int index);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(std::int64_t, std::int64_t)>* body_ = nullptr;
  std::int64_t n_ = 0;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<bool> stop_{false};
};

}  // namespace dcshape
