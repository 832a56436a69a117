// VideoWriter: a video file of RGB frames, encoded by FFmpeg's libraries (libavcodec,
// libavformat, libswscale from Debian): H.264 (libx264) in MP4 for ".mp4", VP9 (libvpx) in
// WebM for ".webm". Written to a temporary file beside the target and renamed into place by
// finish(), so a failed or cancelled export leaves no half-written video.
//
// Index: video_container_of · VideoWriter (open · add_frame · finish).
//
// The picture is converted to YUV 4:2:0 (BT.601, limited range, as players expect), which needs
// even sides: an odd width or height is padded by repeating the last column or row.
// Quality: H.264 at CRF 18 (preset "medium"), VP9 at CRF 24; smooth frames decode at 38–39 dB
// PSNR against the RGB given (tests/render/video_writer_test.cpp), poivron's at 40–45 dB.
#pragma once

#include <memory>
#include <string>

#include "dcshape/render/image.h"
#include "dcshape/util/result.h"

namespace dcshape {

/// "mp4" or "webm" for a path ending in .mp4 or .webm (any case), else "".
std::string video_container_of(const std::string& path);

class VideoWriter {
 public:
  /// Starts a video of width × height pixels (≥ 2 each) at `fps` frames per second (> 0) at
  /// `path` (.mp4 or .webm). Errors name the path: another extension, an encoder missing from
  /// the FFmpeg build, a folder that cannot be written.
  static Result<std::unique_ptr<VideoWriter>> open(const std::string& path, int width, int height, double fps);
  ~VideoWriter();

  /// Encodes the next frame: width × height, 3 channels.
  Status add_frame(const Image8& frame);
  /// Flushes the encoder, writes the container's index and puts the file in place.
  Status finish();

  /// The video's frame size (the frames' sides rounded up to even).
  int coded_width() const;
  int coded_height() const;

 private:
  VideoWriter();
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace dcshape
