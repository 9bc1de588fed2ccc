#include "render/posture_image.h"

#include <cmath>

#include "core/robot/kinematics.h"
#include "core/sim/terrain.h"
#include "render/osmesa_context.h"
#include "render/robot_camera.h"
#include "render/robot_renderer.h"
#include "render/shape_bounds.h"

namespace sg {

std::vector<Eigen::Isometry3d> grounded_posture(const RobotModel& robot, const Eigen::VectorXd& q,
                                                const Eigen::Vector3d& start_rpy) {
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
  root.linear() = rotation_from_rpy(start_rpy.x(), start_rpy.y(), start_rpy.z());
  std::vector<Eigen::Isometry3d> poses = forward_kinematics(robot, q, root);
  const double lowest = lowest_point_z(robot, poses);
  if (std::isfinite(lowest))
    for (Eigen::Isometry3d& p : poses) p.pretranslate(Eigen::Vector3d(0, 0, -lowest));
  return poses;
}

Scene posture_scene(const RobotModel& robot, const Eigen::VectorXd& q,
                    const Eigen::Vector3d& start_rpy, const Terrain* ground,
                    const PostureImageOptions& options) {
  Scene scene;
  scene.robot = &robot;
  scene.link_poses = grounded_posture(robot, q, start_rpy);
  scene.terrain = options.shadow ? ground : nullptr;
  scene.draw_ground_plane = false;
  scene.draw_grid = false;
  // Transparent: black at alpha 0, so the blended shadow stays black at its own alpha.
  scene.background =
      options.transparent ? std::array<float, 4>{0, 0, 0, 0} : std::array<float, 4>{1, 1, 1, 1};
  return scene;
}

OrbitCamera posture_camera(const RobotModel& robot, const Scene& scene, int width, int height,
                           const PostureImageOptions& options) {
  OrbitCamera camera = camera_on_robot(options.camera, robot, scene.link_poses,
                                       robot_box_center(robot, scene.link_poses), width, height);
  if (options.fixed_distance > 0) camera.distance = options.fixed_distance;
  return camera;
}

struct PostureRenderer::Impl {
  OsMesaContext context{64, 64};
  RobotRenderer renderer{still_image_options()};
  Terrain flat_ground;  // where the shadow falls
};

PostureRenderer::PostureRenderer() : impl_(std::make_unique<Impl>()) {}

PostureRenderer::~PostureRenderer() {
  try {
    impl_->context.make_current();  // the renderer's GL objects belong to this context
  } catch (...) {
    // Nothing to do: the context is going away with its objects anyway.
  }
}

Image PostureRenderer::render(const RobotModel& robot, const Eigen::VectorXd& q,
                              const Eigen::Vector3d& start_rpy, int width, int height,
                              const PostureImageOptions& options) {
  impl_->context.make_current();
  impl_->context.resize(width, height);
  const Scene scene =
      posture_scene(robot, q, start_rpy, options.shadow ? &impl_->flat_ground : nullptr, options);
  const OrbitCamera camera = posture_camera(robot, scene, width, height, options);
  impl_->renderer.draw(scene, camera, width, height);
  return impl_->context.read_pixels();
}

Image render_posture(const RobotModel& robot, const Eigen::VectorXd& q,
                     const Eigen::Vector3d& start_rpy, int width, int height,
                     const PostureImageOptions& options) {
  PostureRenderer renderer;
  return renderer.render(robot, q, start_rpy, width, height, options);
}

}  // namespace sg
