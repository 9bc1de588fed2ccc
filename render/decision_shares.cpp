#include "render/decision_shares.h"

#include <nlohmann/json.hpp>

#include "core/graph/decision.h"
#include "keyframes/io/json_fields.h"

namespace sg {

namespace {

static_assert(kDecisionBranchCount == std::tuple_size_v<decltype(DecisionShares::branch)>);
static_assert(kChannelKindCount == std::tuple_size_v<decltype(DecisionShares::channel_kind)>);

// counts[i] += the member named to_string(Enum(i)); a missing name adds nothing (a branch or
// kind a file predates).
template <typename Enum, std::size_t N>
void add_counts(const JsonObject& counts, std::array<double, N>& out) {
  for (std::size_t i = 0; i < N; ++i)
    if (const auto n = counts.find(to_string(static_cast<Enum>(i))))
      out[i] += static_cast<double>(n->integer(0));
}

// what: "condition 2" or "\"noise\"", for messages.
DecisionShares read_condition(const JsonField& field, const std::string& what,
                              const std::string& fallback_label) {
  const JsonObject p = field.named(what).object().with_prefix(what + ": ");
  DecisionShares row;
  row.label = p.string_or("label", fallback_label);
  if (row.label.empty()) row.label = p.string_or("condition", "");
  const JsonArray runs = p.get("graph").array("an array of runs");
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const JsonObject run = runs[k].object("a run object");
    // As results.md's decision table: a failed run stopped early, its counts would skew the shares.
    if (!run.boolean_or("ok", true)) continue;
    const auto graph = run.find("graph");
    if (!graph) continue;
    const auto decisions = graph->object().find("decisions");
    if (!decisions) continue;
    const JsonObject d = decisions->object();
    if (const auto b = d.find("per_branch")) add_counts<DecisionBranch>(b->object(), row.branch);
    if (const auto c = d.find("per_channel_kind"))
      add_counts<ChannelKind>(c->object(), row.channel_kind);
  }
  return row;
}

std::vector<DecisionShares> read_results(const JsonInput& input) {
  const JsonObject root = json_root_object(input, "results");
  std::vector<DecisionShares> out;
  const JsonArray list = root.get("conditions").array("an array of conditions");
  for (std::size_t i = 0; i < list.size(); ++i)
    out.push_back(read_condition(list[i], "condition " + std::to_string(i), ""));
  if (const auto noise = root.find("noise"))
    out.push_back(read_condition(*noise, "\"noise\"", "rough terrain + servo noise"));
  return out;
}

}  // namespace

std::vector<DecisionShares> decision_shares_from_results(const nlohmann::json& results,
                                                         const std::string& file_label) {
  return read_results(JsonInput(results, file_label));
}

std::vector<DecisionShares> decision_shares_from_results(const JsonDocument& document) {
  return read_results(JsonInput(document));
}

}  // namespace sg
