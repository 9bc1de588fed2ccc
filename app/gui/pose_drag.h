// Posing the robot with the mouse in the 3D viewport, as plain math over the robot, its
// posture and the camera (no ImGui, no GL), so the viewport's behaviour is unit-tested:
//
// - A link selects the joints that turn it as a whole: its parent joint, then up through the
//   servo brackets (links without shapes) above it. Clicking a link again goes on up that
//   list (l_upper_arm: l_shoulder_roll, then l_shoulder_pitch).
// - Turning a joint: the point grabbed on the link follows the mouse as closely as the joint
//   lets it. Each frame takes a few damped least-squares steps of the angle that bring the
//   point's projection towards the mouse (docs/interpretation.md, "Posing in the viewport").
// - Reaching (Shift): the grabbed point is moved by chain IK (core/robot/chain_ik.h) over its
//   limb's joints, towards where the mouse meets the plane through the grabbed point that
//   faces the camera.
//
// The root is held where it was when the drag began, so what is dragged stays under the mouse
// (the editor's postures stand on the ground again once the drag is over).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "core/robot/robot_model.h"
#include "render/camera.h"

namespace sg {

// The joints that turn `link` with nothing between: its parent joint first, then each joint
// above a shapeless parent link. Empty for the root.
std::vector<int> link_joints(const RobotModel& robot, int link);

// The picture the drag happens in: the camera and its size in pixels.
struct DragView {
  OrbitCamera camera;
  int width = 0, height = 0;
};

// The new angle of `joint` (clamped into its limits) that brings point_in_link, on `link`
// (moved by the joint), to the pixel's projection, starting from q[joint]: a few damped
// least-squares steps in pixels. q: one angle per joint; root: the root link's pose.
double turn_towards_pixel(const RobotModel& robot, const Eigen::VectorXd& q,
                          const Eigen::Isometry3d& root, int joint, int link,
                          const Eigen::Vector3d& point_in_link, const DragView& view,
                          const Eigen::Vector2d& pixel);

// Where the pixel's ray meets the plane through `through` that faces the camera.
Eigen::Vector3d on_facing_plane(const DragView& view, const Eigen::Vector2d& pixel,
                                const Eigen::Vector3d& through);

// A drag under way in the viewport.
struct PoseDrag {
  enum class Kind { Turn, Reach };
  Kind kind = Kind::Turn;
  int link = -1;                                           // the link grabbed
  int joint = -1;                                          // Turn: the joint turned
  std::vector<int> chain;                                  // Reach: the joints the IK moves
  Eigen::Vector3d grab_in_link = Eigen::Vector3d::Zero();  // the grabbed point, link frame
  Eigen::Vector3d grab_world = Eigen::Vector3d::Zero();    // where it was grabbed
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();  // held during the drag
  Eigen::VectorXd start_q;                                 // the posture when the drag began
  Eigen::VectorXd q;                                       // the posture now
  Eigen::Vector2d press_pixel = Eigen::Vector2d::Zero();
  bool moved = false;          // the mouse went beyond the click threshold
  bool was_picked = false;     // the link was the picked one before the press (clicks cycle)
  std::uint64_t document = 0;  // Editor::document_id() the drag belongs to
  // Begun by the viewport panel's mouse input, which ends it when the button is let go (a drag
  // begun by a direct call, a test's, ends with its own viewport_release).
  bool by_mouse = false;

  // The mouse at pixel: updates q.
  void drag_to(const RobotModel& robot, const DragView& view, const Eigen::Vector2d& pixel);
  // The joints the drag moves, with their angles now.
  std::vector<std::pair<std::size_t, double>> angles() const;
  // Whether any of them differs from the start.
  bool changed() const;
};

// Pixels the mouse must travel before a press becomes a drag (below: a click).
inline constexpr double kDragThresholdPx = 3;

}  // namespace sg
