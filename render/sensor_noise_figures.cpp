#include "render/sensor_noise_figures.h"

#include <cmath>
#include <limits>

#include "render/line_chart.h"
#include "render/sweep_figure.h"

namespace sg {

namespace {

constexpr const char* kNoiseAxis =
    "sensor noise S (times the stated sigmas; encoders in 4096 steps)";

// The line over the levels with a sensor_noise value (the exact level has no x).
ChartLine over_levels(const SensorNoiseStudyResults& r, std::string label, unsigned colour,
                      bool dashed, double (*value)(const NoiseLevelResult&, std::size_t),
                      std::size_t arg = 0) {
  ChartLine line{std::move(label), {}, {}, colour, dashed};
  for (const NoiseLevelResult& l : r.levels)
    if (l.level) {
      line.x.push_back(*l.level);
      line.y.push_back(value(l, arg));
    }
  return line;
}

// A horizontal line across the levels at the exact sensors' value, when the study has them.
void exact_reference(const SensorNoiseStudyResults& r, LineChart& c, std::string label,
                     unsigned colour, double (*value)(const NoiseLevelResult&, std::size_t),
                     std::size_t arg = 0) {
  for (const NoiseLevelResult& exact : r.levels)
    if (!exact.level) {
      ChartLine line{std::move(label), {}, {}, colour, true};
      for (const NoiseLevelResult& l : r.levels)
        if (l.level) line.x.push_back(*l.level), line.y.push_back(value(exact, arg));
      c.lines.push_back(std::move(line));
      return;
    }
}

// Counts span 50 to 70,000: on a log scale. NaN (left out) when not measured.
double log_count(std::size_t n, bool measured) {
  return measured && n > 0 ? std::log10(static_cast<double>(n))
                           : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

PlotImage sensor_noise_size_plot(const SensorNoiseStudyResults& r) {
  LineChart c;
  c.title = "The crawl's graph recorded under sensor noise (" +
            std::to_string(r.spec.record_executions) + " executions, Delta " +
            std::to_string(r.spec.Delta).substr(0, 3) + ")";
  c.x_title = kNoiseAxis;
  c.y_title = "log10 of the count";
  const auto colour = [](std::size_t i) { return kSweepLineColours[i % kSweepLineColours.size()]; };
  c.lines = {
      over_levels(r, "nodes", colour(0), false,
                  [](const NoiseLevelResult& l, std::size_t) { return log_count(l.nodes, true); }),
      over_levels(r, "edges", colour(1), false,
                  [](const NoiseLevelResult& l, std::size_t) { return log_count(l.edges, true); }),
      over_levels(r, "pruned nodes", colour(2), false,
                  [](const NoiseLevelResult& l, std::size_t) {
                    return log_count(l.pruned_nodes, l.graph_error.empty());
                  }),
      over_levels(r, "pruned edges", colour(3), false,
                  [](const NoiseLevelResult& l, std::size_t) {
                    return log_count(l.pruned_edges, l.graph_error.empty());
                  }),
  };
  return line_chart(c);
}

PlotImage sensor_noise_gain_plot(const SensorNoiseStudyResults& r) {
  LineChart c;
  c.title = "Replay gain under sensor noise (graph / open-loop velocity, seeds " +
            std::to_string(r.spec.seeds.front()) + "-" + std::to_string(r.spec.seeds.back()) + ")";
  c.x_title = kNoiseAxis;
  c.y_title = "graph velocity / open-loop velocity";
  const auto gain = [](const NoiseLevelResult& l, std::size_t k) { return l.runs[k].gain(); };
  for (std::size_t k = 0; k < r.spec.conditions.size(); ++k) {
    const unsigned colour = kSweepLineColours[k % kSweepLineColours.size()];
    c.lines.push_back(over_levels(r, r.spec.conditions[k], colour, false, gain, k));
    exact_reference(r, c, r.spec.conditions[k] + ", exact sensors", colour, gain, k);
  }
  return line_chart(c);
}

PlotImage sensor_noise_spread_plot(const SensorNoiseStudyResults& r) {
  LineChart c;
  c.title = "Readings of one state (one period apart) against the normaliser's 3 sigma";
  c.x_title = kNoiseAxis;
  c.y_title = "spread (stated sigmas); share beyond Delta (x 10)";
  const auto colour = [](std::size_t i) { return kSweepLineColours[i % kSweepLineColours.size()]; };
  c.lines = {
      over_levels(r, "encoder reading spread (sigma)", colour(0), false,
                  [](const NoiseLevelResult& l, std::size_t) { return l.spread.encoder_reading; }),
      over_levels(r, "FSR reading spread (sigma)", colour(1), false,
                  [](const NoiseLevelResult& l, std::size_t) { return l.spread.fsr_reading; }),
      over_levels(r, "same-state pairs beyond Delta (share x 10)", colour(2), false,
                  [](const NoiseLevelResult& l, std::size_t) {
                    return 10 * l.spread.beyond_delta_reading;
                  }),
      over_levels(
          r, "... of the true values (share x 10)", colour(2), true,
          [](const NoiseLevelResult& l, std::size_t) { return 10 * l.spread.beyond_delta_true; }),
      over_levels(r, "the normaliser's assumption: 1 sigma", 0x606060, true,
                  [](const NoiseLevelResult&, std::size_t) { return 1.0; }),
  };
  return line_chart(c);
}

}  // namespace sg
