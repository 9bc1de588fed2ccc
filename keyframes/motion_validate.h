// Checks that a motion is meaningful for a robot: the rules a motion file must follow (see
// docs/formats.md), applied to a motion in memory, e.g. before the editor saves it.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "keyframes/motion.h"

namespace sg {

// One line per problem, empty if the motion is valid for the robot. Checks: a name; joints that
// are exactly the robot's joints (each once, any order); at least one key; one finite angle
// within the joint's limits for every joint a key sets (all of them for a full key; a partial
// key's flags one per joint, setting at least one), and every joint set by some key; finite,
// non-negative, strictly increasing key times; a known interpolation kind; for a loop a finite
// period after the last key, for a motion that does not loop a period of 0; a finite start
// orientation. Keys are numbered from 0, as in the file's "keys" array.
std::vector<std::string> validate_motion(const Motion& motion,
                                         const std::vector<JointLimit>& robot_joints);

// The robot joint with this name, or nullptr.
const JointLimit* find_joint(const std::vector<JointLimit>& robot_joints, std::string_view name);

// Why `radians` is not an allowed angle for the joint, in degrees:
// "\"l_knee_pitch\" is 170 deg, outside its limits [0, 130] deg"; nullopt if it is allowed
// (limits are inclusive). written_degrees, if given, is shown instead of the converted value:
// the file reader passes the number as the user wrote it. Shared by the file reader,
// validate_motion and the edit operations so that all three word it alike.
std::optional<std::string> angle_limit_problem(const JointLimit& joint, double radians,
                                               std::optional<double> written_degrees = {});

}  // namespace sg
