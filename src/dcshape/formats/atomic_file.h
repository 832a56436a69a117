// Atomic file writing: a write that fails never destroys the file it replaces.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include "dcshape/util/result.h"

namespace dcshape {

/// Writes `bytes` to `path` atomically: a temporary file in the same folder, fsync, rename over
/// `path`, fsync of the folder. On any failure the temporary file is removed, `path` is left as
/// it was, and the Error names the path and the OS's reason.
Status write_file_atomically(const std::string& path, std::string_view bytes);

/// The same for a file written piece by piece (a streamed PNG): append() to a temporary file
/// beside `path`, commit() to fsync and rename it over `path`. Destroyed without a commit, or
/// after any failed step, the temporary file is removed and `path` is untouched.
class AtomicFileWriter {
 public:
  static Result<std::unique_ptr<AtomicFileWriter>> open(const std::string& path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  Status append(std::string_view bytes);
  Status commit();

 private:
  AtomicFileWriter() = default;
  Status fail(const std::string& step, int error);
  std::string requested_, path_, folder_, temp_;
  int fd_ = -1;
};

/// read_file's default size limit: 1 GiB, far beyond any diffusion-curve file.
inline constexpr std::size_t kDefaultMaxFileBytes = std::size_t(1) << 30;

/// Reads a whole file. Fails with a message naming the path if it cannot be opened, is a folder
/// or is larger than `max_bytes`.
Result<std::string> read_file(const std::string& path,
                              std::size_t max_bytes = kDefaultMaxFileBytes);

}  // namespace dcshape
