// ThreadPool: a small fixed pool for data-parallel loops.
//
// Workers sleep on a condition variable between jobs; after a job they spin for 100 µs first,
// since a solver issues its jobs back to back (no long busy waiting: on a shared 2-core machine
// spinning threads steal the cores they wait for). A large job is cut by the threads' measured
// speeds (parallel_for). The calling thread
// takes part in every job, so a pool of N threads starts N−1 workers.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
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
  /// returns when all are done. Chunks are contiguous, in order, and none is empty; chunk k
  /// runs on thread k (0: the caller). Runs inline when n < min_parallel or the pool has one
  /// thread. Below kBalanceFrom items, chunk k covers [n·k/size(), n·(k+1)/size()); from there
  /// on the chunks follow the threads' speeds measured on the jobs before (a virtual machine's
  /// cores are not equally fast: on this project's 2-core machines one was often 25 % slower
  /// than the other, by turns), so that they finish together. So a result must not depend on
  /// where the chunks begin: sum per row, or per item, not per chunk.
  void parallel_for(std::int64_t n, const std::function<void(std::int64_t, std::int64_t)>& body,
                    std::int64_t min_parallel = 1);

  /// Jobs of at least this many items are split by the threads' measured speeds.
  static constexpr std::int64_t kBalanceFrom = 64;

  /// The index k of the chunk of the current (or last) parallel_for(n, ...) that begins at
  /// `begin` (for per-chunk scratch); 0 when it ran inline. `n` is not needed any more (the
  /// pool keeps the job's bounds); it stays for the callers.
  int chunk_index(std::int64_t n, std::int64_t begin) const {
    (void)n;
    for (int c = 0; c < size(); ++c)
      if (bounds_[std::size_t(c)] == begin) return c;
    return 0;
  }

  /// Where chunk k (0 … size()) of a job of n items would begin if it started now (k = size():
  /// n): for callers that split work of their own the same way, one piece per thread.
  std::int64_t planned_begin(std::int64_t n, int k) const;

  /// [begin, end) of chunk k of the last parallel_for that ran on the threads.
  std::pair<std::int64_t, std::int64_t> chunk(int k) const {
    return {bounds_[std::size_t(k)], bounds_[std::size_t(k) + 1]};
  }

 private:
  void worker_loop(int index);

  // Splits [0, n) into bounds_ for the next job.
  void split(std::int64_t n);

  std::vector<std::thread> workers_;
  std::vector<std::int64_t> bounds_;  // size() + 1: the chunks of the current / last job
  std::vector<double> weight_;        // per thread: its share of a balanced job (sum 1)
  std::vector<double> took_;          // per thread: seconds its chunk of the last job took
  std::vector<double> speed_;         // scratch of the weights' update
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(std::int64_t, std::int64_t)>* body_ = nullptr;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<bool> stop_{false};
};

}  // namespace dcshape
