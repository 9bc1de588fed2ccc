// PNG files through libpng (Debian libpng-dev). Writing is atomic (keyframes/io/atomic_file.h):
// a failed or interrupted write never leaves a half-written image. The compression level is a
// parameter because it dominates the cost of many frames: level 1 is ~4x faster than 6 here
// (STACK.md: 11 ms against 41-51 ms for a 1280x720 frame).
#pragma once

#include <string>

#include "render/image.h"

namespace sg {

// Encodes to PNG bytes (RGBA, 8 bits per channel). level: zlib 0-9.
std::string encode_png(const Image& image, int level = 1);
void write_png(const Image& image, const std::string& path, int level = 1);

// Decodes any PNG libpng reads (palette, grey, 16-bit, with or without alpha) to RGBA8.
// Throws sg::InputError("<path>: <reason>") for a missing, truncated or corrupt file.
Image read_png(const std::string& path);
Image decode_png(const std::string& bytes, const std::string& name_for_errors);

}  // namespace sg
