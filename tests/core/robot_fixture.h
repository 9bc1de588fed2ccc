// Shared by the core tests and benchmarks: the built-in robot, the small general test robot
// (tests/core/data/two_links.urdf, also a seed of the URDF fuzz corpus), and a kneeling (hands
// and knees) posture, the start posture of a crawl, built from joint names so it reads like the
// paper's description rather than a list of numbers.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "core/robot/robot_loader.h"
#include "core/robot/robot_model.h"
#include "keyframes/io/input_file.h"
#include "keyframes/motion_file.h"

namespace sg::test {

inline std::string asset(const std::string& relative) {
  return std::string(SG_SOURCE_DIR) + "/" + relative;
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
constexpr double kKneelPitchDeg = 75.0;  // torso pitched forward: prone, head a little up

// Thighs vertical, shins flat on the floor, feet pointed back, arms straight down to the floor.
inline Eigen::VectorXd kneeling_pose(const RobotModel& r) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(r.joints.size()));
  auto set = [&](const char* name, double deg) { q[r.joint_index(name)] = deg * kDeg; };
  for (const char* side : {"l_", "r_"}) {
    const std::string s = side;
    set((s + "hip_pitch").c_str(), -kKneelPitchDeg);
    set((s + "knee_pitch").c_str(), kKneelPitchDeg);
    set((s + "ankle_pitch").c_str(), 80);
    set((s + "shoulder_pitch").c_str(), -kKneelPitchDeg);
  }
  return q;
}

inline Eigen::Vector3d kneeling_rpy() {
  return Eigen::Vector3d(0, kKneelPitchDeg * kDeg, 0);
}

}  // namespace sg::test
