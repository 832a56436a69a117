// Atomic writing and bounded reading. Tests may run as root, for whom permission bits do not
// stop a write, so failures are provoked with missing folders, folders in the way and the file
// size limit (RLIMIT_FSIZE binds root too).
#include "dcshape/formats/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <csignal>
#include <string>
#include <vector>

#include "formats/format_test_util.h"

namespace dcshape {
namespace {

using testing::expect_error;
using testing::slurp;
using testing::spit;
using testing::TempDir;
namespace fs = testing::fs;

// Names of everything in `dir`, so that a leftover temporary file is seen.
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(WriteFileAtomically, CreatesANewFileAndLeavesNothingElse) {
  TempDir dir;
  ASSERT_TRUE(write_file_atomically(dir.file("new.xml"), "hello").ok());
  EXPECT_EQ(slurp(dir.file("new.xml")), "hello");
  EXPECT_EQ(listing(dir.path()), (std::vector<std::string>{"new.xml"}));
}

TEST(WriteFileAtomically, ReplacesAnExistingFileAndKeepsItsPermissions) {
  TempDir dir;
  spit(dir.file("doc.xml"), "old");
  ASSERT_EQ(::chmod(dir.file("doc.xml").c_str(), 0640), 0);
  ASSERT_TRUE(write_file_atomically(dir.file("doc.xml"), std::string(100000, 'n')).ok());
  EXPECT_EQ(slurp(dir.file("doc.xml")), std::string(100000, 'n'));
  struct stat st {};
  ASSERT_EQ(::stat(dir.file("doc.xml").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
  EXPECT_EQ(listing(dir.path()), (std::vector<std::string>{"doc.xml"}));
}

TEST(WriteFileAtomically, WritesEmptyAndBinaryContents) {
  TempDir dir;
  ASSERT_TRUE(write_file_atomically(dir.file("empty"), "").ok());
  EXPECT_EQ(slurp(dir.file("empty")), "");
  const std::string binary("a\0b\r\n\xff", 6);
  ASSERT_TRUE(write_file_atomically(dir.file("binary"), binary).ok());
  EXPECT_EQ(slurp(dir.file("binary")), binary);
}

TEST(WriteFileAtomically, FollowsASymbolicLinkInsteadOfReplacingIt) {
  TempDir dir;
  spit(dir.file("target.xml"), "old");
  fs::create_symlink(dir.file("target.xml"), dir.file("link.xml"));
  ASSERT_TRUE(write_file_atomically(dir.file("link.xml"), "new").ok());
  EXPECT_TRUE(fs::is_symlink(dir.file("link.xml")));
  EXPECT_EQ(slurp(dir.file("target.xml")), "new");
}

TEST(WriteFileAtomically, MissingFolderFailsWithPathAndReason) {
  TempDir dir;
  const std::string path = dir.file("no/such/folder/out.xml");
  expect_error(write_file_atomically(path, "x"), {path, "No such file or directory"});
  EXPECT_EQ(listing(dir.path()), std::vector<std::string>{});
}

TEST(WriteFileAtomically, FolderInTheWayFailsAndIsLeftAlone) {
  TempDir dir;
  fs::create_directory(dir.file("out.xml"));
  spit(dir.file("out.xml/inside"), "keep");
  expect_error(write_file_atomically(dir.file("out.xml"), "x"), {dir.file("out.xml"), "folder"});
  EXPECT_EQ(slurp(dir.file("out.xml/inside")), "keep");
  EXPECT_EQ(listing(dir.path()), (std::vector<std::string>{"out.xml"}));
}

TEST(WriteFileAtomically, ParentThatIsAFileFails) {
  TempDir dir;
  spit(dir.file("plain"), "keep");
  expect_error(write_file_atomically(dir.file("plain/out.xml"), "x"),
               {dir.file("plain/out.xml"), "Not a directory"});
  EXPECT_EQ(slurp(dir.file("plain")), "keep");
}

TEST(WriteFileAtomically, FailedWriteLeavesTheOldFileIntactAndNoTemporaryFile) {
  TempDir dir;
  spit(dir.file("doc.xml"), "old contents");
  // Exceeding RLIMIT_FSIZE makes write() fail with EFBIG once SIGXFSZ is ignored.
  struct rlimit saved {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  struct rlimit small = saved;
  small.rlim_cur = 4096;
  void (*old_handler)(int) = std::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const Status s = write_file_atomically(dir.file("doc.xml"), std::string(1 << 20, 'x'));
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
  expect_error(s, {dir.file("doc.xml"), "write failed", "File too large"});
  EXPECT_EQ(slurp(dir.file("doc.xml")), "old contents");
  EXPECT_EQ(listing(dir.path()), (std::vector<std::string>{"doc.xml"}));
}

TEST(WriteFileAtomically, ReadOnlyFolderFailsForOrdinaryUsers) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
  TempDir dir;
  fs::create_directory(dir.file("ro"));
  spit(dir.file("ro/doc.xml"), "old");
  ASSERT_EQ(::chmod(dir.file("ro").c_str(), 0500), 0);
  const Status s = write_file_atomically(dir.file("ro/doc.xml"), "new");
  ::chmod(dir.file("ro").c_str(), 0700);
  expect_error(s, {dir.file("ro/doc.xml"), "Permission denied"});
  EXPECT_EQ(slurp(dir.file("ro/doc.xml")), "old");
}

TEST(WriteFileAtomically, EmptyNameFails) {
  expect_error(write_file_atomically("", "x"), {"empty name"});
}

TEST(ReadFile, ReadsExactBytes) {
  TempDir dir;
  const std::string bytes("x\0y\r\n", 5);
  spit(dir.file("f"), bytes);
  Result<std::string> r = read_file(dir.file("f"));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(*r, bytes);
}

TEST(ReadFile, MissingFileNamesThePathAndReason) {
  expect_error(read_file("/nonexistent/f.xml"), {"/nonexistent/f.xml", "No such file"});
}

TEST(ReadFile, FolderIsRefused) {
  TempDir dir;
  expect_error(read_file(dir.path().string()), {dir.path().string(), "folder"});
}

TEST(ReadFile, SizeLimit) {
  TempDir dir;
  spit(dir.file("big"), std::string(2000, 'b'));
  expect_error(read_file(dir.file("big"), 1999),
               {dir.file("big"), "larger than the limit of 1999"});
  EXPECT_TRUE(read_file(dir.file("big"), 2000).ok());
}

}  // namespace
}  // namespace dcshape
