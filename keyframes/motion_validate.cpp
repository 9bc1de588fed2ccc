#include "keyframes/motion_validate.h"

#include <algorithm>
#include <cmath>

#include "keyframes/angle_units.h"
#include "keyframes/io/name_suggestion.h"
#include "keyframes/io/number_text.h"

namespace sg {

namespace {

std::string degrees_text(double radians) {
  return rounded_text(radians_to_degrees(radians), 4);
}

std::string seconds_text(double seconds) {
  return shortest_text(seconds) + " s";
}

void check_joints(const Motion& motion, const std::vector<JointLimit>& robot_joints,
                  std::vector<std::string>& problems) {
  std::vector<std::string> robot_names;
  for (const JointLimit& joint : robot_joints) robot_names.push_back(joint.name);
  for (std::size_t j = 0; j < motion.joints.size(); ++j) {
    const std::string& name = motion.joints[j];
    if (!find_joint(robot_joints, name)) {
      problems.push_back("unknown joint \"" + name + "\"" + did_you_mean(name, robot_names));
    }
    if (motion.joint_index(name) != static_cast<int>(j)) {  // an earlier entry has this name
      problems.push_back("joint \"" + name + "\" is listed more than once");
    }
  }
  for (const std::string& name : robot_names) {
    if (motion.joint_index(name) < 0) {
      problems.push_back("robot joint \"" + name + "\" is missing from the motion");
    }
  }
}

void check_timing(const Motion& motion, std::vector<std::string>& problems) {
  if (motion.loop) {
    if (!std::isfinite(motion.period)) {
      problems.push_back("loop period is not a finite number");
    } else if (motion.period <= 0) {
      problems.push_back("loop period must be positive, is " + seconds_text(motion.period));
    } else if (!motion.keys.empty() && motion.period <= motion.keys.back().time) {
      problems.push_back("loop period " + seconds_text(motion.period) +
                         " must be greater than the last key's time " +
                         seconds_text(motion.keys.back().time));
    }
  } else if (motion.period != 0) {
    problems.push_back("period is " + seconds_text(motion.period) +
                       " but the motion does not loop (it must be 0)");
  }
}

void check_key(const Motion& motion, std::size_t i, const std::vector<JointLimit>& robot_joints,
               std::vector<std::string>& problems) {
  const Key& key = motion.keys[i];
  const std::string prefix = "key " + std::to_string(i) + ": ";
  if (!std::isfinite(key.time)) {
    problems.push_back(prefix + "time is not a finite number");
  } else if (key.time < 0) {
    problems.push_back(prefix + "time " + seconds_text(key.time) + " is negative");
  } else if (i > 0 && !(key.time > motion.keys[i - 1].time)) {
    problems.push_back(prefix + "time " + seconds_text(key.time) +
                       " is not after the previous key's time " +
                       seconds_text(motion.keys[i - 1].time));
  }
  if (key.interp != Interpolation::Step && key.interp != Interpolation::Linear &&
      key.interp != Interpolation::Cubic) {
    problems.push_back(prefix + "invalid interpolation kind " +
                       std::to_string(static_cast<int>(key.interp)));
  }
  if (key.angles.size() != motion.joints.size()) {
    problems.push_back(prefix + "has " + std::to_string(key.angles.size()) + " angles for " +
                       std::to_string(motion.joints.size()) + " joints");
    return;
  }
  if (!key.set.empty()) {
    if (key.set.size() != motion.joints.size()) {
      problems.push_back(prefix + "has " + std::to_string(key.set.size()) + " set flags for " +
                         std::to_string(motion.joints.size()) + " joints");
      return;
    }
    if (key.set_count(motion.joints.size()) == 0) problems.push_back(prefix + "sets no joint");
  }
  for (std::size_t j = 0; j < key.angles.size(); ++j) {
    if (!key.sets(j)) continue;
    const double angle = key.angles[j];
    if (!std::isfinite(angle)) {
      problems.push_back(prefix + "angle of \"" + motion.joints[j] + "\" is not a finite number");
    } else if (const JointLimit* joint = find_joint(robot_joints, motion.joints[j])) {
      if (auto problem = angle_limit_problem(*joint, angle)) problems.push_back(prefix + *problem);
    }
  }
}

// With partial keys a joint could be left to no key at all, and then it has no curve.
void check_every_joint_is_set(const Motion& motion, std::vector<std::string>& problems) {
  for (std::size_t j = 0; j < motion.joints.size(); ++j) {
    const bool set = std::any_of(motion.keys.begin(), motion.keys.end(), [&](const Key& key) {
      return key.set.size() != motion.joints.size() ? key.set.empty() : key.set[j];
    });
    if (!set && !motion.keys.empty())
      problems.push_back("no key sets joint \"" + motion.joints[j] + "\"");
  }
}

}  // namespace

const JointLimit* find_joint(const std::vector<JointLimit>& robot_joints, std::string_view name) {
  const auto it = std::find_if(robot_joints.begin(), robot_joints.end(),
                               [&](const JointLimit& joint) { return joint.name == name; });
  return it == robot_joints.end() ? nullptr : &*it;
}

std::optional<std::string> angle_limit_problem(const JointLimit& joint, double radians,
                                               std::optional<double> written_degrees) {
  if (radians >= joint.lower && radians <= joint.upper) return std::nullopt;
  const std::string value =
      written_degrees ? shortest_text(*written_degrees) : degrees_text(radians);
  return "\"" + joint.name + "\" is " + value + " deg, outside its limits [" +
         degrees_text(joint.lower) + ", " + degrees_text(joint.upper) + "] deg";
}

std::vector<std::string> validate_motion(const Motion& motion,
                                         const std::vector<JointLimit>& robot_joints) {
  std::vector<std::string> problems;
  if (motion.name.empty()) problems.push_back("the motion has no name");
  check_joints(motion, robot_joints, problems);
  const StartOrientation& start = motion.start;
  if (!std::isfinite(start.roll) || !std::isfinite(start.pitch) || !std::isfinite(start.yaw)) {
    problems.push_back("start orientation is not finite");
  }
  if (motion.keys.empty()) problems.push_back("the motion has no keys");
  check_timing(motion, problems);
  for (std::size_t i = 0; i < motion.keys.size(); ++i) check_key(motion, i, robot_joints, problems);
  check_every_joint_is_set(motion, problems);
  return problems;
}

}  // namespace sg
