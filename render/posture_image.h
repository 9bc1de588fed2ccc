// A picture of the robot in one posture, standing on the ground (its lowest point at z = 0),
// seen from a fixed direction: the thumbnails beside the graph nodes of the paper's Fig. 3.
// No simulation: the posture is placed by forward kinematics.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "core/robot/robot_model.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/scene.h"

namespace sg {

struct PostureImageOptions {
  CameraPreset camera = CameraPreset::ThreeQuarter;
  bool transparent = false;  // background alpha 0 (for compositing); else white
  bool shadow = true;        // the robot's shadow on the (undrawn) ground
  // m: the same camera distance for every posture, so thumbnails share one scale; 0 frames
  // each posture on its own.
  double fixed_distance = 0;
};

// World link poses for posture q with the root turned by start_rpy (roll, pitch, yaw, rad),
// lifted so the lowest point of any shape is at z = 0.
std::vector<Eigen::Isometry3d> grounded_posture(const RobotModel& robot, const Eigen::VectorXd& q,
                                                const Eigen::Vector3d& start_rpy);

// What a posture picture draws, for a RobotRenderer on a context of one's own (the desktop
// app's): the grounded posture over `ground` (for its shadow; null for none) without the
// ground plane or grid, and the camera that frames it at width x height.
Scene posture_scene(const RobotModel& robot, const Eigen::VectorXd& q,
                    const Eigen::Vector3d& start_rpy, const Terrain* ground,
                    const PostureImageOptions& options);
OrbitCamera posture_camera(const RobotModel& robot, const Scene& scene, int width, int height,
                           const PostureImageOptions& options);

// Renders many postures with one offscreen context and one set of shaders (creating those is
// most of the cost of a single image). Not thread-safe; one per thread. render() leaves its own
// offscreen context current: make yours current again afterwards.
class PostureRenderer {
 public:
  PostureRenderer();
  ~PostureRenderer();
  PostureRenderer(const PostureRenderer&) = delete;
  PostureRenderer& operator=(const PostureRenderer&) = delete;

  Image render(const RobotModel& robot, const Eigen::VectorXd& q, const Eigen::Vector3d& start_rpy,
               int width, int height, const PostureImageOptions& options = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One thumbnail (makes and discards a PostureRenderer).
Image render_posture(const RobotModel& robot, const Eigen::VectorXd& q,
                     const Eigen::Vector3d& start_rpy, int width, int height,
                     const PostureImageOptions& options = {});

}  // namespace sg
