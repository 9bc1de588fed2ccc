#include "render/plot_axes.h"

#include <cmath>
#include <cstdio>

namespace sg {

namespace {

double nice_step(double span, int target) {
  const double raw = span / std::max(target, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * magnitude >= raw) return m * magnitude;
  return 10.0 * magnitude;
}

std::string tick_label(double v, double step) {
  char buf[32];
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < step * 1e-6 ? 0.0 : v);
  return buf;
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) hi = lo + 1;
  const double step = nice_step(hi - lo, target);
  std::vector<double> out;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
    out.push_back(v);
  return out;
}

double nice_ceiling(double hi, int target) {
  if (!(hi > 0)) return 1;
  const double step = nice_step(hi, target);
  return std::ceil(hi / step - 1e-9) * step;
}

void set_colour(cairo_t* cr, unsigned rgb) {
  cairo_set_source_rgb(cr, ((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0,
                       (rgb & 0xff) / 255.0);
}

double text_width(cairo_t* cr, const std::string& text, double size, bool bold) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  return e.x_advance;
}

void draw_text(cairo_t* cr, double x, double y, const std::string& text, double size, Align align,
               bool bold) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  const double dx = align == Align::Left     ? 0
                    : align == Align::Centre ? -e.x_advance / 2
                                             : -e.x_advance;
  cairo_move_to(cr, x + dx, y);
  cairo_show_text(cr, text.c_str());
}

void draw_y_axis(cairo_t* cr, const PlotArea& a, const std::string& title) {
  const std::vector<double> ticks = nice_ticks(a.y_min, a.y_max);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
  cairo_set_line_width(cr, 1);
  for (double v : ticks) {
    const double y = std::round(a.y_px(v)) + 0.5;
    set_colour(cr, 0xe0e0e0);
    cairo_move_to(cr, a.left, y);
    cairo_line_to(cr, a.right, y);
    cairo_stroke(cr);
    set_colour(cr, 0x000000);
    cairo_move_to(cr, a.left - 5, y);
    cairo_line_to(cr, a.left, y);
    cairo_stroke(cr);
    draw_text(cr, a.left - 8, y + 4, tick_label(v, step), 12, Align::Right);
  }
  set_colour(cr, 0x000000);
  cairo_move_to(cr, std::round(a.left) + 0.5, a.top);
  cairo_line_to(cr, std::round(a.left) + 0.5, a.bottom);
  cairo_move_to(cr, a.left, std::round(a.bottom) + 0.5);
  cairo_line_to(cr, a.right, std::round(a.bottom) + 0.5);
  cairo_stroke(cr);
  cairo_save(cr);
  cairo_translate(cr, a.left - 52, (a.top + a.bottom) / 2);
  cairo_rotate(cr, -M_PI / 2);
  draw_text(cr, 0, 0, title, 13, Align::Centre);
  cairo_restore(cr);
}

void draw_x_axis(cairo_t* cr, const PlotArea& a, const std::string& title) {
  const std::vector<double> ticks = nice_ticks(a.x_min, a.x_max, 10);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
  set_colour(cr, 0x000000);
  cairo_set_line_width(cr, 1);
  for (double v : ticks) {
    const double x = std::round(a.x_px(v)) + 0.5;
    cairo_move_to(cr, x, a.bottom);
    cairo_line_to(cr, x, a.bottom + 5);
    cairo_stroke(cr);
    draw_text(cr, x, a.bottom + 19, tick_label(v, step), 12, Align::Centre);
  }
  draw_text(cr, (a.left + a.right) / 2, a.bottom + 40, title, 13, Align::Centre);
}

}  // namespace sg
