// sweep_ratio_plot (sweep_figure.h).
#include "render/sweep_figure.h"

#include <algorithm>
#include <cmath>

#include "render/cairo_output.h"
#include "render/plot_axes.h"

namespace sg {

namespace {

constexpr int kWidth = 1200, kMinHeight = 560;
constexpr double kTop = 64, kBottomMargin = 70, kLegendSize = 12;
constexpr double kLegendRow = 20, kLegendLine = 15;  // between entries, within one
constexpr double kMaxLegendText = 300;               // longer labels are wrapped at their ", "
constexpr int kMaxLegendLines = 3;  // and what does not fit in three lines is shortened
constexpr double kMarkerRadius = 4.5, kLineWidth = 2.5;
const char* const kParityText = "100 %: graph = open-loop";

// A value to draw: NaN marks a cell without a ratio.
bool known(double v) {
  return std::isfinite(v);
}

// A log10 axis when the values are positive and span more than three decades: a linear axis
// would squeeze all but the largest values against the left edge.
bool wants_log_axis(const SweepPlotData& d) {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const SweepLine& l : d.lines)
    for (double x : l.x) {
      if (!known(x) || x <= 0) return false;
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  return hi > lo && hi / lo > 1000;
}

// Each legend entry's lines of text: the label wrapped at its ", ", so that every value in it
// stays readable, and " (no ratio)" for a line with nothing to draw.
using LegendText = std::vector<std::vector<std::string>>;

LegendText legend_text(cairo_t* cr, const SweepPlotData& d) {
  LegendText out;
  for (const SweepLine& l : d.lines) {
    const bool any = std::any_of(l.ratio_percent.begin(), l.ratio_percent.end(), known);
    out.push_back(wrapped_text(cr, any ? l.label : l.label + " (no ratio)", kLegendSize,
                               kMaxLegendText, kMaxLegendLines));
  }
  return out;
}

// The picture grows with the legend beside the plot.
int height_for(const LegendText& legend) {
  double h = kTop + 14 + kLegendRow;  // the first baseline, the 100 % entry
  for (const std::vector<std::string>& lines : legend)
    h += kLegendRow + kLegendLine * static_cast<double>(lines.size() - 1);
  return std::max(kMinHeight, static_cast<int>(std::ceil(h + kBottomMargin)));
}

std::string axis_title(const SweepPlotData& d, bool log_axis) {
  std::string t = d.parameter;
  if (!d.unit.empty()) t += " (" + d.unit + ")";
  if (log_axis) t += ", log scale";
  return t;
}

void line_style(cairo_t* cr, std::size_t index) {
  set_colour(cr, kSweepLineColours[index % kSweepLineColours.size()]);
  cairo_set_line_width(cr, kLineWidth);
  const double dashes[] = {7.0, 4.0};
  if (index >= kSweepLineColours.size())
    cairo_set_dash(cr, dashes, 2, 0);
  else
    cairo_set_dash(cr, nullptr, 0, 0);
}

void marker(cairo_t* cr, double x, double y) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, x, y, kMarkerRadius, 0, 2 * M_PI);
  cairo_fill(cr);
}

// The line through its finite points, broken at each NaN, and a dot on every point.
void sweep_line(cairo_t* cr, const PlotArea& a, const SweepLine& l, std::size_t index,
                bool log_axis) {
  const std::size_t n = std::min(l.x.size(), l.ratio_percent.size());
  auto px = [&](std::size_t i) { return a.x_px(log_axis ? std::log10(l.x[i]) : l.x[i]); };
  auto drawable = [&](std::size_t i) { return known(l.x[i]) && known(l.ratio_percent[i]); };
  line_style(cr, index);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  bool open = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!drawable(i)) {
      open = false;
      continue;
    }
    if (open)
      cairo_line_to(cr, px(i), a.y_px(l.ratio_percent[i]));
    else
      cairo_move_to(cr, px(i), a.y_px(l.ratio_percent[i]));
    open = true;
  }
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (drawable(i)) marker(cr, px(i), a.y_px(l.ratio_percent[i]));
}

void parity_line(cairo_t* cr, double x0, double x1, double y) {
  const double dashes[] = {6.0, 4.0};
  set_colour(cr, kSweepParityColour);
  cairo_set_line_width(cr, 1.5);
  cairo_set_dash(cr, dashes, 2, 0);
  cairo_move_to(cr, x0, y);
  cairo_line_to(cr, x1, y);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
}

