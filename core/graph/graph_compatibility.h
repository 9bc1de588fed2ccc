// Whether a graph was recorded on the robot it is about to drive, shared by check_compatible()
// (a graph in memory) and load_graph_for_robot() (a file, whose lines it can name).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/graph/motion_graph.h"

namespace sg {

struct GraphRobotMismatch {
  std::string field;                 // "joint_names" or "fsr_names", as in the file's metadata
  std::optional<std::size_t> index;  // the first name that differs; none: the counts differ
  std::string reason;                // one line, naming both robots' values
};

// The first difference between the joints and FSRs the graph was recorded with and these.
std::optional<GraphRobotMismatch> graph_robot_mismatch(const GraphMetadata& metadata,
                                                       const std::vector<std::string>& joint_names,
                                                       const std::vector<std::string>& fsr_names);

}  // namespace sg
