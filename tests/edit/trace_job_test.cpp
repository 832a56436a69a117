// TraceJob: the tracer on a worker thread as the editor's Trace panel drives it — its result is
// a direct trace()'s, cancel() and a second start() return without waiting for the worker (held
// at a gate in its progress callback, so no clock decides), failures carry the tracer's
// message, and a job destroyed mid-trace joins its workers.
#include "dcshape/edit/trace_job.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace dcshape {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// poivron.png (512²) reduced 2× by 2 × 2 means: 256², a trace of a few tenths of a second.
Picture small_poivron() {
  Result<Picture> full = read_picture(std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.png");
  EXPECT_TRUE(full.ok()) << (full.ok() ? "" : full.error().message);
  if (!full.ok()) return {};
  Picture p;
  p.width = full->width / 2;
  p.height = full->height / 2;
  p.format = full->format;
  p.rgb.resize(std::size_t(p.width) * p.height * 3);
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x)
      for (int c = 0; c < 3; ++c) {
        float sum = 0;
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx)
            sum += full->rgb[(std::size_t(2 * y + dy) * full->width + std::size_t(2 * x + dx)) * 3 + std::size_t(c)];
        p.rgb[(std::size_t(y) * p.width + std::size_t(x)) * 3 + std::size_t(c)] = sum / 4;
      }
  return p;
}

TraceOptions budget_options() {
  TraceOptions o;
  o.max_segments = 100;
  o.threads = 2;
  return o;
}

// Polls status() as the UI does each frame, until the trace is no longer running (at most 60 s).
TraceJobStatus poll_until_ended(const TraceJob& job) {
  const Clock::time_point t0 = Clock::now();
  TraceJobStatus s = job.status();
  while (s.state == TraceJobState::kRunning && seconds_since(t0) < 60) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    s = job.status();
  }
  return s;
}

TEST(TraceJob, IsIdleUntilStarted) {
  TraceJob job;
  const TraceJobStatus s = job.status();
  EXPECT_EQ(s.state, TraceJobState::kIdle);
  EXPECT_EQ(s.run, 0u);
  EXPECT_EQ(job.result(), nullptr);
  job.cancel();  // nothing to cancel
  job.wait();    // nothing to wait for
  EXPECT_EQ(job.state(), TraceJobState::kIdle);
}

// The worker's trace is the library's: the same document, report figures and render as a
// direct trace() of the same picture and options (same thread count). Progress reaches the UI
// through status() on the way, in order, and ends at 1.
TEST(TraceJob, ATraceCompletesAndEqualsADirectTrace) {
  const Picture picture = small_poivron();
  ASSERT_GT(picture.width, 0);
  Result<TraceResult> direct = trace(picture, budget_options());
  ASSERT_TRUE(direct.ok()) << direct.error().message;

  TraceJob job;
  int user_calls = 0;  // the caller's own progress callback runs too (on the worker)
  TraceOptions o = budget_options();
  o.progress = [&](const std::string&, double) { ++user_calls; };
  const Clock::time_point t0 = Clock::now();
  job.start(picture, o);
  const double start_ms = 1000 * seconds_since(t0);
  EXPECT_EQ(job.state(), TraceJobState::kRunning);
  std::vector<double> seen;
  TraceJobStatus s = job.status();
  while (s.state == TraceJobState::kRunning && seconds_since(t0) < 60) {
    seen.push_back(s.fraction);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    s = job.status();
  }
  std::printf("a 256² trace of 100 segments on the worker: %.2f s (start() returned in %.2f ms)\n", s.seconds, start_ms);
  ASSERT_EQ(s.state, TraceJobState::kDone) << s.error;
  EXPECT_EQ(s.run, 1u);
  EXPECT_EQ(s.fraction, 1.0);
  EXPECT_EQ(s.stage, "done");
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_GT(user_calls, 5);
  std::shared_ptr<const TraceResult> r = job.result();
  ASSERT_NE(r, nullptr);
  EXPECT_TRUE(r->document == direct->document) << "the worker's document differs from trace()'s";
  EXPECT_EQ(r->report.segments, direct->report.segments);
  EXPECT_LE(r->report.segments, 100);
  EXPECT_EQ(r->report.psnr, direct->report.psnr);
  EXPECT_EQ(r->report.ssim, direct->report.ssim);
  EXPECT_EQ(r->render.data, direct->render.data);
  EXPECT_EQ(r->document.width, picture.width);
  // The result stays valid, and the state done, until the next start.
  job.wait();
  EXPECT_EQ(job.state(), TraceJobState::kDone);
  EXPECT_EQ(job.result(), r);
}

// A gate the worker's progress callback stops at the first time it reports a stage, until
// the test opens it (or a 30 s watchdog does, marking the test failed): a test can then act
// while the worker is known to be inside that stage, with no clock involved.
class Gate {
 public:
  explicit Gate(std::string stage) : stage_(std::move(stage)) {}
  // The progress callback: holds the worker at the first call in the gate's stage.
  void at(const std::string& stage) {
    std::unique_lock<std::mutex> lock(mutex_);
    last_ = stage;
    if (stage != stage_ || reached_) return;
    reached_ = true;
    changed_.notify_all();
    if (!changed_.wait_for(lock, std::chrono::seconds(30), [&] { return open_; })) timed_out_ = true;
  }
  void wait_reached() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(lock, std::chrono::seconds(30), [&] { return reached_; });
  }
  void open() {
    std::lock_guard<std::mutex> lock(mutex_);
    open_ = true;
    changed_.notify_all();
  }
  bool reached() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return reached_;
  }
  bool timed_out() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return timed_out_;
  }
  std::string last() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::string stage_, last_;
  bool reached_ = false, open_ = false, timed_out_ = false;
};

