// Atomic file writing and bounded file reading (POSIX).
//
// Index: error helpers · current_umask · write_file_atomically · read_file.
//
// write_file_atomically follows the usual recipe: a temporary file created with mkstemp in the
// target's own folder (rename is only atomic within one file system), every byte written and
// fsync'ed, rename over the target, then fsync of the folder so that the rename itself survives
// a crash. Until the rename the target is untouched, so any failure leaves the old file intact.
#include "dcshape/formats/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

namespace dcshape {

namespace {

// The OS's reason for errno value `e`. std::system_category is thread-safe, unlike strerror.
std::string reason(int e) { return std::system_category().message(e); }

Error io_error(const std::string& what, const std::string& path, int e) {
  return Error{what + " '" + path + "': " + reason(e)};
}

// The folder part of `path` ("." when there is none) and the file name part.
std::pair<std::string, std::string> split_path(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return {".", path};
  if (slash == 0) return {"/", path.substr(1)};
  return {path.substr(0, slash), path.substr(slash + 1)};
}

// The process umask, read from /proc/self/status. The classic umask(0)/umask(old) dance would
// briefly change process-wide state and race with other threads creating files.
mode_t current_umask() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("Umask:", 0) == 0) {
      return static_cast<mode_t>(std::strtoul(line.c_str() + 6, nullptr, 8));
    }
  }
  return 022;  // the common default when /proc is unavailable
}

// Writes all of `bytes` to `fd`, retrying on partial writes and EINTR. Returns 0 or an errno.
int write_all(int fd, std::string_view bytes) {
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return 0;
}

// The file that `path` finally names: rename() over a symbolic link would replace the link
// itself, so a link to an existing file is followed and its target is replaced instead.
std::string resolve_link(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return path;
  char resolved[PATH_MAX];
  if (::realpath(path.c_str(), resolved) == nullptr) return path;
  return resolved;
}

}  // namespace

Result<std::unique_ptr<AtomicFileWriter>> AtomicFileWriter::open(const std::string& requested_path) {
  if (requested_path.empty()) return Error{"cannot write a file with an empty name"};
  const std::string path = resolve_link(requested_path);
  const auto [folder, file] = split_path(path);
  if (file.empty()) return Error{"cannot write '" + requested_path + "': the name is a folder"};

  // A replaced file keeps its permissions; a new one gets what open(0666) would give.
  mode_t mode = 0666 & ~current_umask();
  struct stat existing {};
  if (::stat(path.c_str(), &existing) == 0) {
    if (S_ISDIR(existing.st_mode)) {
      return Error{"cannot write '" + requested_path + "': it is a folder"};
    }
    mode = existing.st_mode & 07777;
  }

  // Hidden, and named after the target, so that a leftover from a crash is recognizable.
  std::string temp = folder + "/." + file + ".tmp.XXXXXX";
  std::vector<char> name(temp.begin(), temp.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) {
    return Error{"cannot write '" + requested_path + "': cannot create a temporary file in '" +
                 folder + "': " + reason(errno)};
  }
  std::unique_ptr<AtomicFileWriter> w(new AtomicFileWriter);
  w->requested_ = requested_path;
  w->path_ = path;
  w->folder_ = folder;
  w->temp_.assign(name.data());
  w->fd_ = fd;
  if (::fchmod(fd, mode) != 0) return w->fail("cannot set permissions", errno).error();
  return w;
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ >= 0) ::close(fd_);
  if (!temp_.empty()) ::unlink(temp_.c_str());
}

Status AtomicFileWriter::fail(const std::string& step, int e) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temp_.empty()) ::unlink(temp_.c_str());
  temp_.clear();
  return Error{"cannot write '" + requested_ + "': " + step + ": " + reason(e)};
}

Status AtomicFileWriter::append(std::string_view bytes) {
  if (fd_ < 0) return Error{"cannot write '" + requested_ + "': the file was already closed"};
  if (const int e = write_all(fd_, bytes); e != 0) return fail("write failed", e);
  return Status::success();
}

Status AtomicFileWriter::commit() {
  if (fd_ < 0) return Error{"cannot write '" + requested_ + "': the file was already closed"};
  if (::fsync(fd_) != 0) return fail("fsync failed", errno);
  // close() can report a deferred write error (NFS, quota): it must not be ignored.
  const int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0) return fail("close failed", errno);
  if (::rename(temp_.c_str(), path_.c_str()) != 0) return fail("rename failed", errno);
  temp_.clear();

  // The new file is in place; syncing the folder makes the rename durable. File systems that
  // cannot sync a folder say EINVAL; that is not a failure of this write.
  const int dir = ::open(folder_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    const int r = ::fsync(dir);
    const int e = errno;
    ::close(dir);
    if (r != 0 && e != EINVAL && e != EROFS) {
      return Error{"wrote '" + requested_ + "', but syncing its folder '" + folder_ +
                   "' failed, so the change may not survive a crash: " + reason(e)};
    }
  }
  return Status::success();
}

Status write_file_atomically(const std::string& requested_path, std::string_view bytes) {
  Result<std::unique_ptr<AtomicFileWriter>> w = AtomicFileWriter::open(requested_path);
  if (!w) return w.error();
  if (Status s = (*w)->append(bytes); !s) return s;
  return (*w)->commit();
}

Result<std::string> read_file(const std::string& path, std::size_t max_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return io_error("cannot open", path, errno);
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    return io_error("cannot read", path, e);
  }
  if (S_ISDIR(st.st_mode)) {
    ::close(fd);
    return Error{"cannot read '" + path + "': it is a folder, not a file"};
  }
  auto too_large = [&]() {
    return Error{"cannot read '" + path + "': the file is larger than the limit of " +
                 std::to_string(max_bytes) + " bytes"};
  };
  if (S_ISREG(st.st_mode) && static_cast<unsigned long long>(st.st_size) > max_bytes) {
    ::close(fd);
    return too_large();
  }

  // The size from fstat is only a hint (pipes report 0, files may grow while read): read until
  // end of file, but never more than max_bytes + 1.
  std::string bytes;
  if (S_ISREG(st.st_mode)) bytes.reserve(static_cast<std::size_t>(st.st_size));
  char chunk[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      return io_error("cannot read", path, e);
    }
    if (n == 0) break;
    if (bytes.size() + static_cast<std::size_t>(n) > max_bytes) {
      ::close(fd);
      return too_large();
    }
    bytes.append(chunk, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return bytes;
}

}  // namespace dcshape
