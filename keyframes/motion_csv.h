// q(t) as a CSV table: a header "time_s,<joint>,...", then one row per sample, angles in
// degrees. Writing samples a motion at a fixed rate; reading decimates the samples to linear
// keys within a tolerance. docs/formats.md ("CSV tables of q(t)") gives the rules.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "keyframes/imported_motion.h"
#include "keyframes/motion.h"

namespace sg {

inline constexpr double kDefaultCsvRateHz = 100;
inline constexpr double kDefaultCsvToleranceDeg = 0.5;

// Rows at t = k / rate_hz from 0 while t < duration(), then one at duration() (one period of a
// loop, whose last row is q(period) = q(0)). rate_hz must be positive and finite
// (std::invalid_argument otherwise, or for more than kMaxCsvRows rows).
std::string motion_csv_text(const Motion& motion, double rate_hz);

inline constexpr std::size_t kMaxCsvRows = 10'000'000;

// Reads a table against the robot's joints (the first column "time_s" or "time", in seconds;
// the others robot joints, any subset in any order, degrees) and keeps the samples
// decimate_samples() keeps for tolerance_deg as linear keys. Joints without a column are
// unkeyed (ImportedMotion::unkeyed_joints). The motion is named `name` and does not loop.
// Anything wrong throws InputError(file_label, line, reason).
ImportedMotion parse_motion_csv(std::string_view text, const std::string& file_label,
                                const std::vector<JointLimit>& robot_joints,
                                const std::string& name, double tolerance_deg);

}  // namespace sg
