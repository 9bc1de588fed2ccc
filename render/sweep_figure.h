// sweep_<parameter>.{png,svg}: the graph / open-loop ratio of the mean velocities against one
// swept parameter, one coloured line with dot markers per condition and combination of the
// other parameters (sweep_plot_data.h), and a dashed line at 100 % where the graph replay is
// as fast as open-loop. Drawn with cairo to PNG and SVG in memory, like plots.h.
#pragma once

#include <array>

#include "render/plots.h"
#include "render/sweep_plot_data.h"

namespace sg {

// Line colours (0xRRGGBB), by line index; after the last they repeat dashed. Tests find the
// lines by them. None is grey: the 100 % line is.
inline constexpr std::array<unsigned, 9> kSweepLineColours = {
    0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd, 0x8c564b, 0xe377c2, 0x17becf, 0xbcbd22,
};
inline constexpr unsigned kSweepParityColour = 0x606060;  // the dashed 100 % line

// x is the parameter's value, on a log10 axis when the values are all positive and span more
// than three decades (the axis title says so); y is the ratio in percent. A NaN ratio is left
// out and breaks its line there (no ratio is not a value to draw a line through).
PlotImage sweep_ratio_plot(const SweepPlotData& data);

}  // namespace sg
