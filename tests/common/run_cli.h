// Runs the dcshape command-line tool from a test, capturing its output and exit status.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace dcshape::testing {

struct CliRun {
  int status = -1;  ///< exit status, −1 if the process did not exit normally
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// Runs `dcshape ARGS` (ARGS already shell-quoted) with the binary baked in at build time.
inline CliRun run_cli(const std::string& args) {
  static std::atomic<int> counter{0};
  const std::filesystem::path err_file =
      std::filesystem::temp_directory_path() /
      ("dcshape_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".err");
  const std::string cmd =
      std::string("'") + DCSHAPE_CLI_PATH + "' " + args + " 2>'" + err_file.string() + "'";
  CliRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream e(err_file);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  std::filesystem::remove(err_file);
  return r;
}

}  // namespace dcshape::testing
