// A line chart with dots, a title, axis titles and a legend beside the plot: what the GA's
// figures need (tune_noise_figures.h). Drawn with cairo to PNG and SVG in memory, like plots.h.
#pragma once

#include <string>
#include <vector>

#include "render/plots.h"

namespace sg {

struct ChartLine {
  std::string label;
  std::vector<double> x, y;  // a NaN y is left out and breaks the line there
  unsigned colour = 0x1f77b4;
  bool dashed = false;
};

// Text beside a point of the plot, in a line's colour: what the point stands for that its
// height does not say (the disturbance study: how many runs tipped over).
struct ChartNote {
  double x = 0, y = 0;
  std::string text;
  unsigned colour = 0x000000;
  bool below = false;  // under the point rather than above it
};

struct LineChart {
  std::string title, x_title, y_title;
  std::vector<ChartLine> lines;
  std::vector<ChartNote> notes;
  int width = 1000, height = 520;
};

PlotImage line_chart(const LineChart& chart);

}  // namespace sg
