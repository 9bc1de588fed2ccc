#include "keyframes/io/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "fixtures.h"

namespace sg {
namespace {

namespace fs = std::filesystem;

// Every entry of a directory, so a test can tell that no temporary was left behind.
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

std::string save_error(const std::string& path, const std::string& contents) {
  try {
    write_file_atomically(path, contents);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(AtomicFile, CreatesANewFile) {
  const test::TempDir dir;
  const std::string path = dir.file("motion.json");
  write_file_atomically(path, "{\"a\": 1}\n");
  EXPECT_EQ(test::read_file(path), "{\"a\": 1}\n");
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"motion.json"});
}

TEST(AtomicFile, ReplacesAnExistingFileKeepingItsPermissions) {
  const test::TempDir dir;
  const std::string path = dir.file("motion.json");
  test::write_file(path, "old contents that are longer than the new ones");
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  write_file_atomically(path, "new");
  EXPECT_EQ(test::read_file(path), "new");
  EXPECT_EQ(fs::status(path).permissions(),
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"motion.json"});
}

TEST(AtomicFile, WritesEmptyAndBinaryContents) {
  const test::TempDir dir;
  const std::string path = dir.file("data");
  const std::string binary("a\0b\xff", 4);
  write_file_atomically(path, binary);
  EXPECT_EQ(test::read_file(path), binary);
  write_file_atomically(path, "");
  EXPECT_EQ(test::read_file(path), "");
}

TEST(AtomicFile, MissingDirectoryFailsWithTheSystemReason) {
  const test::TempDir dir;
  const std::string path = dir.file("no_such_dir/motion.json");
  EXPECT_EQ(save_error(path, "x"), path + ": cannot save: No such file or directory");
  EXPECT_TRUE(entries(dir.path()).empty());
}

TEST(AtomicFile, FailedRenameLeavesTheOldContentsAndNoTemporary) {
  // A non-empty directory at the target path cannot be replaced by a file, even by root: the
  // data is written and synced, and only the final rename fails.
  const test::TempDir dir;
  const std::string path = dir.file("motion.json");
  fs::create_directory(path);
  test::write_file(path + "/inside", "precious");
  EXPECT_EQ(save_error(path, "new contents"), path + ": cannot save: Is a directory");
  EXPECT_TRUE(fs::is_directory(path));
  EXPECT_EQ(test::read_file(path + "/inside"), "precious");
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"motion.json"});
}

TEST(AtomicFileDeathTest, FailedWriteLeavesTheOldFileIntact) {
  // A file size limit makes write() fail part-way (EFBIG) whatever the user's privileges. It is
  // set in a child process so that the test runner itself is unaffected.
  const test::TempDir dir;
  const std::string path = dir.file("motion.json");
  test::write_file(path, "old");
  const auto save_under_size_limit = [&] {
    std::signal(SIGXFSZ, SIG_IGN);  // get EFBIG instead of being killed
    const rlimit limit{1024, 1024};
    setrlimit(RLIMIT_FSIZE, &limit);
    const std::string message = save_error(path, std::string(4096, 'x'));
    std::exit(message == path + ": cannot save: File too large" ? 0 : 1);
  };
  EXPECT_EXIT(save_under_size_limit(), ::testing::ExitedWithCode(0), "");
  EXPECT_EQ(test::read_file(path), "old");
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"motion.json"});
}

TEST(AtomicFile, RepeatedSavesLeaveOnlyTheFile) {
  const test::TempDir dir;
  const std::string path = dir.file("m.json");
  for (int i = 0; i < 5; ++i) write_file_atomically(path, std::to_string(i));
  EXPECT_EQ(test::read_file(path), "4");
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"m.json"});
}

}  // namespace
}  // namespace sg
