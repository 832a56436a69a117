// PngStreamWriter: a PNG written band of rows by band of rows, so that an image of any size is
// made in bounded memory (tiled exports). The encoding is encode_png's ("up" filter, zlib level
// 3, strips deflated in parallel, png_encode.cpp): the same pixels decode from either.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "dcshape/formats/atomic_file.h"
#include "dcshape/render/image.h"
#include "dcshape/util/result.h"
#include "dcshape/util/thread_pool.h"

namespace dcshape {

class PngStreamWriter {
 public:
  /// Starts an 8-bit RGB PNG of width × height pixels at `path` (written atomically: the file
  /// appears only when finish() succeeds), with `text` as tEXt chunks (key, value; Latin-1).
  static Result<std::unique_ptr<PngStreamWriter>> open(
      const std::string& path, int width, int height,
      const std::vector<std::pair<std::string, std::string>>& text = {});
  ~PngStreamWriter();

  /// Appends the next rows, top to bottom: `rows` is width pixels wide, RGB, any height.
  Status write_rows(const Image8& rows, ThreadPool* pool = nullptr);
  /// After the last row: ends the file and puts it in place. An Error if rows are missing.
  Status finish();

  int rows_written() const { return rows_done_; }

 private:
  PngStreamWriter() = default;
  std::unique_ptr<AtomicFileWriter> file_;
  std::string path_;
  int width_ = 0, height_ = 0, rows_done_ = 0;
  unsigned long adler_ = 1;
  std::vector<std::uint8_t> above_;  // the last row written (the "up" filter's row above)
};

}  // namespace dcshape
