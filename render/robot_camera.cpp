#include "render/robot_camera.h"

#include "render/shape_bounds.h"

namespace sg {

OrbitCamera camera_on_robot(CameraPreset preset, const RobotModel& robot,
                            const std::vector<Eigen::Isometry3d>& link_poses,
                            const Eigen::Vector3d& target, int width, int height) {
  OrbitCamera camera = camera_from_preset(preset);
  frame_points(camera, target, shape_corner_points(robot, link_poses), width, height);
  return camera;
}

Eigen::Vector3d robot_box_center(const RobotModel& robot,
                                 const std::vector<Eigen::Isometry3d>& link_poses) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : shape_corner_points(robot, link_poses)) box.extend(p);
  if (box.isEmpty()) return Eigen::Vector3d::Zero();
  return box.center();
}

}  // namespace sg
