#include "keyframes/robot_joint_names.h"

#include "keyframes/io/json_fields.h"
#include "keyframes/io/name_suggestion.h"

namespace sg {

RobotJointNames::RobotJointNames(const std::vector<JointLimit>& joints) {
  for (std::size_t j = 0; j < joints.size(); ++j) {
    names_.push_back(joints[j].name);
    index_.emplace(joints[j].name, j);
  }
}

std::optional<std::size_t> RobotJointNames::find(std::string_view name) const {
  const auto it = index_.find(std::string(name));
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

std::string RobotJointNames::unknown(std::string_view name) const {
  const std::string text(name);
  return "unknown joint " + json_quoted(text) + did_you_mean(text, names_);
}

}  // namespace sg
