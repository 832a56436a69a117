// Measuring: the machine's name, peak memory, medians, a millisecond clock, and running a piece
// of work in a forked child (so that each dataset's peak memory is its own). Shared by the
// benchmark programs and `dcshape bench`.
#pragma once

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <optional>
#include <type_traits>
#include <string>
#include <thread>
#include <vector>

namespace dcshape {

/// "CPU model name, N hardware threads" from /proc/cpuinfo.
inline std::string machine_name() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
}

/// Peak resident set size of this process so far, MiB.
inline double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

inline double now_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Runs `work()` in a forked child and returns its result (a trivially copyable row), so that
/// each dataset's peak memory is its own; nullopt if the child died.
template <class Row, class Work>
std::optional<Row> run_in_child(Work&& work) {
  static_assert(std::is_trivially_copyable_v<Row>);
  int fd[2];
  if (pipe(fd) != 0) return std::nullopt;
  const pid_t pid = fork();
  if (pid < 0) return std::nullopt;
  if (pid == 0) {
    close(fd[0]);
    const Row row = work();
    _exit(write(fd[1], &row, sizeof row) == ssize_t(sizeof row) ? 0 : 2);
  }
  close(fd[1]);
  Row row{};
  const bool got = read(fd[0], &row, sizeof row) == ssize_t(sizeof row);
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!got) return std::nullopt;
  return row;
}

#ifdef NDEBUG
inline constexpr const char* kBuildType = "Release";
#else
inline constexpr const char* kBuildType = "Debug (assertions on: figures are not representative)";
#endif

}  // namespace dcshape
