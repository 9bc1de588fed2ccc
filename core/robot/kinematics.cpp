#include "core/robot/kinematics.h"

namespace sg {

std::vector<Eigen::Isometry3d> forward_kinematics(const RobotModel& robot, const Eigen::VectorXd& q,
                                                  const Eigen::Isometry3d& root_pose) {
  std::vector<Eigen::Isometry3d> pose(robot.links.size(), root_pose);
  // Links are stored parents first, so one pass suffices.
  for (size_t i = 1; i < robot.links.size(); ++i) {
    const int j = robot.links[i].parent_joint;
    if (j < 0) continue;
    const RobotJoint& joint = robot.joints[j];
    const double angle = j < q.size() ? q[j] : 0.0;
    pose[i] = pose[joint.parent_link] * joint.origin * Eigen::AngleAxisd(angle, joint.axis);
  }
  return pose;
}

Eigen::Matrix3d rotation_from_rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace sg
