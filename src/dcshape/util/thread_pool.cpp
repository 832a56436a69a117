#include "dcshape/util/thread_pool.h"

#include <chrono>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define DCSHAPE_CPU_RELAX() _mm_pause()
#else
#define DCSHAPE_CPU_RELAX() ((void)0)
#endif

namespace dcshape {

namespace {

// A solver issues dozens of short jobs per iteration; waking a sleeping thread costs tens of
// microseconds. So a thread that has just finished a job spins this long for the next one
// before it goes to sleep on the condition variable: long enough to outlast the serial steps
// between a frame's jobs (the solver's small coarse levels, the raster's merges of lists),
// short enough that an idle pool costs nothing. Roses' warm frame, interleaved runs: median
// 29.6 ms with 30 µs, 27.7 with 100 µs, 27.6 with 300 µs.
constexpr auto kSpin = std::chrono::microseconds(100);

template <class Ready>
bool spin_until(Ready&& ready) {
  const auto until = std::chrono::steady_clock::now() + kSpin;
  for (int i = 0;; ++i) {
    if (ready()) return true;
    DCSHAPE_CPU_RELAX();
    if ((i & 63) == 63 && std::chrono::steady_clock::now() > until) return false;
  }
}

}  // namespace

ThreadPool::ThreadPool(int threads) {
  if (threads <= 0) threads = static_cast<int>(std::thread::hardware_concurrency());
  if (threads <= 0) threads = 1;
  workers_.reserve(static_cast<std::size_t>(threads - 1));
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { worker_loop(i); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_.store(true);
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::parallel_for(std::int64_t n,
                              const std::function<void(std::int64_t, std::int64_t)>& body,
                              std::int64_t min_parallel) {
  if (n <= 0) return;
  const int k = size();
  if (k == 1 || n < min_parallel || n < k) {
    body(0, n);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    body_ = &body;
    n_ = n;
    pending_.store(k - 1);
    generation_.fetch_add(1);
  }
  wake_.notify_all();
  body(0, n / k);  // chunk 0 on the caller
  if (!spin_until([this] { return pending_.load(std::memory_order_acquire) == 0; })) {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return pending_.load() == 0; });
  }
}

void ThreadPool::worker_loop(int index) {
  std::uint64_t seen = 0;
  for (;;) {
    if (!spin_until([&] { return stop_.load() || generation_.load(std::memory_order_acquire) != seen; })) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_.load() || generation_.load() != seen; });
    }
    if (stop_.load()) return;
    const std::function<void(std::int64_t, std::int64_t)>* body;
    std::int64_t n;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      seen = generation_.load();
      body = body_;
      n = n_;
    }
    const std::int64_t k = size();
    (*body)(n * index / k, n * (index + 1) / k);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.notify_one();
    }
  }
}

}  // namespace dcshape
