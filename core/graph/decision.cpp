#include "core/graph/decision.h"

#include <numeric>
#include <stdexcept>

namespace sg {

const char* to_string(DecisionBranch branch) {
  switch (branch) {
    case DecisionBranch::Edge:
      return "edge";
    case DecisionBranch::InsideNoEdge:
      return "inside-no-edge";
    case DecisionBranch::OutsideReach:
      return "reach";
    case DecisionBranch::Hold:
      return "hold";
  }
  return "?";
}

const char* to_string(ChannelKind kind) {
  switch (kind) {
    case ChannelKind::Joint:
      return "joint";
    case ChannelKind::Force:
      return "force";
    case ChannelKind::Time:
      return "time";
  }
  return "?";
}

StateChannel state_channel(const GraphMetadata& metadata, std::size_t axis) {
  const std::size_t joints = metadata.joint_names.size();
  const std::size_t fsrs = metadata.fsr_names.size();
  if (axis < joints) return {ChannelKind::Joint, axis, metadata.joint_names[axis]};
  if (axis < joints + fsrs)
    return {ChannelKind::Force, axis - joints, metadata.fsr_names[axis - joints]};
  if (axis == joints + fsrs) return {ChannelKind::Time, 0, "time"};
  throw std::out_of_range("state_channel: axis " + std::to_string(axis) + " beyond the state");
}

DecisionCounts::DecisionCounts(std::size_t dimension) : per_axis(dimension, 0) {
  for (auto& v : per_branch_axis) v.assign(dimension, 0);
}

void DecisionCounts::add(const Decision& d) {
  const auto b = static_cast<std::size_t>(d.branch);
  ++per_branch[b];
  distance_sum[b] += d.distance;
  if (d.distance_axis < per_axis.size()) {
    ++per_axis[d.distance_axis];
    ++per_branch_axis[b][d.distance_axis];
  }
}

std::int64_t DecisionCounts::total() const {
  return std::accumulate(per_branch.begin(), per_branch.end(), std::int64_t{0});
}

std::int64_t DecisionCounts::per_kind(const GraphMetadata& metadata, ChannelKind kind) const {
  std::int64_t n = 0;
  for (std::size_t a = 0; a < per_axis.size(); ++a)
    if (state_channel(metadata, a).kind == kind) n += per_axis[a];
  return n;
}

}  // namespace sg
