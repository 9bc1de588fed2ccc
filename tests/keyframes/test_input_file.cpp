// read_input_file(): what every loader refuses before it parses anything.
#include "keyframes/io/input_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "fixtures.h"
#include "keyframes/io/input_error.h"

namespace sg {
namespace {

InputError error_reading(const std::string& path, std::size_t max_bytes = kMaxInputFileBytes) {
  try {
    read_input_file(path, max_bytes);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "read " << path;
  return InputError("", -1, "");
}

TEST(InputFile, ReadsAWholeFileUpToTheLimit) {
  const test::TempDir dir;
  test::write_file(dir.file("a.txt"), "12345");
  EXPECT_EQ(read_input_file(dir.file("a.txt"), 5), "12345");
}

TEST(InputFile, MissingFilesAndFoldersNameTheWholeFile) {
  const test::TempDir dir;
  InputError e = error_reading(dir.file("missing.json"));
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(e.reason(), "cannot open file: No such file or directory");
  e = error_reading(dir.path().string());
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(e.reason(), "cannot open file: Is a directory");
}

// A sparse file: a gigabyte on paper, nothing on disk, refused from its size alone (reading
// it would take seconds).
TEST(InputFile, AnOversizedFileIsRefusedBeforeReading) {
  const test::TempDir dir;
  const std::string huge = dir.file("huge.json");
  test::write_file(huge, "");
  std::filesystem::resize_file(huge, std::uintmax_t{1} << 30);
  const InputError e = error_reading(huge);
  EXPECT_EQ(e.file(), huge);
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(e.reason(),
            "file too large (more than 64 MiB; sensegraph files are far smaller: wrong file?)");
  EXPECT_EQ(error_reading(huge, 1024).reason().rfind("file too large (more than 1 KiB;", 0), 0u);
}

// /proc files report a size of 0: the limit must hold on what is actually read.
TEST(InputFile, TheLimitHoldsForFilesWithoutASize) {
  const InputError e = error_reading("/proc/self/maps", 16);
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(e.reason().rfind("file too large (more than 16 bytes;", 0), 0u) << e.reason();
}

}  // namespace
}  // namespace sg
