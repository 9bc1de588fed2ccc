// What the cairo plots share: a plot area mapping data to pixels, "nice" tick values, axes with
// tick labels, and text placement. Internal to render/ (it takes cairo types).
#pragma once

#include <cairo.h>

#include <string>
#include <vector>

namespace sg {

struct PlotArea {
  double left = 0, top = 0, right = 0, bottom = 0;    // pixels of the plot rectangle
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;  // data range shown

  double x_px(double x) const { return left + (x - x_min) / (x_max - x_min) * (right - left); }
  double y_px(double y) const { return bottom - (y - y_min) / (y_max - y_min) * (bottom - top); }
};

// Round values (1, 2 or 5 times a power of ten apart) covering [lo, hi], about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
// The smallest tick value at or above hi, for an axis that starts at 0.
double nice_ceiling(double hi, int target = 6);

enum class Align { Left, Centre, Right };

void set_colour(cairo_t* cr, unsigned rgb);  // 0xRRGGBB
// Width of text as draw_text would draw it, pixels.
double text_width(cairo_t* cr, const std::string& text, double size, bool bold = false);
// text itself when draw_text would draw it at most max_width wide, else cut at a character
// boundary (UTF-8) and ended with an ellipsis to fit: legends and labels keep their column.
std::string fitted_text(cairo_t* cr, const std::string& text, double size, double max_width,
                        bool bold = false);
// text broken into lines at most max_width wide, between the pieces that separator splits
// it into (the separator, less trailing spaces, ends each broken line): "flat, servo.kp=10,"
// then "player.T_C=0.1". A piece too wide alone, or a last line that would not hold the rest,
// is shortened as fitted_text does. Never more than max_lines lines.
std::vector<std::string> wrapped_text(cairo_t* cr, const std::string& text, double size,
                                      double max_width, int max_lines,
                                      const std::string& separator = ", ");
// Text with its baseline at y; align says where x is.
void draw_text(cairo_t* cr, double x, double y, const std::string& text, double size,
               Align align = Align::Left, bool bold = false);

// The y axis with ticks, labels, light grid lines and a rotated title; the x axis line at
// y_min. x ticks are left to the caller (a bar chart has categories, not numbers).
void draw_y_axis(cairo_t* cr, const PlotArea& area, const std::string& title);
// Numeric x ticks and title under the plot. A log axis (x = log10 of the value) gets ticks at
// whole decades, labelled 10^k in superscript.
void draw_x_axis(cairo_t* cr, const PlotArea& area, const std::string& title,
                 bool log10_axis = false);

}  // namespace sg