// cancel() returns while the worker is held inside the colour fit (so it does not wait for
// it), with the state cancelled at once; once let go, the worker stops at the tracer's next
// check: it reports no later stage, and its result is dropped.
TEST(TraceJob, CancelReturnsAtOnceAndTheWorkerStopsAtItsNextCheck) {
  TraceJob job;
  const Picture picture = small_poivron();
  auto gate = std::make_shared<Gate>("colours");
  TraceOptions o;
  o.threads = 2;
  o.progress = [gate](const std::string& stage, double) { gate->at(stage); };
  job.start(picture, o);
  gate->wait_reached();
  ASSERT_TRUE(gate->reached());
  EXPECT_EQ(job.state(), TraceJobState::kRunning);
  job.cancel();  // the worker is held at the gate: returning proves cancel() does not wait
  const TraceJobStatus s = job.status();
  EXPECT_EQ(s.state, TraceJobState::kCancelled);
  EXPECT_EQ(job.result(), nullptr);
  gate->open();
  job.wait();
  EXPECT_FALSE(gate->timed_out()) << "cancel() waited for the worker";
  EXPECT_EQ(gate->last(), "colours") << "the cancelled trace went on to a later stage";
  EXPECT_EQ(job.state(), TraceJobState::kCancelled);  // what the worker returned does not change it
  EXPECT_EQ(job.result(), nullptr);
}

// A second start while the first trace is held at its gate: start() returns (it does not wait
// for the first worker), the state is the second trace's, and its result is the second
// picture's (the first is dropped).
TEST(TraceJob, ASecondStartReplacesTheFirst) {
  Result<Picture> big = read_picture(std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.png");
  ASSERT_TRUE(big.ok());
  const Picture small = small_poivron();
  TraceJob job;
  auto gate = std::make_shared<Gate>("edges");
  TraceOptions first;
  first.threads = 2;
  first.progress = [gate](const std::string& stage, double) { gate->at(stage); };
  job.start(*big, first);
  gate->wait_reached();
  job.start(small, budget_options());
  EXPECT_FALSE(gate->timed_out()) << "start() waited for the first trace";
  TraceJobStatus s = job.status();
  EXPECT_EQ(s.run, 2u);
  gate->open();
  s = poll_until_ended(job);
  ASSERT_EQ(s.state, TraceJobState::kDone) << s.error;
  std::shared_ptr<const TraceResult> r = job.result();
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->document.width, small.width);
  EXPECT_EQ(r->document.height, small.height);
  EXPECT_LE(r->report.segments, 100);
  job.wait();  // the first worker, cancelled, has ended too
  EXPECT_EQ(job.result(), r);
  EXPECT_EQ(gate->last(), "edges") << "the replaced trace went on";
}

// A picture the tracer refuses (1 × 1): the state is failed, with the tracer's message.
TEST(TraceJob, AFailureIsReportedWithTheTracersMessage) {
  Picture one;
  one.width = one.height = 1;
  one.rgb = {0.5f, 0.5f, 0.5f};
  TraceJob job;
  job.start(one, {});
  const TraceJobStatus s = poll_until_ended(job);
  EXPECT_EQ(s.state, TraceJobState::kFailed);
  EXPECT_NE(s.error.find("too small"), std::string::npos) << s.error;
  EXPECT_EQ(job.result(), nullptr);
  // A new start after a failure traces as usual.
  job.start(small_poivron(), budget_options());
  EXPECT_EQ(poll_until_ended(job).state, TraceJobState::kDone);
}

// Destroying a job while its trace runs (and with a cancelled one still ending) cancels and
// joins: no crash, no thread left behind (under the sanitizers too); neither worker goes on to
// a later stage than the one it was in.
TEST(TraceJob, DestroyingARunningJobIsSafe) {
  const Picture picture = small_poivron();
  auto first = std::make_shared<Gate>("edges"), second = std::make_shared<Gate>("edges");
  {
    auto job = std::make_unique<TraceJob>();
    TraceOptions o;
    o.threads = 2;
    o.progress = [first](const std::string& stage, double) { first->at(stage); };
    job->start(picture, o);
    first->wait_reached();
    o.progress = [second](const std::string& stage, double) { second->at(stage); };
    job->start(picture, o);  // the first, cancelled, still held
    second->wait_reached();
    std::thread opener([&] {
      first->open();
      second->open();
    });
    job.reset();  // cancels the second, joins both
    opener.join();
  }
  EXPECT_FALSE(first->timed_out());
  EXPECT_FALSE(second->timed_out());
  EXPECT_EQ(first->last(), "edges");
  EXPECT_EQ(second->last(), "edges");
}

}  // namespace
}  // namespace dcshape
