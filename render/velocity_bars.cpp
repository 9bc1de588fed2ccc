// velocity_bar_chart (plots.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <utility>
#include <vector>

#include "render/cairo_output.h"
#include "render/plot_axes.h"
#include "render/plots.h"

namespace sg {

namespace {

constexpr int kBarsWidth = 1200, kBarsHeight = 640;

std::string one_decimal(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

void diamond(cairo_t* cr, double x, double y, double r) {
  cairo_move_to(cr, x, y - r);
  cairo_line_to(cr, x + r, y);
  cairo_line_to(cr, x, y + r);
  cairo_line_to(cr, x - r, y);
  cairo_close_path(cr);
  set_colour(cr, 0x000000);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_set_line_width(cr, 1);
  cairo_stroke(cr);
}

// One bar from 0 to mean on pixel boundaries (so its colour is exact, which tests rely on),
// its error bar and value, and the paper's value as a diamond (none for a baseline the paper
// does not have).
void bar(cairo_t* cr, const PlotArea& a, double x0, double width, unsigned colour, MeanSd s,
         std::optional<double> paper) {
  const double left = std::round(x0), right = std::round(x0 + width);
  const double top = std::round(a.y_px(s.mean)), base = std::round(a.y_px(0));
  set_colour(cr, colour);
  cairo_rectangle(cr, left, top, right - left, base - top);
  cairo_fill(cr);
  const double centre = (left + right) / 2;
  double label_y = top - 6;
  if (s.n > 1 && s.sd > 0) {
    const double hi = a.y_px(s.mean + s.sd), lo = a.y_px(std::max(0.0, s.mean - s.sd));
    set_colour(cr, 0x000000);
    cairo_set_line_width(cr, 1.5);
    cairo_move_to(cr, centre, lo);
    cairo_line_to(cr, centre, hi);
    cairo_move_to(cr, centre - 6, hi);
    cairo_line_to(cr, centre + 6, hi);
    cairo_move_to(cr, centre - 6, lo);
    cairo_line_to(cr, centre + 6, lo);
    cairo_stroke(cr);
    label_y = std::min(label_y, hi - 6);
  }
  // Keep the value clear of the paper's diamond when they meet.
  const double paper_y = paper ? a.y_px(*paper) : 0;
  if (paper && std::abs(paper_y - label_y) < 14) label_y = std::min(label_y, paper_y - 10);
  set_colour(cr, 0x303030);
  draw_text(cr, centre, label_y, one_decimal(s.mean), 12, Align::Centre);
  if (paper) diamond(cr, centre, paper_y, 7);
}

void legend(cairo_t* cr, double x, double y, bool error_bars, bool reflex) {
  auto advance = [&](const std::string& text) { x += text_width(cr, text, 13) + 40; };
  auto label = [&](const std::string& text) {
    set_colour(cr, 0x000000);
    draw_text(cr, x + 28, y, text, 13);
    advance(text);
  };
  std::vector<std::pair<unsigned, const char*>> keys = {{kOpenLoopColour, "open-loop (ours)"},
                                                        {kGraphColour, "graph (ours)"}};
  if (reflex) keys.emplace_back(kReflexColour, "reflex baseline (ours)");
  for (const auto& [colour, text] : keys) {
    set_colour(cr, colour);
    cairo_rectangle(cr, x, y - 11, 22, 14);
    cairo_fill(cr);
    label(text);
  }
  diamond(cr, x + 11, y - 4, 7);
  label("the paper's value (Sec. III-B, III-C)");
  if (error_bars) {
    set_colour(cr, 0x000000);
    cairo_set_line_width(cr, 1.5);
    cairo_move_to(cr, x + 11, y - 13);
    cairo_line_to(cr, x + 11, y + 4);
    cairo_move_to(cr, x + 5, y - 13);
    cairo_line_to(cr, x + 17, y - 13);
    cairo_move_to(cr, x + 5, y + 4);
    cairo_line_to(cr, x + 17, y + 4);
    cairo_stroke(cr);
    label("± 1 sd over runs");
  }
}

void draw_bars(cairo_t* cr, double w, double h, const VelocityResults& results) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  double top_value = 0;
  std::size_t most_runs = 0;
  bool reflex = false;  // a third bar per condition
  for (const ConditionVelocities& c : results.conditions) {
    reflex = reflex || !c.reflex.empty();
    for (const auto* runs : {&c.open_loop, &c.graph, &c.reflex}) {
      const MeanSd s = mean_velocity_of(*runs);
      top_value = std::max(top_value, s.mean + s.sd);
      most_runs = std::max(most_runs, s.n);
    }
    top_value = std::max({top_value, c.paper_open_loop_cm_s, c.paper_graph_cm_s});
  }
  PlotArea a;
  a.left = 80;
  a.right = w - 20;
  a.top = 80;
  a.bottom = h - 70;
  a.y_max = nice_ceiling(1.08 * top_value);
  set_colour(cr, 0x000000);
  draw_text(cr, w / 2, 28,
            reflex ? "Mean crawling velocity, open-loop vs. graph replay vs. reflex baseline (cm/s)"
                   : "Mean crawling velocity, open-loop vs. graph replay (cm/s)",
            18, Align::Centre, true);
  legend(cr, a.left + 10, 58, most_runs > 1, reflex);
  draw_y_axis(cr, a, "mean velocity v (cm/s)");
  const std::size_t n = std::max<std::size_t>(results.conditions.size(), 1);
  const double group = (a.right - a.left) / n;
  const double bar_width = std::min(70.0, group * (reflex ? 0.25 : 0.3));
  for (std::size_t i = 0; i < results.conditions.size(); ++i) {
    const ConditionVelocities& c = results.conditions[i];
    const double centre = a.left + group * (i + 0.5);
    // Two bars either side of the centre; with the reflex baseline, three, it on the right.
    const double shift = reflex ? -bar_width / 2 - 3 : 0;
    bar(cr, a, centre + shift - bar_width - 3, bar_width, kOpenLoopColour,
        mean_velocity_of(c.open_loop), c.paper_open_loop_cm_s);
    bar(cr, a, centre + shift + 3, bar_width, kGraphColour, mean_velocity_of(c.graph),
        c.paper_graph_cm_s);
    if (!c.reflex.empty())
      bar(cr, a, centre + shift + bar_width + 9, bar_width, kReflexColour,
          mean_velocity_of(c.reflex), std::nullopt);
    set_colour(cr, 0x000000);
    draw_text(cr, centre, a.bottom + 22, c.label.empty() ? c.condition : c.label, 13,
              Align::Centre);
    set_colour(cr, 0x707070);
    draw_text(cr, centre, a.bottom + 40, c.condition, 12, Align::Centre);
  }
}

}  // namespace

PlotImage velocity_bar_chart(const VelocityResults& results) {
  const CairoDrawing draw = [&](cairo_t* cr, double w, double h) { draw_bars(cr, w, h, results); };
  return {cairo_png(kBarsWidth, kBarsHeight, draw), cairo_svg(kBarsWidth, kBarsHeight, draw),
          kBarsWidth, kBarsHeight};
}

}  // namespace sg
