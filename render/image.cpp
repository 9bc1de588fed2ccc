#include "render/image.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sg {

Image::Image(int w, int h, std::array<std::uint8_t, 4> fill) : width(w), height(h) {
  if (w < 0 || h < 0) throw std::invalid_argument("Image: negative size");
  rgba.resize(static_cast<std::size_t>(w) * h * 4);
  for (std::size_t i = 0; i < rgba.size(); i += 4) std::copy(fill.begin(), fill.end(), &rgba[i]);
}

static std::size_t offset_of(const Image& im, int x, int y) {
  if (x < 0 || y < 0 || x >= im.width || y >= im.height)
    throw std::out_of_range("Image: pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                            ") outside " + std::to_string(im.width) + "x" +
                            std::to_string(im.height));
  return (static_cast<std::size_t>(y) * im.width + x) * 4;
}

std::array<std::uint8_t, 4> Image::at(int x, int y) const {
  const std::size_t o = offset_of(*this, x, y);
  return {rgba[o], rgba[o + 1], rgba[o + 2], rgba[o + 3]};
}

void Image::set(int x, int y, std::array<std::uint8_t, 4> c) {
  const std::size_t o = offset_of(*this, x, y);
  std::copy(c.begin(), c.end(), &rgba[o]);
}

void Image::flip_rows() {
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height / 2; ++y)
    std::swap_ranges(rgba.begin() + y * row, rgba.begin() + (y + 1) * row,
                     rgba.begin() + (height - 1 - y) * row);
}

}  // namespace sg
