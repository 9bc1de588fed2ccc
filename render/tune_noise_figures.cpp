#include "render/tune_noise_figures.h"

#include <array>

#include "render/line_chart.h"
#include "render/sweep_figure.h"

namespace sg {

PlotImage tune_noise_fitness_plot(const TuneNoiseResults& r) {
  LineChart c;
  c.title = "Genetic algorithm for eta(v): fitness per generation";
  c.x_title = "generation";
  c.y_title = "forward progress on rough terrain with noise (m)";
  ChartLine best{"best", {}, {}, kGraphColour, false};
  ChartLine mean{"mean of the population", {}, {}, kOpenLoopColour, false};
  ChartLine paper{"the paper's genes", {}, {}, 0x606060, true};
  for (const Generation& g : r.generations) {
    best.x.push_back(g.index), best.y.push_back(g.best_fitness());
    mean.x.push_back(g.index), mean.y.push_back(g.mean_fitness());
    paper.x.push_back(g.index), paper.y.push_back(r.paper.fitness);
  }
  c.lines = {best, mean, paper};
  return line_chart(c);
}

PlotImage tune_noise_sensitivity_plot(const TuneNoiseResults& r) {
  LineChart c;
  c.title = "Fitness along each gene, the others at the best's";
  c.x_title = "the gene's value, as a fraction of its range";
  c.y_title = "forward progress on rough terrain with noise (m)";
  for (std::size_t k = 0; k < r.sensitivity.size() && k < kNoiseGenes; ++k) {
    const NoiseGene& g = noise_genes()[k];
    ChartLine l{r.sensitivity[k].gene + " [" + std::to_string(g.lo).substr(0, 4) + ", " +
                    std::to_string(g.hi).substr(0, 4) + "] " + g.unit,
                {},
                r.sensitivity[k].fitness,
                kSweepLineColours[k % kSweepLineColours.size()],
                false};
    for (const double v : r.sensitivity[k].values) l.x.push_back((v - g.lo) / (g.hi - g.lo));
    c.lines.push_back(std::move(l));
  }
  return line_chart(c);
}

}  // namespace sg
