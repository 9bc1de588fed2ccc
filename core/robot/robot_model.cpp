#include "core/robot/robot_model.h"

#include <limits>

namespace sg {

double RobotModel::total_mass() const {
  double m = 0;
  for (const RobotLink& l : links) m += l.mass;
  return m;
}

int RobotModel::joint_index(const std::string& n) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == n) return static_cast<int>(i);
  return -1;
}

int RobotModel::link_index(const std::string& n) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == n) return static_cast<int>(i);
  return -1;
}

std::vector<JointLimit> RobotModel::joint_limits() const {
  std::vector<JointLimit> out;
  out.reserve(joints.size());
  for (const RobotJoint& j : joints) {
    const double inf = std::numeric_limits<double>::infinity();
    out.push_back({j.name, j.limited ? j.lower : -inf, j.limited ? j.upper : inf});
  }
  return out;
}

std::vector<std::string> RobotModel::joint_names() const {
  std::vector<std::string> out;
  for (const RobotJoint& j : joints) out.push_back(j.name);
  return out;
}

std::vector<std::string> RobotModel::fsr_names() const {
  std::vector<std::string> out;
  for (const RobotLink& l : links)
    for (const CollisionShape& s : l.shapes) out.push_back(s.name);
  return out;
}

int RobotModel::fsr_count() const {
  int n = 0;
  for (const RobotLink& l : links) n += static_cast<int>(l.shapes.size());
  return n;
}

}  // namespace sg
