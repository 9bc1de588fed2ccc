#include "render/simulation_scene.h"

#include "render/scene_colors.h"
#include "render/shape_bounds.h"

namespace sg {

ForceArrow push_arrow(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& link_poses,
                      const Eigen::Vector3d& force) {
  ForceArrow arrow;
  arrow.point = link_poses.front() * robot.links.front().com;
  arrow.force = force;
  if (force.squaredNorm() > 0)
    arrow.standoff =
        exit_distance(robot.links.front(), link_poses.front(), arrow.point, -force.normalized());
  return arrow;
}

Scene simulation_scene(const Simulation& sim, const SimulationSceneOptions& options,
                       std::vector<Eigen::Vector3d> com_trail) {
  Scene scene;
  scene.robot = &sim.robot();
  scene.link_poses = sim.link_poses();
  scene.terrain = &sim.terrain();
  if (options.coloring == ShapeColoring::FsrForce)
    scene.shape_colors = fsr_force_colors(sim.robot(), sim.fsr_forces(), options.max_fsr_force);
  scene.com_trail = std::move(com_trail);
  // A push=F@T push during its 100 ms: an arrow onto the torso's centre of mass, where ODE
  // applies it (dBodyAddForce on the root body).
  if (const Eigen::Vector3d push = sim.push_force();
      push.squaredNorm() > 0 && !scene.link_poses.empty())
    scene.forces.push_back(push_arrow(sim.robot(), scene.link_poses, push));
  return scene;
}

}  // namespace sg
