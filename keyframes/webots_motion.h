// Webots .motion files: the pose lists that Webots' Motion class plays (its "documented CSV
// pose list"). Reading turns the poses into linear keys; writing samples a motion so that
// Webots' linear playback reproduces q(t). docs/formats.md ("Webots motion files") gives the
// layout and every rule.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "keyframes/imported_motion.h"
#include "keyframes/motion.h"

namespace sg {

inline constexpr std::string_view kWebotsMotionMagic = "#WEBOTS_MOTION";
inline constexpr std::string_view kWebotsMotionVersion = "V1.0";

// Reads a Webots motion against the robot's joints: one linear key per pose, at the pose's
// time; a joint the header does not list, or a "*" value, is not set by that key. The motion
// is named `name` and does not loop. Anything wrong throws InputError(file_label, line, reason).
ImportedMotion parse_webots_motion(std::string_view text, const std::string& file_label,
                                   const std::vector<JointLimit>& robot_joints,
                                   const std::string& name);

// The pose list that Webots' linear playback turns back into motion.sample(t), for t from 0 to
// motion.duration(): every joint at 0 and at the end, each joint's keys, a step's hold 1 ms
// before the next key, cubic segments sampled every kWebotsCubicStepMs; "*" for a joint a pose
// does not need. Times are whole milliseconds. Throws std::invalid_argument when two poses
// would fall on the same millisecond (keys less than 1 ms apart, or a step shorter than 2 ms).
std::string webots_motion_text(const Motion& motion);

inline constexpr int kWebotsCubicStepMs = 20;

}  // namespace sg
