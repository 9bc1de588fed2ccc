#include "keyframes/motion_edit_checks.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "keyframes/io/number_text.h"
#include "keyframes/motion_validate.h"

namespace sg::edit_checks {

void reject(const std::string& edit, const std::string& why) {
  throw std::invalid_argument(edit + ": " + why);
}

std::string seconds(double t) {
  return shortest_text(t) + " s";
}

void check_key_index(const Motion& motion, std::size_t key, const std::string& edit) {
  if (key >= motion.keys.size()) {
    reject(edit, "no key " + std::to_string(key) + " (the motion has " +
                     std::to_string(motion.keys.size()) + ")");
  }
}

void check_pose(const Motion& motion, const std::vector<double>& pose,
                const std::vector<JointLimit>& limits, const std::string& edit) {
  Key key;
  key.angles = pose;
  check_key_angles(motion, key, limits, edit);
}

void check_key_angles(const Motion& motion, const Key& key, const std::vector<JointLimit>& limits,
                      const std::string& edit) {
  if (key.angles.size() != motion.joints.size()) {
    reject(edit, "the pose has " + std::to_string(key.angles.size()) + " angles for " +
                     std::to_string(motion.joints.size()) + " joints");
  }
  if (!key.set.empty()) {
    if (key.set.size() != motion.joints.size()) {
      reject(edit, "the key has " + std::to_string(key.set.size()) + " set flags for " +
                       std::to_string(motion.joints.size()) + " joints");
    }
    if (key.set_count(motion.joints.size()) == 0) reject(edit, "the key sets no joint");
  }
  for (std::size_t j = 0; j < key.angles.size(); ++j) {
    if (!key.sets(j)) continue;
    if (!std::isfinite(key.angles[j]))
      reject(edit, "angle of \"" + motion.joints[j] + "\" is not finite");
    if (const JointLimit* joint = find_joint(limits, motion.joints[j])) {
      if (auto problem = angle_limit_problem(*joint, key.angles[j])) reject(edit, *problem);
    }
  }
}

void check_time_in_range(const Motion& motion, double time, const std::string& edit) {
  if (!std::isfinite(time)) reject(edit, "time is not finite");
  if (time < 0) reject(edit, "time " + seconds(time) + " is negative");
  if (motion.loop && time >= motion.period) {
    reject(edit,
           "time " + seconds(time) + " is not before the loop period " + seconds(motion.period));
  }
}

std::optional<std::string> joint_left_unset(const Motion& motion, const std::vector<Key>& keys) {
  for (std::size_t j = 0; j < motion.joints.size(); ++j) {
    if (std::none_of(keys.begin(), keys.end(), [&](const Key& key) { return key.sets(j); }))
      return motion.joints[j];
  }
  return std::nullopt;
}

void check_every_joint_set(const Motion& motion, const std::vector<Key>& keys,
                           const std::string& edit) {
  if (const auto joint = joint_left_unset(motion, keys)) {
    reject(edit, "no other key sets \"" + *joint + "\" (every joint needs a key that sets it)");
  }
}

}  // namespace sg::edit_checks
