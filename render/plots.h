// The velocity plots, drawn with cairo to PNG and SVG in memory:
//
// velocity_bar_chart: per condition, our mean velocity open-loop and through the graph (bars,
//   with +- one standard deviation over the seeds when there are several), and the paper's
//   values (Sec. III-B and III-C) as black diamonds on the corresponding bars.
// velocity_time_plot: v(t) of every run of one condition, open-loop and graph, seconds on x
//   and cm/s on y, with the paper's two means as dotted lines for scale.
#pragma once

#include <string>

#include "render/velocity_results.h"

namespace sg {

// Bar and line colours (0xRRGGBB): tests find the bars by them.
inline constexpr unsigned kOpenLoopColour = 0xe6862a;
inline constexpr unsigned kGraphColour = 0x2c7bb6;
inline constexpr unsigned kReflexColour = 0x4d9a3a;  // the sensory-feedback baseline (Sec. IV)

struct PlotImage {
  std::string png;            // bytes of a PNG file
  std::string svg;            // text of an SVG file
  int width = 0, height = 0;  // pixels (PNG) = points (SVG)
};

PlotImage velocity_bar_chart(const VelocityResults& results);
PlotImage velocity_time_plot(const ConditionVelocities& condition);

}  // namespace sg
