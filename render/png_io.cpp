#include "render/png_io.h"

#include <png.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "keyframes/io/atomic_file.h"
#include "keyframes/io/input_error.h"

namespace sg {

namespace {

// libpng reports errors through a callback that must not return; we throw out of it (the
// library is built with C++-exception-safe setjmp-free callbacks when we never longjmp).
[[noreturn]] void throw_png_error(png_structp png, png_const_charp message) {
  const auto* name = static_cast<const std::string*>(png_get_error_ptr(png));
  throw InputError(name ? *name : "png", 0, std::string("not a valid PNG: ") + message);
}

void ignore_png_warning(png_structp, png_const_charp) {}

void append_bytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

void flush_nothing(png_structp) {}

struct ReadCursor {
  const std::string* bytes;
  std::size_t pos = 0;
};

void read_bytes(png_structp png, png_bytep data, png_size_t length) {
  auto* c = static_cast<ReadCursor*>(png_get_io_ptr(png));
  if (c->pos + length > c->bytes->size()) png_error(png, "file is truncated");
  std::memcpy(data, c->bytes->data() + c->pos, length);
  c->pos += length;
}

}  // namespace

std::string encode_png(const Image& image, int level) {
  if (image.empty()) throw std::invalid_argument("encode_png: empty image");
  const std::string name = "encode_png";
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, const_cast<std::string*>(&name),
                                            throw_png_error, ignore_png_warning);
  if (!png) throw std::runtime_error("encode_png: out of memory");
  png_infop info = png_create_info_struct(png);
  std::string out;
  try {
    if (!info) throw std::runtime_error("encode_png: out of memory");
    png_set_write_fn(png, &out, append_bytes, flush_nothing);
    png_set_compression_level(png, level);
    png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB_ALPHA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    const std::size_t stride = static_cast<std::size_t>(image.width) * 4;
    for (int y = 0; y < image.height; ++y)
      png_write_row(png, const_cast<png_bytep>(image.rgba.data() + y * stride));
    png_write_end(png, nullptr);
  } catch (...) {
    png_destroy_write_struct(&png, &info);
    throw;
  }
  png_destroy_write_struct(&png, &info);
  return out;
}

void write_png(const Image& image, const std::string& path, int level) {
  write_file_atomically(path, encode_png(image, level));
}

Image decode_png(const std::string& bytes, const std::string& name_for_errors) {
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8))
    throw InputError(name_for_errors, 0, "not a PNG file (bad signature)");
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, const_cast<std::string*>(&name_for_errors),
                             throw_png_error, ignore_png_warning);
  if (!png) throw std::runtime_error("decode_png: out of memory");
  png_infop info = png_create_info_struct(png);
  Image image;
  try {
    if (!info) throw std::runtime_error("decode_png: out of memory");
    ReadCursor cursor{&bytes};
    png_set_read_fn(png, &cursor, read_bytes);
    png_read_info(png, info);
    const png_uint_32 w = png_get_image_width(png, info);
    const png_uint_32 h = png_get_image_height(png, info);
    // Refuse absurd sizes before allocating: a hostile header can claim 2^31 x 2^31.
    if (w == 0 || h == 0 || w > 32768 || h > 32768)
      throw InputError(name_for_errors, 0, "image size out of range");
    png_set_expand(png);  // palette and low-bit grey to 8 bits, tRNS to alpha
    png_set_strip_16(png);
    png_set_gray_to_rgb(png);
    png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    if (png_get_rowbytes(png, info) != static_cast<png_size_t>(w) * 4)
      throw InputError(name_for_errors, 0, "unsupported PNG pixel format");
    image = Image(static_cast<int>(w), static_cast<int>(h));
    std::vector<png_bytep> rows(h);
    for (png_uint_32 y = 0; y < h; ++y)
      rows[y] = image.rgba.data() + static_cast<std::size_t>(y) * w * 4;
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
  } catch (...) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw;
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

Image read_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open");
  std::ostringstream buf;
  buf << in.rdbuf();
  return decode_png(buf.str(), path);
}

}  // namespace sg
