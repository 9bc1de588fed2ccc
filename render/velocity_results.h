// The velocity numbers the plots show, read from the results.json that `sensegraph paper`
// writes (core/experiment/paper_protocol.h, paper_results_json): per condition, every open-loop and
// graph run with its mean velocity and its v(t) series, and the paper's own values beside them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

// The declarations only: the full header costs seconds of compile time in every includer.
#include <nlohmann/json_fwd.hpp>

#include "keyframes/io/json_document.h"

namespace sg {

struct VelocityRun {
  std::string mode;  // "open-loop", "graph" or "reflex"
  std::uint64_t seed = 0;
  bool ok = true;
  double duration_s = 0;
  double mean_velocity_cm_s = 0;
  double sample_period_s = 0;
  std::vector<double> velocity_cm_s;  // v(t), the last sample at duration_s

  // Time of sample i, s: the series starts once v(t) is defined (after 2T).
  double time_of(std::size_t i) const;
};

struct ConditionVelocities {
  std::string condition;  // the spec, e.g. "friction=0.1"
  std::string label;      // for people, e.g. "friction 10 %"
  double paper_open_loop_cm_s = 0;
  double paper_graph_cm_s = 0;
  std::optional<double> paper_sd_cm_s;  // the noise experiment reports one
  std::vector<VelocityRun> open_loop, graph;
  // The sensory-feedback baseline (results.json's "reflex"; empty in older files and the
  // noise row).
  std::vector<VelocityRun> reflex;
};

struct VelocityResults {
  std::vector<ConditionVelocities> conditions;  // Sec. III-B's five, then the noise experiment
};

// Throws InputError(file, line, reason) for a file that is not a results.json of ours.
VelocityResults velocity_results_from_json(const JsonDocument& document);
VelocityResults load_velocity_results(const std::string& path);
// For results still in memory (sensegraph paper): file_label names them in errors.
VelocityResults velocity_results_from_json(const nlohmann::json& results,
                                           const std::string& file_label);

// Mean and sample standard deviation (0 for fewer than two values) of the runs' means.
struct MeanSd {
  double mean = 0, sd = 0;
  std::size_t n = 0;
};
MeanSd mean_velocity_of(const std::vector<VelocityRun>& runs);

}  // namespace sg
