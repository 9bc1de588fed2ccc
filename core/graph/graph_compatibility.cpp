#include <string>

#include "core/graph/graph_file.h"
#include "keyframes/input_error.h"

namespace sg {

namespace {

// First difference between the names a graph was recorded with and those of the robot.
void check_names(const std::vector<std::string>& recorded, const std::vector<std::string>& robot,
                 const char* kind, const GraphMetadata& m, const std::string& file) {
  const std::string from = m.robot_name.empty() ? "" : " on robot '" + m.robot_name + "'";
  if (recorded.size() != robot.size()) {
    throw InputError(file, 0,
                     "graph was recorded" + from + " with " + std::to_string(recorded.size()) +
                         " " + kind + "s, this robot has " + std::to_string(robot.size()));
  }
  for (std::size_t i = 0; i < recorded.size(); ++i) {
    if (recorded[i] != robot[i]) {
      throw InputError(file, 0,
                       "graph was recorded" + from + ": its " + kind + " " + std::to_string(i) +
                           " is '" + recorded[i] + "', this robot's is '" + robot[i] + "'");
    }
  }
}

}  // namespace

void check_compatible(const MotionGraph& graph, const std::vector<std::string>& joint_names,
                      const std::vector<std::string>& fsr_names, const std::string& file) {
  check_names(graph.metadata().joint_names, joint_names, "joint", graph.metadata(), file);
  check_names(graph.metadata().fsr_names, fsr_names, "FSR", graph.metadata(), file);
}

}  // namespace sg
