#include "dcshape/edit/trace_job.h"

#include <chrono>
#include <exception>
#include <utility>

namespace dcshape {

using Clock = std::chrono::steady_clock;

struct TraceJob::Run {
  std::atomic<bool> cancel{false};  // the tracer's TraceOptions::cancel
  std::atomic<bool> ended{false};   // the worker has left trace(): joining it is immediate
  Clock::time_point started = Clock::now();
  mutable std::mutex mutex;  // guards the rest
  TraceJobState state = TraceJobState::kRunning;
  std::string stage, error;
  double fraction = 0.0;
  double seconds = 0.0;  // once it is no longer running
  std::shared_ptr<const TraceResult> result;

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - started).count(); }
  // The outcome, unless cancel() decided it first (a trace that ends as it is cancelled is
  // cancelled: its result is not kept). `mutex` held.
  void finish(TraceJobState s) {
    if (state != TraceJobState::kRunning) return;
    state = s;
    seconds = elapsed();
  }
};

TraceJob::~TraceJob() {
  std::vector<std::pair<std::shared_ptr<Run>, std::thread>> all;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    retire_locked();
    all = std::move(retired_);
  }
  for (auto& [run, thread] : all)
    if (thread.joinable()) thread.join();
}

void TraceJob::retire_locked() {
  if (!run_) return;
  run_->cancel.store(true);
  {
    std::lock_guard<std::mutex> lock(run_->mutex);
    run_->finish(TraceJobState::kCancelled);
  }
  retired_.emplace_back(std::move(run_), std::move(worker_));
  run_.reset();
  worker_ = std::thread();
}

void TraceJob::reap_locked() {
  for (auto it = retired_.begin(); it != retired_.end();) {
    if (it->first->ended.load()) {
      if (it->second.joinable()) it->second.join();  // it has returned: no wait
      it = retired_.erase(it);
    } else {
      ++it;
    }
  }
}

void TraceJob::start(Picture picture, TraceOptions options) {
  std::lock_guard<std::mutex> lock(mutex_);
  // The running trace (cancelled) and a finished one alike go to retired_: cancelling a
  // finished run changes nothing but joins its thread with the others.
  retire_locked();
  reap_locked();
  auto run = std::make_shared<Run>();
  ++runs_;
  options.cancel = &run->cancel;  // the run outlives its worker: the worker holds it
  options.progress = [run = run.get(), user = std::move(options.progress)](const std::string& stage, double done) {
    {
      std::lock_guard<std::mutex> l(run->mutex);
      run->stage = stage;
      run->fraction = done;
    }
    if (user) user(stage, done);
  };
  worker_ = std::thread([run, picture = std::move(picture), options = std::move(options)] {
    try {
      Result<TraceResult> r = trace(picture, options);
      std::lock_guard<std::mutex> l(run->mutex);
      if (r) {
        if (run->state == TraceJobState::kRunning) run->result = std::make_shared<const TraceResult>(std::move(*r));
        run->finish(TraceJobState::kDone);
      } else {
        if (run->state == TraceJobState::kRunning) run->error = r.error().message;
        run->finish(run->cancel.load() ? TraceJobState::kCancelled : TraceJobState::kFailed);
      }
    } catch (const std::exception& e) {  // std::bad_alloc on a picture too large for memory
      std::lock_guard<std::mutex> l(run->mutex);
      if (run->state == TraceJobState::kRunning) run->error = std::string("trace: ") + e.what();
      run->finish(TraceJobState::kFailed);
    }
    run->ended.store(true);
  });
  run_ = std::move(run);
}

void TraceJob::cancel() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!run_) return;
  {
    std::lock_guard<std::mutex> l(run_->mutex);
    if (run_->state != TraceJobState::kRunning) return;
  }
  // The run stays current (its state is what status() says) while its worker winds down.
  run_->cancel.store(true);
  std::lock_guard<std::mutex> l(run_->mutex);
  run_->finish(TraceJobState::kCancelled);
}

TraceJobStatus TraceJob::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  TraceJobStatus s;
  s.run = runs_;
  if (!run_) return s;
  std::lock_guard<std::mutex> l(run_->mutex);
  s.state = run_->state;
  s.stage = run_->stage;
  s.fraction = run_->fraction;
  s.error = run_->error;
  s.seconds = run_->state == TraceJobState::kRunning ? run_->elapsed() : run_->seconds;
  return s;
}

std::shared_ptr<const TraceResult> TraceJob::result() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!run_) return nullptr;
  std::lock_guard<std::mutex> l(run_->mutex);
  return run_->state == TraceJobState::kDone ? run_->result : nullptr;
}

void TraceJob::wait() {
  std::vector<std::thread> threads;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& [run, thread] : retired_)
      if (thread.joinable()) threads.push_back(std::move(thread));
    retired_.clear();
    if (worker_.joinable()) threads.push_back(std::move(worker_));
  }
  // Joined without the lock: status() goes on answering meanwhile.
  for (std::thread& t : threads) t.join();
}

}  // namespace dcshape
