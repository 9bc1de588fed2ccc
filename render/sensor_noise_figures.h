// The figures of `sensegraph noise-study` (core/experiment/sensor_noise_study.h), against the
// sensor noise S (times the stated sigmas; every level quantises the encoders):
// sensor_noise_size_plot: the graph's nodes and edges, recorded and pruned (log10);
// sensor_noise_gain_plot: graph velocity / open-loop velocity per condition, the exact
//   sensors' gain as a dashed line;
// sensor_noise_spread_plot: the spread of repeated readings of one state in stated sigmas
//   (encoders, FSRs) and the share of same-state pairs beyond Delta, against the normaliser's
//   assumption (one sigma: three sigma bound the readings of one state).
#pragma once

#include "core/experiment/sensor_noise_study.h"
#include "render/plots.h"

namespace sg {

PlotImage sensor_noise_size_plot(const SensorNoiseStudyResults& results);
PlotImage sensor_noise_gain_plot(const SensorNoiseStudyResults& results);
PlotImage sensor_noise_spread_plot(const SensorNoiseStudyResults& results);

}  // namespace sg
