// TraceJob: a picture traced (trace/tracer.h) on a worker thread while the editor goes on
// drawing; the editor's Trace panel reads its state every frame.
//
// Index: TraceJobState · TraceJobStatus · TraceJob (start · cancel · status · result · wait).
//
// One trace is current at a time. start() while one runs cancels it and starts the new one at
// once: the old worker is not waited for (it stops at the tracer's next cancel check, between
// stages or after a colour-fit iteration, and is joined later: by the next start(), cancel()
// or wait(), or the destructor). cancel() likewise returns at once, the state already
// kCancelled. Every member function may be called from any thread; no UI is involved.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "dcshape/formats/picture.h"
#include "dcshape/trace/tracer.h"

namespace dcshape {

enum class TraceJobState {
  kIdle,       ///< nothing started yet
  kRunning,    ///< the current trace runs on the worker (stage and fraction say how far)
  kDone,       ///< it finished: result() holds its TraceResult
  kFailed,     ///< it failed: TraceJobStatus::error says why (the tracer's message)
  kCancelled,  ///< cancel() stopped it (nothing is kept)
};

/// What the UI draws each frame; a copy, valid however the job goes on.
struct TraceJobStatus {
  TraceJobState state = TraceJobState::kIdle;
  std::string stage;      ///< the tracer's stage ("edges", "chains", … "done"), "" before the first
  double fraction = 0.0;  ///< of the whole trace done, 0 … 1
  std::string error;      ///< kFailed: the tracer's message ("trace: a picture of 1 × 1 …")
  /// Seconds since the current trace started (running), or that it took (done, failed,
  /// cancelled: to the cancel); 0 when idle.
  double seconds = 0.0;
  std::uint64_t run = 0;  ///< how many traces were started (the current one's number; 0: none)
};

class TraceJob {
 public:
  /// Idle: nothing runs.
  TraceJob() = default;
  /// Cancels the current trace and joins every worker (a cancelled trace ends at its next
  /// check: within a stage, so tens of milliseconds on a 512² picture).
  ~TraceJob();
  TraceJob(const TraceJob&) = delete;
  TraceJob& operator=(const TraceJob&) = delete;

  /// Traces `picture` (width × height pixels, rgb in [0, 1], alpha composited over
  /// options.background; at least 2 × 2 for the tracer to accept it) with `options` on a new
  /// worker thread; the state becomes kRunning at once. A trace that runs is cancelled first
  /// and left to end on its own (not waited for). options.cancel is not used (cancel() stops
  /// the trace); options.progress, if set, is called too, on the worker thread.
  void start(Picture picture, TraceOptions options);
  /// Stops the current trace: the state becomes kCancelled at once and the worker ends at the
  /// tracer's next check, not waited for. Nothing happens unless a trace runs.
  void cancel();
  /// The current trace's state, stage and fraction.
  TraceJobStatus status() const;
  TraceJobState state() const { return status().state; }
  /// The current trace's result once it is kDone (the document of the picture's size, its
  /// report and render); null in every other state. Shared: it stays valid after another start.
  std::shared_ptr<const TraceResult> result() const;
  /// Blocks until the current trace has ended (done, failed or cancelled) and every cancelled
  /// worker has ended too, joining them all (tests, replays, shutdown).
  void wait();

 private:
  struct Run;  // one trace: its flags, progress and outcome, shared with its worker
  void retire_locked();  // the current run, cancelled, to retired_ (mutex_ held)
  void reap_locked();    // joins the retired workers that have ended (mutex_ held)

  mutable std::mutex mutex_;
  std::shared_ptr<Run> run_;
  std::thread worker_;
  std::vector<std::pair<std::shared_ptr<Run>, std::thread>> retired_;  // cancelled, still ending
  std::uint64_t runs_ = 0;
};

}  // namespace dcshape
