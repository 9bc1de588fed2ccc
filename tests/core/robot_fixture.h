// Shared by the core tests and benchmarks: the built-in robot, the small general test robot
// (tests/core/data/two_links.urdf, also a seed of the URDF fuzz corpus), and the kneeling (hands
// and knees) posture, the start posture of a crawl.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "core/experiment/kneeling_checks.h"
#include "core/robot/robot_loader.h"
#include "core/robot/robot_model.h"
#include "keyframes/io/input_file.h"
#include "keyframes/motion_file.h"

namespace sg::test {

inline std::string asset(const std::string& relative) {
  // Appended rather than std::string(SG_SOURCE_DIR) + "/" + relative: for that temporary,
  // GCC 12 at -O1 issues a false -Warray-bounds inside char_traits (test_determinism.cpp).
  std::string path = SG_SOURCE_DIR;
  path += '/';
  path += relative;
  return path;
}

inline const RobotModel& humanoid() {
  static const RobotModel robot = load_robot(asset("assets/robot/humanoid22.urdf"));
  return robot;
}

// A two-link arm with a fixed marker link: fixed joints, a cylinder, a massless link. Its lines
// are referred to by number in the loader's tests.
inline const std::string& two_links_urdf() {
  static const std::string text = read_input_file(asset("tests/core/data/two_links.urdf"));
  return text;
}

// A motion of assets/motions (e.g. "crawl"), loaded against the built-in robot.
inline Motion motion_asset(const std::string& name) {
  return load_motion(asset("assets/motions/" + name + ".json"), humanoid().joint_limits());
}

inline const Motion& crawl_motion() {
  static const Motion m = motion_asset("crawl");
  return m;
}

constexpr double kDeg = M_PI / 180.0;

// The kneeling posture lives in core (core/experiment/kneeling_checks.h): the time-step study
// measures the same physical expectations as the tests.
using sg::kneeling_pose;
using sg::kneeling_rpy;

}  // namespace sg::test
