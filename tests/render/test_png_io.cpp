// PNG round trip, row flipping and rejection of files that are not PNGs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "keyframes/io/input_error.h"
#include "render/png_io.h"

namespace sg {
namespace {

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("sg_png_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + name);
}

TEST(PngIo, RoundTripKeepsEveryPixel) {
  Image im(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x)
      im.set(x, y,
             {static_cast<std::uint8_t>(30 * x), static_cast<std::uint8_t>(50 * y), 200,
              static_cast<std::uint8_t>(255 - x)});
  const auto path = temp_path("round.png");
  write_png(im, path.string(), 6);
  const Image back = read_png(path.string());
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.rgba, im.rgba);
  std::filesystem::remove(path);
}

TEST(PngIo, FlipRowsPutsTheBottomRowOnTop) {
  Image im(2, 3);
  im.set(0, 0, {1, 0, 0, 255});
  im.set(1, 2, {9, 0, 0, 255});
  im.flip_rows();
  EXPECT_EQ(im.at(0, 2)[0], 1);
  EXPECT_EQ(im.at(1, 0)[0], 9);
}

TEST(PngIo, RejectsFilesThatAreNotPngs) {
  const auto path = temp_path("bad.png");
  std::ofstream(path) << "hello";
  EXPECT_THROW(read_png(path.string()), InputError);
  EXPECT_THROW(read_png((path.string() + ".missing")), InputError);
  std::filesystem::remove(path);
}

TEST(PngIo, RejectsATruncatedPng) {
  Image im(64, 64, {10, 20, 30, 255});
  std::string bytes = encode_png(im, 0);
  bytes.resize(bytes.size() / 2);
  try {
    decode_png(bytes, "half.png");
    FAIL() << "a truncated PNG decoded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "half.png");
  }
}

TEST(PngIo, OutOfRangePixelThrows) {
  Image im(2, 2);
  EXPECT_THROW(im.at(2, 0), std::out_of_range);
  EXPECT_THROW(im.set(0, -1, {0, 0, 0, 0}), std::out_of_range);
}

}  // namespace
}  // namespace sg
