// What the sweep figures show, read from the sweep.json that `sensegraph sweep` writes
// (core/experiment/sweep.h, sweep_json): per swept parameter, the graph / open-loop ratio of the
// mean velocities against the parameter's values, one line per condition and combination of
// the other parameters' values. sweep_figure.h draws them.
#pragma once

#include <string>
#include <vector>

// The declarations only: the full header costs seconds of compile time in every includer.
#include <nlohmann/json_fwd.hpp>

namespace sg {

struct SweepLine {
  std::string label;                  // "slope=20" or "slope=20, player.T_C=0.1"
  std::vector<double> x;              // the parameter's values, in the sweep's order
  std::vector<double> ratio_percent;  // 100 x graph / open-loop mean velocity; NaN: no ratio
};

struct SweepPlotData {
  std::string parameter;  // "servo.kp"
  std::string unit;       // from sweep_parameters.h; "" for a count or an unknown name
  std::vector<SweepLine> lines;
};

// One SweepPlotData per axis, in the file's order. Its lines: per condition (in "conditions"
// order), per combination of the other axes' values (the first axis varying slowest). A
// summary entry with "v_ratio": null (the open-loop mean was 0, as when every open-loop run of
// the cell failed) gives NaN, and so does an entry the summary lacks. A sweep without axes gives no
// plots: its cells differ only by condition, which the velocity bars of `sensegraph paper` show
// better than a line would. Throws InputError(file_label, 0, reason) for a document that is not a
// sweep.json of ours (a summary value that is not one of its axis's values, among others).
std::vector<SweepPlotData> sweep_plots_from_json(const nlohmann::json& sweep,
                                                 const std::string& file_label = "sweep.json");

// The severity curves of a sweep over conditions only (no axes) that includes "flat": per
// perturbation family (friction=F, slope=DEG, mass=M, roughness=S with "rough" as S = 1), the
// graph / open-loop ratio against the open-loop's own loss, 100 x (1 - v_open(c) / v_open(flat))
// in percent, each line starting at flat's point (loss 0). Combined conditions ("a=1,b=2") are
// left out. Empty when the sweep has axes or no flat condition; InputError as above.
std::vector<SweepPlotData> severity_plots_from_json(const nlohmann::json& sweep,
                                                    const std::string& file_label = "sweep.json");

}  // namespace sg
