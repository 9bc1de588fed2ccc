// Motions imported from other tools' files (Webots .motion, CSV tables) may leave robot joints
// to no key at all: the file does not list them, or never gives them a value. sensegraph needs
// every joint set by some key, so such a joint gets a value in the first key.
#pragma once

#include <string>
#include <vector>

#include "keyframes/motion.h"

namespace sg {

// Every joint of motion.joints (the robot's, in robot_joints order) that no key sets is set in
// the first key to the robot's zero clamped into the joint's limits; then every key is
// normalised (normalise_key). Returns the names of the joints it set, in joint order. The
// motion needs at least one key, and keys with one flag per joint where they are partial.
std::vector<std::string> set_unkeyed_joints_to_rest(Motion& motion,
                                                    const std::vector<JointLimit>& robot_joints);

// The joints for a message: "\"a\", \"b\"", at most six of them, then "and N more".
std::string unkeyed_joints_text(const std::vector<std::string>& joints);

}  // namespace sg
