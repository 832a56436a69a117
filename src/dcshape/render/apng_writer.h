// ApngWriter: an animated PNG (APNG: acTL, fcTL and fdAT chunks over a PNG), written frame by
// frame so that memory holds one frame at a time. Browsers and most viewers play it; a reader
// that knows only PNG shows its first frame. Frames are encoded as encode_png encodes an image.
#pragma once

#include <memory>
#include <string>

#include "dcshape/formats/atomic_file.h"
#include "dcshape/render/image.h"
#include "dcshape/util/result.h"
#include "dcshape/util/thread_pool.h"

namespace dcshape {

class ApngWriter {
 public:
  /// Starts an animated 8-bit RGB PNG of `frames` frames of width × height pixels at `fps`
  /// frames per second (> 0), looping forever, at `path` (written atomically: the file appears
  /// only when finish() succeeds). A frame lasts the 16-bit fraction nearest 1 / fps seconds.
  static Result<std::unique_ptr<ApngWriter>> open(const std::string& path, int width, int height, int frames, double fps);
  ~ApngWriter();

  /// The next frame: width × height, 3 channels.
  Status add_frame(const Image8& frame, ThreadPool* pool = nullptr);
  /// After the last frame: ends the file and puts it in place. An Error if frames are missing.
  Status finish();

 private:
  ApngWriter() = default;
  std::unique_ptr<AtomicFileWriter> file_;
  std::string path_;
  int width_ = 0, height_ = 0, frames_ = 0, added_ = 0;
  unsigned delay_num_ = 1, delay_den_ = 24;
  unsigned sequence_ = 0;
};

}  // namespace dcshape
