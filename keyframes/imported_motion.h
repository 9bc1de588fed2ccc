// A motion read from another tool's file (Webots .motion, a CSV table), and what the reader
// had to make up or leave out, for the command line and the app to report.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "keyframes/motion.h"

namespace sg {

struct ImportedMotion {
  Motion motion;
  // Robot joints that no pose or column sets: the first key sets them to the robot's zero
  // clamped into their limits (set_unkeyed_joints_to_rest).
  std::vector<std::string> unkeyed_joints;
  // A sampled table (CSV): how many samples it had, and the largest deviation in degrees of
  // the kept keys' q(t) from a sample (at most the tolerance). 0 for pose lists.
  std::size_t samples = 0;
  double max_error_deg = 0;
};

}  // namespace sg
