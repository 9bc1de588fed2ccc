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

// Runs measure on a context of a scratch surface: text widths, to size a picture before
// drawing it. Throws std::runtime_error when cairo fails.
void cairo_measure(const std::function<void(cairo_t* cr)>& measure);

// Throws std::runtime_error when cairo fails.
std::string cairo_png(int width, int height, const CairoDrawing& draw);
std::string cairo_svg(int width, int height, const CairoDrawing& draw);

}  // namespace sg
