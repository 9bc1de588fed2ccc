#include "app/gui/pose_drag.h"

#include <algorithm>
#include <cmath>

#include "core/robot/chain_ik.h"
#include "core/robot/kinematics.h"

namespace sg {

namespace {

// Pixels per radian below which a joint barely moves the grabbed point on screen (its axis
// points at the camera through the point, or the point sits on the axis): there the damping
// slows the angle instead of letting it spin.
constexpr double kTurnDampingPx = 8;
constexpr double kMaxTurnStep = 0.3;  // rad per step
constexpr int kTurnSteps = 10;        // per mouse position

double clamp_to_limits(const RobotJoint& joint, double angle) {
  return joint.limited && joint.lower <= joint.upper ? std::clamp(angle, joint.lower, joint.upper)
                                                     : angle;
}

Eigen::Vector2d projected(const DragView& view, const Eigen::Vector3d& p) {
  return project_to_pixel(view.camera, view.width, view.height, p)
      .value_or(Eigen::Vector2d::Zero());
}

}  // namespace

std::vector<int> link_joints(const RobotModel& robot, int link) {
  std::vector<int> joints;
  for (int l = link; l >= 0;) {
    const int j = robot.links[static_cast<std::size_t>(l)].parent_joint;
    if (j < 0) break;
    joints.push_back(j);
    l = robot.joints[static_cast<std::size_t>(j)].parent_link;
    if (l < 0 || !robot.links[static_cast<std::size_t>(l)].shapes.empty()) break;
  }
  return joints;
}

double turn_towards_pixel(const RobotModel& robot, const Eigen::VectorXd& q0,
                          const Eigen::Isometry3d& root, int joint, int link,
                          const Eigen::Vector3d& point_in_link, const DragView& view,
                          const Eigen::Vector2d& pixel) {
  const RobotJoint& rj = robot.joints[static_cast<std::size_t>(joint)];
  Eigen::VectorXd q = q0;
  for (int step = 0; step < kTurnSteps; ++step) {
    const std::vector<Eigen::Isometry3d> poses = forward_kinematics(robot, q, root);
    const Eigen::Vector3d p = poses[static_cast<std::size_t>(link)] * point_in_link;
    const Eigen::Isometry3d& child = poses[static_cast<std::size_t>(rj.child_link)];
    // How the point moves per radian, in the world and then on screen (a small step's
    // projection: the projection's derivative without writing it out).
    const Eigen::Vector3d velocity = (child.linear() * rj.axis).cross(p - child.translation());
    const double h = 1e-4;
    const Eigen::Vector2d at = projected(view, p);
    const Eigen::Vector2d rate = (projected(view, p + h * velocity) - at) / h;
    const Eigen::Vector2d error = pixel - at;
    const double d = rate.dot(error) / (rate.squaredNorm() + kTurnDampingPx * kTurnDampingPx);
    const double before = q[joint];
    q[joint] = clamp_to_limits(rj, before + std::clamp(d, -kMaxTurnStep, kMaxTurnStep));
    if (std::abs(q[joint] - before) < 1e-7) break;
  }
  return q[joint];
}

Eigen::Vector3d on_facing_plane(const DragView& view, const Eigen::Vector2d& pixel,
                                const Eigen::Vector3d& through) {
  const Ray ray = pixel_ray(view.camera, view.width, view.height, pixel);
  const Eigen::Vector3d normal = (view.camera.target - view.camera.eye()).normalized();
  const double along = ray.direction.dot(normal);
  // The plane faces the camera, so every ray through the picture meets it in front.
  if (std::abs(along) < 1e-9) return through;
  return ray.at(normal.dot(through - ray.origin) / along);
}

void PoseDrag::drag_to(const RobotModel& robot, const DragView& view,
                       const Eigen::Vector2d& pixel) {
  if ((pixel - press_pixel).norm() >= kDragThresholdPx) moved = true;
  if (!moved) return;
  if (kind == Kind::Turn) {
    q[joint] = turn_towards_pixel(robot, q, root, joint, link, grab_in_link, view, pixel);
    return;
  }
  ChainIkOptions options;
  options.max_iterations = 60;  // per mouse position: the next frame goes on from here
  q = solve_chain_ik(robot, q, root, chain, link, grab_in_link,
                     on_facing_plane(view, pixel, grab_world), options)
          .q;
}

std::vector<std::pair<std::size_t, double>> PoseDrag::angles() const {
  std::vector<std::pair<std::size_t, double>> out;
  const auto add = [&](int j) { out.emplace_back(static_cast<std::size_t>(j), q[j]); };
  if (kind == Kind::Turn)
    add(joint);
  else
    for (const int j : chain) add(j);
  return out;
}

bool PoseDrag::changed() const {
  for (const auto& [joint, radians] : angles())
    if (radians != start_q[static_cast<Eigen::Index>(joint)]) return true;
  return false;
}

}  // namespace sg
