#include "core/graph/graph_compatibility.h"

#include "core/graph/graph_file.h"
#include "keyframes/io/input_error.h"

namespace sg {

namespace {

std::optional<GraphRobotMismatch> names_mismatch(const std::vector<std::string>& recorded,
                                                 const std::vector<std::string>& robot,
                                                 const char* kind, const char* field,
                                                 const GraphMetadata& m) {
  const std::string from = m.robot_name.empty() ? "" : " on robot '" + m.robot_name + "'";
  if (recorded.size() != robot.size()) {
    return GraphRobotMismatch{field, std::nullopt,
                              "graph was recorded" + from + " with " +
                                  std::to_string(recorded.size()) + " " + kind +
                                  "s, this robot has " + std::to_string(robot.size())};
  }
  for (std::size_t i = 0; i < recorded.size(); ++i) {
    if (recorded[i] != robot[i]) {
      return GraphRobotMismatch{field, i,
                                "graph was recorded" + from + ": its " + kind + " " +
                                    std::to_string(i) + " is '" + recorded[i] +
                                    "', this robot's is '" + robot[i] + "'"};
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<GraphRobotMismatch> graph_robot_mismatch(const GraphMetadata& metadata,
                                                       const std::vector<std::string>& joint_names,
                                                       const std::vector<std::string>& fsr_names) {
  if (auto m = names_mismatch(metadata.joint_names, joint_names, "joint", "joint_names", metadata))
    return m;
  return names_mismatch(metadata.fsr_names, fsr_names, "FSR", "fsr_names", metadata);
}

void check_compatible(const MotionGraph& graph, const std::vector<std::string>& joint_names,
                      const std::vector<std::string>& fsr_names, const std::string& file) {
  if (const auto m = graph_robot_mismatch(graph.metadata(), joint_names, fsr_names))
    throw InputError(file, 0, m->reason);
}

}  // namespace sg
