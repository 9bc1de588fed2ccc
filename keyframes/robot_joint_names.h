// The robot's joints by name, as the motion readers (JSON, Webots, CSV) look up the joints a
// file names: a joint's index, and the one reason all of them give for a name that is none.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "keyframes/motion.h"

namespace sg {

class RobotJointNames {
 public:
  explicit RobotJointNames(const std::vector<JointLimit>& joints);

  // In the robot's order: what Motion::joints becomes.
  const std::vector<std::string>& names() const { return names_; }
  std::optional<std::size_t> find(std::string_view name) const;
  // `unknown joint "l_knee_pich" (did you mean "l_knee_pitch"?)`
  std::string unknown(std::string_view name) const;

 private:
  std::vector<std::string> names_;
  std::unordered_map<std::string, std::size_t> index_;
};

}  // namespace sg
