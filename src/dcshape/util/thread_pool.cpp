#include "dcshape/util/thread_pool.h"

#include <algorithm>
#include <chrono>
#include <cmath>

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
  bounds_.assign(static_cast<std::size_t>(threads) + 1, 0);
  weight_.assign(static_cast<std::size_t>(threads), 1.0 / threads);
  took_.assign(static_cast<std::size_t>(threads), 0.0);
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

std::int64_t ThreadPool::planned_begin(std::int64_t n, int k) const {
  const int K = size();
  if (k <= 0) return 0;
  if (k >= K) return n;
  if (n < kBalanceFrom || n < K) return n * k / K;
  double at = 0.0;
  std::int64_t b = 0;
  for (int c = 1; c <= k; ++c) {
    at += weight_[std::size_t(c - 1)];
    // Every chunk at least one item, in order.
    b = std::clamp(static_cast<std::int64_t>(std::llround(at * double(n))), b + 1, n - (K - c));
  }
  return b;
}

void ThreadPool::split(std::int64_t n) {
  for (int c = 0; c <= size(); ++c) bounds_[std::size_t(c)] = planned_begin(n, c);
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
    split(n);
    body_ = &body;
    pending_.store(k - 1);
    generation_.fetch_add(1);
  }
  wake_.notify_all();
  const auto t0 = std::chrono::steady_clock::now();
  body(bounds_[0], bounds_[1]);  // chunk 0 on the caller
  took_[0] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!spin_until([this] { return pending_.load(std::memory_order_acquire) == 0; })) {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return pending_.load() == 0; });
  }
  if (n < kBalanceFrom) return;
  // Each thread's speed on this job (items per second), as shares; the weights follow them
  // smoothly (a job's timing is noisy), and no thread's share falls below a tenth of even.
  double total = 0.0, longest = 0.0;
  std::vector<double>& speed = speed_;
  speed.resize(std::size_t(k));
  for (int c = 0; c < k; ++c) {
    const double t = took_[std::size_t(c)];
    longest = std::max(longest, t);
    speed[std::size_t(c)] = t > 0.0 ? double(bounds_[std::size_t(c) + 1] - bounds_[std::size_t(c)]) / t : 0.0;
    total += speed[std::size_t(c)];
  }
  if (!(total > 0.0) || longest < 20e-6) return;  // too short to time
  double sum = 0.0;
  for (int c = 0; c < k; ++c) {
    double& w = weight_[std::size_t(c)];
    w = std::max(0.1 / k, 0.8 * w + 0.2 * speed[std::size_t(c)] / total);
    sum += w;
  }
  for (double& w : weight_) w /= sum;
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
    {
      std::lock_guard<std::mutex> lock(mutex_);
      seen = generation_.load();
      body = body_;
    }
    const auto t0 = std::chrono::steady_clock::now();
    (*body)(bounds_[std::size_t(index)], bounds_[std::size_t(index) + 1]);
    took_[std::size_t(index)] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.notify_one();
    }
  }
}

}  // namespace dcshape
