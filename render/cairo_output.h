// Drawing once and getting both a PNG and an SVG: the same drawing function runs on a cairo
// image surface and on a cairo SVG surface, and the bytes come back in memory (callers write
// them atomically). Internal to render/ (it takes cairo types).
#pragma once

#include <cairo.h>

#include <functional>
#include <string>

namespace sg {

// Draws on cr a picture of width x height units (pixels in the PNG, points in the SVG).
using CairoDrawing = std::function<void(cairo_t* cr, double width, double height)>;

// Throws std::runtime_error when cairo fails.
std::string cairo_png(int width, int height, const CairoDrawing& draw);
std::string cairo_svg(int width, int height, const CairoDrawing& draw);

}  // namespace sg
