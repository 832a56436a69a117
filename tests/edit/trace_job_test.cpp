// TraceJob: the tracer on a worker thread as the editor's Trace panel drives it — its result is
// a direct trace()'s, cancel() and a second start() return at once, failures carry the tracer's
// message, and a job destroyed mid-trace joins its workers.
#include "dcshape/edit/trace_job.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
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

// cancel() returns at once with the state cancelled; the worker ends soon after (the tracer's
// next check), and wait() measures when.
TEST(TraceJob, CancelStopsItQuickly) {
  TraceJob job;
  Result<Picture> picture = read_picture(std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.png");
  ASSERT_TRUE(picture.ok());
  TraceOptions o;
  o.threads = 2;
  job.start(*picture, o);  // 512², no budget: about a second and a half
  // Into the colour fit (its iterations are checked one by one), or wherever it got in 2 s.
  const Clock::time_point t0 = Clock::now();
  while (job.status().stage != "colours" && job.state() == TraceJobState::kRunning && seconds_since(t0) < 2)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_EQ(job.state(), TraceJobState::kRunning) << "the trace ended before it could be cancelled";
  const std::string stage = job.status().stage;
  const Clock::time_point c0 = Clock::now();
  job.cancel();
  const double cancel_ms = 1000 * seconds_since(c0);
  const TraceJobStatus s = job.status();
  EXPECT_EQ(s.state, TraceJobState::kCancelled);
  EXPECT_EQ(job.result(), nullptr);
  job.wait();
  const double ended_ms = 1000 * seconds_since(c0);
  std::printf("cancelled in stage '%s': cancel() returned in %.3f ms, the worker ended %.0f ms after it\n", stage.c_str(),
              cancel_ms, ended_ms);
  EXPECT_LT(cancel_ms, 5.0);
  EXPECT_LT(ended_ms, 500.0);
  EXPECT_EQ(job.state(), TraceJobState::kCancelled);  // what the worker returned does not change it
  EXPECT_EQ(job.result(), nullptr);
}

// A second start while the first runs: start() does not wait for the first worker, the state is
// the second trace's, and its result is the second picture's (the first is dropped).
TEST(TraceJob, ASecondStartReplacesTheFirst) {
  Result<Picture> big = read_picture(std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.png");
  ASSERT_TRUE(big.ok());
  const Picture small = small_poivron();
  TraceJob job;
  TraceOptions first;
  first.threads = 2;
  job.start(*big, first);
  const Clock::time_point t0 = Clock::now();
  while (job.status().stage.empty() && seconds_since(t0) < 2) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const Clock::time_point s0 = Clock::now();
  job.start(small, budget_options());
  const double start_ms = 1000 * seconds_since(s0);
  std::printf("a start over a running trace returned in %.2f ms\n", start_ms);
  EXPECT_LT(start_ms, 50.0) << "start() waited for the first trace";
  TraceJobStatus s = job.status();
  EXPECT_EQ(s.run, 2u);
  s = poll_until_ended(job);
  ASSERT_EQ(s.state, TraceJobState::kDone) << s.error;
  std::shared_ptr<const TraceResult> r = job.result();
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->document.width, small.width);
  EXPECT_EQ(r->document.height, small.height);
  EXPECT_LE(r->report.segments, 100);
  job.wait();  // the first worker, cancelled, has ended too
  EXPECT_EQ(job.result(), r);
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
// joins: no crash, no thread left behind (under the sanitizers too), and soon.
TEST(TraceJob, DestroyingARunningJobIsSafe) {
  Result<Picture> picture = read_picture(std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.png");
  ASSERT_TRUE(picture.ok());
  double destroy_ms = 0;
  {
    auto job = std::make_unique<TraceJob>();
    TraceOptions o;
    o.threads = 2;
    job->start(*picture, o);
    job->start(*picture, o);  // the first, cancelled, still ending
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const Clock::time_point t0 = Clock::now();
    job.reset();
    destroy_ms = 1000 * seconds_since(t0);
  }
  std::printf("destroying a job with a running trace and a cancelled one: %.0f ms\n", destroy_ms);
  EXPECT_LT(destroy_ms, 1000.0);
}

}  // namespace
}  // namespace dcshape
