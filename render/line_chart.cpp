// line_chart (line_chart.h).
#include "render/line_chart.h"

#include <algorithm>
#include <cmath>

#include "render/cairo_output.h"
#include "render/plot_axes.h"

namespace sg {

// (A named namespace: in a unity build, sweep_figure.cpp's anonymous one holds the same names.)
namespace line_chart_detail {

constexpr double kLegendSize = 12, kLegendRow = 20, kMarkerRadius = 4, kLineWidth = 2.2;

void style(cairo_t* cr, const ChartLine& l) {
  set_colour(cr, l.colour);
  cairo_set_line_width(cr, kLineWidth);
  const double dashes[] = {7.0, 4.0};
  cairo_set_dash(cr, l.dashed ? dashes : nullptr, l.dashed ? 2 : 0, 0);
}

void dot(cairo_t* cr, double x, double y) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, x, y, kMarkerRadius, 0, 2 * M_PI);
  cairo_fill(cr);
}

void draw(cairo_t* cr, double w, double h, const LineChart& c) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  double x_lo = HUGE_VAL, x_hi = -HUGE_VAL, y_lo = HUGE_VAL, y_hi = -HUGE_VAL;
  for (const ChartLine& l : c.lines)
    for (std::size_t i = 0; i < std::min(l.x.size(), l.y.size()); ++i) {
      if (!std::isfinite(l.x[i]) || !std::isfinite(l.y[i])) continue;
      x_lo = std::min(x_lo, l.x[i]), x_hi = std::max(x_hi, l.x[i]);
      y_lo = std::min(y_lo, l.y[i]), y_hi = std::max(y_hi, l.y[i]);
    }
  if (!(x_hi >= x_lo)) x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
  if (x_hi == x_lo) x_lo -= 0.5, x_hi += 0.5;
  if (y_hi == y_lo) y_lo -= 0.5, y_hi += 0.5;
  double legend_width = 0;
  for (const ChartLine& l : c.lines)
    legend_width = std::max(legend_width, text_width(cr, l.label, kLegendSize));
  PlotArea a;
  a.left = 90;
  a.right = std::round(w - 40 - legend_width - 40);
  a.top = 60;
  a.bottom = std::round(h - 70);
  const double xpad = 0.04 * (x_hi - x_lo), ypad = 0.08 * (y_hi - y_lo);
  a.x_min = x_lo - xpad, a.x_max = x_hi + xpad;
  a.y_min = y_lo - ypad, a.y_max = y_hi + ypad;
  set_colour(cr, 0x000000);
  draw_text(cr, w / 2, 30, c.title, 18, Align::Centre, true);
  draw_y_axis(cr, a, c.y_title);
  draw_x_axis(cr, a, c.x_title);
  cairo_save(cr);
  cairo_rectangle(cr, a.left + 1, a.top, a.right - a.left - 1, a.bottom - a.top);
  cairo_clip(cr);
  for (const ChartLine& l : c.lines) {
    style(cr, l);
    bool open = false;
    const std::size_t n = std::min(l.x.size(), l.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(l.x[i]) || !std::isfinite(l.y[i])) {
        open = false;
        continue;
      }
      if (open)
        cairo_line_to(cr, a.x_px(l.x[i]), a.y_px(l.y[i]));
      else
        cairo_move_to(cr, a.x_px(l.x[i]), a.y_px(l.y[i]));
      open = true;
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    for (std::size_t i = 0; i < n; ++i)
      if (std::isfinite(l.x[i]) && std::isfinite(l.y[i])) dot(cr, a.x_px(l.x[i]), a.y_px(l.y[i]));
  }
  for (const ChartNote& note : c.notes) {
    if (!std::isfinite(note.x) || !std::isfinite(note.y)) continue;
    set_colour(cr, note.colour);
    // Left of the point when it would run past the plot's right edge (into the legend).
    const double px = a.x_px(note.x), py = a.y_px(note.y) + (note.below ? 17 : -7);
    if (px + 7 + text_width(cr, note.text, 11) > a.right)
      draw_text(cr, px - 7, py, note.text, 11, Align::Right);
    else
      draw_text(cr, px + 7, py, note.text, 11);
  }
  cairo_restore(cr);
  double y = a.top + 14;
  for (const ChartLine& l : c.lines) {
    const double x = a.right + 30;
    style(cr, l);
    cairo_move_to(cr, x, y - 4);
    cairo_line_to(cr, x + 26, y - 4);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    dot(cr, x + 13, y - 4);
    set_colour(cr, 0x000000);
    draw_text(cr, x + 34, y, l.label, kLegendSize);
    y += kLegendRow;
  }
}

}  // namespace line_chart_detail

PlotImage line_chart(const LineChart& chart) {
  const CairoDrawing d = [&](cairo_t* cr, double w, double h) {
    line_chart_detail::draw(cr, w, h, chart);
  };
  return {cairo_png(chart.width, chart.height, d), cairo_svg(chart.width, chart.height, d),
          chart.width, chart.height};
}

}  // namespace sg
