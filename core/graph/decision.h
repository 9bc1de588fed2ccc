// One decision of replay (Sec. II-B) as an observer sees it: which branch of the algorithm was
// taken, how far the sensed state was from the nearest node and which sensory channel set that
// distance, and how the virtual time t* moved. The robustness study (docs/robustness.md) reads
// these to see why the replay corrects, or fails to correct, a perturbation.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/graph/motion_graph.h"

namespace sg {

// The branches of the algorithm, in the paper's order.
enum class DecisionBranch {
  Edge,          // inside Delta: the heaviest later out-edge of the nearest node
  InsideNoEdge,  // inside Delta, but the nearest node has no out-edge later than t*: reach
  OutsideReach,  // outside Delta: reach the nearest node later than t* over T_C
  Hold,          // no node satisfies the time rule: hold the last targets
};
constexpr std::size_t kDecisionBranchCount = 4;

const char* to_string(DecisionBranch branch);  // "edge", "inside-no-edge", "reach", "hold"

// What a coordinate of the normalised state is (Normaliser: [angles, forces, time]).
enum class ChannelKind { Joint, Force, Time };
constexpr std::size_t kChannelKindCount = 3;

const char* to_string(ChannelKind kind);  // "joint", "force", "time"

struct Decision {
  double clock = 0.0;  // player clock at the decision, seconds
  DecisionBranch branch = DecisionBranch::Hold;
  NodeId nearest = 0;             // c = arg min ||s_i - s||
  double distance = 0.0;          // ||s_c - s||_inf, normalised units
  std::size_t distance_axis = 0;  // the coordinate of s where that maximum is reached
  std::optional<NodeId> target;   // head of e_h or n_d
  double t_star_before = 0.0;     // seconds
  double t_star_after = 0.0;
  double duration = 0.0;  // of the command issued, seconds
};

// Names a coordinate of the normalised state of a graph: its kind and which joint or FSR.
struct StateChannel {
  ChannelKind kind = ChannelKind::Time;
  std::size_t index = 0;  // joint or FSR number (0 for time)
  std::string name;       // the joint's or FSR's name, or "time"
};
StateChannel state_channel(const GraphMetadata& metadata, std::size_t axis);

// Counts over a replay's decisions: per branch, and per coordinate that set the distance
// (overall and per branch). Always kept by the player; cheap.
struct DecisionCounts {
  std::array<std::int64_t, kDecisionBranchCount> per_branch{};
  // [axis] over every decision, and [branch][axis].
  std::vector<std::int64_t> per_axis;
  std::array<std::vector<std::int64_t>, kDecisionBranchCount> per_branch_axis;
  // Sum of the distances per branch (their mean is the study's "how far outside Delta").
  std::array<double, kDecisionBranchCount> distance_sum{};

  DecisionCounts() = default;
  explicit DecisionCounts(std::size_t dimension);
  void add(const Decision& d);
  std::int64_t total() const;
  // Decisions whose distance was set by coordinates of one kind.
  std::int64_t per_kind(const GraphMetadata& metadata, ChannelKind kind) const;
};

}  // namespace sg
