// The side file: what URDF cannot say about the robot — servo gains, torque and speed limits
// of the hobby servos, and the standard deviations of the encoder and FSR errors that the
// graph's normaliser divides by (paper Sec. II-A). JSON, documented in docs/formats.md.
#pragma once

#include <string>

#include "core/robot/robot_model.h"

namespace sg {

// Reads the side file and applies it to model; throws InputError(path, line, reason) on a bad
// file, an unknown joint, or a non-positive parameter. Unknown fields are errors (typos).
void apply_side_file(RobotModel& model, const std::string& path);

// Same, from text (file_label names it in messages).
void apply_side_file_text(RobotModel& model, const std::string& text,
                          const std::string& file_label);

}  // namespace sg