// Beside the plot, not in it: ratios near 100 % are common, and a label on the parity line
// would sit on top of them.
void legend(cairo_t* cr, double x, double y, const LegendText& text) {
  parity_line(cr, x, x + 26, std::round(y - 4) + 0.5);
  set_colour(cr, 0x000000);
  draw_text(cr, x + 34, y, kParityText, kLegendSize);
  y += kLegendRow;
  for (std::size_t i = 0; i < text.size(); ++i, y += kLegendRow) {
    line_style(cr, i);
    cairo_move_to(cr, x, y - 4);
    cairo_line_to(cr, x + 26, y - 4);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    marker(cr, x + 13, y - 4);
    set_colour(cr, 0x000000);
    for (std::size_t k = 0; k < text[i].size(); ++k) {
      if (k > 0) y += kLegendLine;
      draw_text(cr, x + 34 + (k > 0 ? 10 : 0), y, text[i][k], kLegendSize);  // indented
    }
  }
}

void draw_plot(cairo_t* cr, double w, double h, const SweepPlotData& d,
               const LegendText& legend_lines) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  const bool log_axis = wants_log_axis(d);
  double x_lo = HUGE_VAL, x_hi = -HUGE_VAL, y_lo = 0, y_hi = 100;  // 100 %: always in view
  for (const SweepLine& l : d.lines)
    for (std::size_t i = 0; i < std::min(l.x.size(), l.ratio_percent.size()); ++i) {
      if (!known(l.x[i])) continue;
      const double x = log_axis ? std::log10(l.x[i]) : l.x[i];
      x_lo = std::min(x_lo, x);
      x_hi = std::max(x_hi, x);
      if (!known(l.ratio_percent[i])) continue;
      y_lo = std::min(y_lo, l.ratio_percent[i]);
      y_hi = std::max(y_hi, l.ratio_percent[i]);
    }
  if (!(x_hi >= x_lo)) x_lo = 0, x_hi = 1;  // no values at all
  // Room on both sides so the end markers sit clear of the axes.
  const double pad = x_hi > x_lo ? 0.05 * (x_hi - x_lo) : std::max(0.1 * std::abs(x_lo), 0.5);

  double legend_width = text_width(cr, kParityText, kLegendSize);
  for (const std::vector<std::string>& lines : legend_lines)
    for (std::size_t k = 0; k < lines.size(); ++k)
      legend_width =
          std::max(legend_width, (k > 0 ? 10 : 0) + text_width(cr, lines[k], kLegendSize));

  PlotArea a;
  a.left = 90;
  a.right = std::round(w - 30 - legend_width - 54);
  a.top = kTop;
  a.bottom = std::round(h - kBottomMargin);
  a.x_min = x_lo - pad;
  a.x_max = x_hi + pad;
  a.y_min = y_lo < 0 ? -nice_ceiling(-1.08 * y_lo) : 0;
  a.y_max = nice_ceiling(1.08 * y_hi);

  set_colour(cr, 0x000000);
  draw_text(cr, w / 2, 30, "Graph / open-loop mean velocity against " + d.parameter, 18,
            Align::Centre, true);
  draw_y_axis(cr, a, "graph / open-loop mean velocity (%)");
  draw_x_axis(cr, a, axis_title(d, log_axis), log_axis);
  cairo_save(cr);
  cairo_rectangle(cr, a.left + 1, a.top, a.right - a.left - 1, a.bottom - a.top);
  cairo_clip(cr);
  parity_line(cr, a.left, a.right, std::round(a.y_px(100)) + 0.5);
  for (std::size_t i = 0; i < d.lines.size(); ++i) sweep_line(cr, a, d.lines[i], i, log_axis);
  cairo_restore(cr);
  if (d.lines.empty()) {
    set_colour(cr, 0x707070);
    draw_text(cr, (a.left + a.right) / 2, (a.top + a.bottom) / 2, "no data", 13, Align::Centre);
  }
  legend(cr, a.right + 24, a.top + 14, legend_lines);
}

}  // namespace

PlotImage sweep_ratio_plot(const SweepPlotData& data) {
  LegendText legend_lines;
  cairo_measure([&](cairo_t* cr) { legend_lines = legend_text(cr, data); });
  const int height = height_for(legend_lines);
  const CairoDrawing draw = [&](cairo_t* cr, double w, double h) {
    draw_plot(cr, w, h, data, legend_lines);
  };
  return {cairo_png(kWidth, height, draw), cairo_svg(kWidth, height, draw), kWidth, height};
}

}  // namespace sg
