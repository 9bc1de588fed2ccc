// How the graph replay decided, per condition, read from the results.json that `sensegraph
// paper` writes (core/experiment/paper_report.h, paper_results_json): the counts of Sec. II-B's
// branches and of the kind of sensory channel that set the distance to the nearest node, summed
// over a condition's graph runs. decision_figure.h draws them.
#pragma once

#include <array>
#include <string>
#include <vector>

// The declarations only: the full header costs seconds of compile time in every includer.
#include <nlohmann/json_fwd.hpp>

#include "keyframes/io/json_document.h"

namespace sg {

struct DecisionShares {
  std::string label;  // the condition, for people ("friction 10 %")
  // Counts, not shares. DecisionBranch order: edge, inside Delta with no later edge, reach,
  // hold (core/graph/decision.h).
  std::array<double, 4> branch{};
  // ChannelKind order: joint, force, time: the kind of the coordinate of the normalised state
  // where the L-infinity distance to the nearest node is reached.
  std::array<double, 3> channel_kind{};
};

// One row per entry of "conditions" (its "label", else its "condition"), then one for "noise"
// ("rough terrain + servo noise") when the file has it. Sums
// graph[k].graph.decisions.per_branch / per_channel_kind over the runs with "ok": true; a run
// without "decisions" (files from before the decision log) adds nothing, so such a condition
// gets a row of zeros. Throws InputError(file, line, reason) for a file that is not a
// results.json of ours; file_label names results still in memory in those messages.
std::vector<DecisionShares> decision_shares_from_results(
    const nlohmann::json& results, const std::string& file_label = "results.json");
std::vector<DecisionShares> decision_shares_from_results(const JsonDocument& document);

}  // namespace sg
