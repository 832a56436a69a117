// FrameSink: where an animation's frames go — numbered PNG files, one animated PNG, or a video —
// chosen by the output's name, as `dcshape animate -o OUT` and the editor's Export video take it.
//
// Index: frame_pattern · frame_path · FrameSink (open · add · finish · kind) · render_frames.
//
// OUT is a folder (frames go in it as 0000.png, 0001.png, …), a printf pattern of one integer
// ending in .png ("frames/%04d.png"), OUT.png (an APNG, render/apng_writer.h), or OUT.mp4 /
// OUT.webm (render/video_writer.h). A single file appears only when finish() succeeds; numbered
// frames are written one by one (each atomically), so a failure leaves the frames before it.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "dcshape/animate/animation_frames.h"
#include "dcshape/render/image.h"
#include "dcshape/util/result.h"

namespace dcshape {

class ApngWriter;
class VideoWriter;
class ThreadPool;

/// OUT as a printf pattern of one integer: OUT itself if it holds one conversion (%d, %04d, …)
/// and ends in `kind` (".png", ".xml"), else the folder OUT with %04d`kind` in it. Errors name OUT:
/// another extension, a pattern with other conversions or another ending.
Result<std::string> frame_pattern(const std::string& out, const std::string& kind);
/// `pattern` (frame_pattern's) with `frame` in it.
std::string frame_path(const std::string& pattern, int frame);

class FrameSink {
 public:
  enum class Kind { kPngFrames, kApng, kVideo };
  /// Opens OUT for frames `first` … `last` of width × height pixels at `fps`; makes the frames'
  /// folder. Errors name OUT: an output kind not supported, a folder that cannot be made, the
  /// writers' errors.
  static Result<std::unique_ptr<FrameSink>> open(const std::string& out, int width, int height, int first, int last,
                                                 double fps);
  ~FrameSink();
  Kind kind() const { return kind_; }
  /// "png frames", "apng", "mp4" or "webm".
  std::string format() const;
  /// The pattern (numbered frames) or the file.
  const std::string& target() const { return target_; }
  /// Frame `frame` (first … last, in order): width × height, 3 channels.
  Status add(int frame, const Image8& image, ThreadPool* pool = nullptr);
  /// After the last frame: a single file is put in place.
  Status finish();

 private:
  FrameSink() = default;
  Kind kind_ = Kind::kPngFrames;
  std::string target_, container_;
  std::unique_ptr<ApngWriter> apng_;
  std::unique_ptr<VideoWriter> video_;
};

/// What one frame of render_frames took, ms.
struct FrameTimes {
  int frame = 0;
  double update_ms = 0, render_ms = 0, encode_ms = 0;
};

/// Renders frames `first` … `last` of `frames` with `options` into `sink` and finishes it.
/// `on_frame` (optional) is called after each frame with its times; returning false cancels
/// (Error "cancelled"; a single file is not put in place). Errors name the frame.
Status render_frames(AnimationFrames& frames, int first, int last, const RenderOptions& options, FrameSink& sink,
                     ThreadPool* pool, const std::function<bool(const FrameTimes&)>& on_frame = {});

}  // namespace dcshape
