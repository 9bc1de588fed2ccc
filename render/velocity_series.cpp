// velocity_time_plot (plots.h).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/cairo_output.h"
#include "render/plot_axes.h"
#include "render/plots.h"

namespace sg {

namespace {

constexpr int kSeriesWidth = 1200, kSeriesHeight = 520;

// The run's v(t) as a polyline with at most two points (the extremes) per pixel column: a
// 4-minute run has 24,000 samples, which would make the SVG tens of megabytes for no visible
// difference.
void series_line(cairo_t* cr, const PlotArea& a, const VelocityRun& run) {
  const std::vector<double>& v = run.velocity_cm_s;
  if (v.size() < 2) return;
  long column = std::lround(std::floor(a.x_px(run.time_of(0))));
  double lo = v[0], hi = v[0];
  std::size_t lo_i = 0, hi_i = 0;
  bool started = false;
  auto flush = [&] {
    for (std::size_t i : {std::min(lo_i, hi_i), std::max(lo_i, hi_i)}) {
      const double x = a.x_px(run.time_of(i)), y = a.y_px(std::clamp(v[i], a.y_min, a.y_max));
      if (!started) {
        cairo_move_to(cr, x, y);
        started = true;
      } else {
        cairo_line_to(cr, x, y);
      }
    }
  };
  for (std::size_t i = 1; i < v.size(); ++i) {
    const long c = std::lround(std::floor(a.x_px(run.time_of(i))));
    if (c != column) {
      flush();
      column = c;
      lo = hi = v[i];
      lo_i = hi_i = i;
      continue;
    }
    if (v[i] < lo) lo = v[i], lo_i = i;
    if (v[i] > hi) hi = v[i], hi_i = i;
  }
  flush();
  cairo_stroke(cr);
}

void reference_line(cairo_t* cr, const PlotArea& a, double value, unsigned colour,
                    const std::string& text) {
  if (value > a.y_max) return;
  const double y = a.y_px(value);
  const double dashes[] = {2.0, 4.0};
  set_colour(cr, colour);
  cairo_set_line_width(cr, 1.5);
  cairo_set_dash(cr, dashes, 2, 0);
  cairo_move_to(cr, a.left, y);
  cairo_line_to(cr, a.right, y);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  // At the left end: v(t) only starts after 2T, so no run's line is there.
  draw_text(cr, a.left + 4, y - 4, text, 11, Align::Left);
}

std::string legend_text(const char* mode, const std::vector<VelocityRun>& runs) {
  const MeanSd s = mean_velocity_of(runs);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s: %zu run%s, mean %.2f cm/s", mode, runs.size(),
                runs.size() == 1 ? "" : "s", s.mean);
  return buf;
}

void draw_series(cairo_t* cr, double w, double h, const ConditionVelocities& c) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  double t_max = 1, v_max = 0;
  for (const auto* runs : {&c.open_loop, &c.graph}) {
    for (const VelocityRun& r : *runs) {
      t_max = std::max(t_max, r.duration_s);
      for (double v : r.velocity_cm_s) v_max = std::max(v_max, v);
    }
  }
  v_max = std::max({v_max, c.paper_open_loop_cm_s, c.paper_graph_cm_s});
  PlotArea a;
  a.left = 80;
  a.right = w - 20;
  a.top = 70;
  a.bottom = h - 60;
  a.x_max = t_max;
  a.y_max = nice_ceiling(1.05 * v_max);
  set_colour(cr, 0x000000);
  draw_text(cr, w / 2, 26,
            "v(t) \u2013 " + (c.label.empty() ? c.condition : c.label) + " (" + c.condition + ")",
            18, Align::Centre, true);
  draw_y_axis(cr, a, "v(t) (cm/s)");
  draw_x_axis(cr, a, "time (s)");

  cairo_save(cr);
  cairo_rectangle(cr, a.left, a.top, a.right - a.left, a.bottom - a.top);
  cairo_clip(cr);
  reference_line(cr, a, c.paper_open_loop_cm_s, kOpenLoopColour, "paper, open-loop");
  reference_line(cr, a, c.paper_graph_cm_s, kGraphColour, "paper, graph");
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const auto& [runs, colour] :
       {std::pair{&c.open_loop, kOpenLoopColour}, std::pair{&c.graph, kGraphColour}}) {
    const double alpha = runs->size() > 3 ? 0.45 : 0.9;  // many seeds: see the spread
    for (const VelocityRun& r : *runs) {
      cairo_set_source_rgba(cr, ((colour >> 16) & 0xff) / 255.0, ((colour >> 8) & 0xff) / 255.0,
                            (colour & 0xff) / 255.0, alpha);
      cairo_set_line_width(cr, 1.6);
      series_line(cr, a, r);
    }
  }
  cairo_restore(cr);

  double x = a.left + 10;
  for (const auto& [text, colour] :
       {std::pair{legend_text("open-loop", c.open_loop), kOpenLoopColour},
        std::pair{legend_text("graph", c.graph), kGraphColour}}) {
    set_colour(cr, colour);
    cairo_set_line_width(cr, 3);
    cairo_move_to(cr, x, 50);
    cairo_line_to(cr, x + 26, 50);
    cairo_stroke(cr);
    set_colour(cr, 0x000000);
    draw_text(cr, x + 32, 55, text, 13);
    x += 60 + text_width(cr, text, 13);
  }
  // v(t) needs 2T of centre-of-mass history, so the series starts late: say where.
  double first = t_max;
  for (const auto* runs : {&c.open_loop, &c.graph})
    for (const VelocityRun& r : *runs)
      if (!r.velocity_cm_s.empty()) first = std::min(first, r.time_of(0));
  char note[96];
  std::snprintf(note, sizeof note, "dotted: the paper's means; v(t) starts at t = 2T = %.0f s",
                first);
  set_colour(cr, 0x606060);
  draw_text(cr, a.right, 55, note, 12, Align::Right);
}

}  // namespace

PlotImage velocity_time_plot(const ConditionVelocities& condition) {
  const CairoDrawing draw = [&](cairo_t* cr, double w, double h) {
    draw_series(cr, w, h, condition);
  };
  return {cairo_png(kSeriesWidth, kSeriesHeight, draw),
          cairo_svg(kSeriesWidth, kSeriesHeight, draw), kSeriesWidth, kSeriesHeight};
}

}  // namespace sg
