// `sensegraph snapshot` end to end: the executable runs headless and writes a PNG that decodes
// to the requested size and shows a picture (not one flat colour); bad options are exit code 2
// and leave no file.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <set>

#include "render/png_io.h"

namespace sg {
namespace {

std::filesystem::path temp_png(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("sg_snapshot_" + std::to_string(::getpid()) + "_" + name + ".png");
}

int run_snapshot(const std::string& options) {
  const std::string command = std::string(SG_SENSEGRAPH_EXE) + " snapshot --motion " +
                              SG_SOURCE_DIR + "/assets/motions/crawl.json " + options +
                              " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(SnapshotCommand, WritesAPictureOfTheRequestedSize) {
  const auto out = temp_png("rough");
  ASSERT_EQ(run_snapshot("--condition rough:2 --time 0.5 --color fsr --width 160 --height 120 "
                         "--out " +
                         out.string()),
            0);
  const Image image = read_png(out.string());
  std::filesystem::remove(out);
  EXPECT_EQ(image.width, 160);
  EXPECT_EQ(image.height, 120);
  std::set<std::array<std::uint8_t, 4>> colours;
  for (int y = 0; y < image.height; y += 3)
    for (int x = 0; x < image.width; x += 3) colours.insert(image.at(x, y));
  EXPECT_GT(colours.size(), 50u);
}

TEST(SnapshotCommand, BadOptionsAreExitCode2AndWriteNothing) {
  const auto out = temp_png("bad");
  EXPECT_EQ(run_snapshot("--camera fisheye --out " + out.string()), 2);
  EXPECT_EQ(run_snapshot("--color rainbow --out " + out.string()), 2);
  EXPECT_EQ(run_snapshot("--time -1 --out " + out.string()), 2);
  EXPECT_EQ(run_snapshot("--width 3 --out " + out.string()), 2);
  EXPECT_EQ(run_snapshot("--condition slope=x --out " + out.string()), 2);
  EXPECT_EQ(run_snapshot(""), 2);  // no --out
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(SnapshotCommand, HelpIsExitCode0) {
  EXPECT_EQ(run_snapshot("--help"), 0);
}

}  // namespace
}  // namespace sg
