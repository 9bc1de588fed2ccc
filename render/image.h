// An 8-bit RGBA raster, rows top to bottom: what the offscreen renderer reads back (after
// flipping OpenGL's bottom-up rows), what figures are composed from and what tests inspect.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace sg {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, row-major, top row first

  Image() = default;
  Image(int w, int h, std::array<std::uint8_t, 4> fill = {0, 0, 0, 255});

  bool empty() const { return width <= 0 || height <= 0; }
  std::array<std::uint8_t, 4> at(int x, int y) const;  // x right, y down; throws out of range
  void set(int x, int y, std::array<std::uint8_t, 4> c);
  // Reverses the row order in place (OpenGL's glReadPixels returns the bottom row first).
  void flip_rows();
};

}  // namespace sg
