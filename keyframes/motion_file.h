// Motion files: JSON, angles in degrees, one object per key. The format and every rule the
// reader enforces are documented in docs/formats.md ("Motion files (JSON)").
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "keyframes/motion.h"
#include "keyframes/motion_validate.h"

namespace sg {

inline constexpr std::string_view kMotionFormatName = "sensegraph-motion";
// Version 2 added partial keys. The writer writes version 1 for a motion without them, so
// that files which need nothing new stay readable by older builds and their diffs stay small.
inline constexpr int kMotionFormatVersion = 2;

// Reads a motion from text against the robot's joints. Motion::joints becomes exactly the
// names of robot_joints, in that order. A version 1 key gives an angle for each of them; a
// version 2 key for at least one, and every joint is set by some key.
// Anything wrong throws InputError(file_label, line of the offending value, one-line reason).
Motion parse_motion(std::string_view text, const std::string& file_label,
                    const std::vector<JointLimit>& robot_joints);

// parse_motion() on the contents of a file; an unreadable file is InputError(path, 0, ...).
Motion load_motion(const std::string& path, const std::vector<JointLimit>& robot_joints);

// The file text for a motion: fixed field order, joints in Motion::joints order, 2-space
// indent, a final newline. Deterministic, and parse_motion(motion_to_json(m)) == m for a
// motion read from a file (angles are written as degree values that convert back to exactly
// the same radians; see degrees_for_file). An angle no degree value reaches exactly (about one
// in ten of arbitrary radian values) comes back one unit in the last place off, after which it
// is stable. Throws std::invalid_argument for a number that is not finite, which no file could
// hold, or a name that is not valid UTF-8.
std::string motion_to_json(const Motion& motion);

// Writes motion_to_json(motion) with write_file_atomically(); throws std::runtime_error on
// failure, leaving any existing file untouched.
void save_motion(const Motion& motion, const std::string& path);

}  // namespace sg
