// The figures of `sensegraph tune-noise` (core/experiment/noise_tuning.h):
// tune_noise_fitness: the best and the mean fitness per generation, and the paper's genes'
//   fitness on the same runs as a dashed line;
// tune_noise_sensitivity: the fitness along each gene over its whole range with the others at
//   the best's (the paper's open question, Sec. IV: how much eta's tuning matters), x as the
//   fraction of the gene's range.
#pragma once

#include "core/experiment/noise_tuning.h"
#include "render/plots.h"

namespace sg {

PlotImage tune_noise_fitness_plot(const TuneNoiseResults& results);
PlotImage tune_noise_sensitivity_plot(const TuneNoiseResults& results);

}  // namespace sg
