// The per-decision log of a replay as CSV (`sensegraph replay --decisions OUT.csv`): one row per
// decision of the player, in clock order, for the robustness study (docs/robustness.md).
//
//   clock_s,branch,nearest,distance,channel_kind,channel,target,t_star_before_s,
//   t_star_after_s,t_star_advance_s,duration_s
//
// branch is edge | inside-no-edge | reach | hold; distance is ||s_c - s||_inf in normalised units
// (Delta is the threshold); channel names the joint, the FSR or "time" where that maximum is
// reached; target is empty for a hold; t_star_advance_s is how far t* moved forward around
// the cycle.
#pragma once

#include <string>
#include <vector>

#include "core/graph/decision.h"
#include "core/graph/motion_graph.h"

namespace sg {

std::string decisions_csv(const std::vector<Decision>& decisions, const GraphMetadata& metadata);

}  // namespace sg
