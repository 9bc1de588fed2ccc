#include "render/simulation_scene.h"

#include "render/scene_colors.h"

namespace sg {

Scene simulation_scene(const Simulation& sim, const SimulationSceneOptions& options,
                       std::vector<Eigen::Vector3d> com_trail) {
  Scene scene;
  scene.robot = &sim.robot();
  scene.link_poses = sim.link_poses();
  scene.terrain = &sim.terrain();
  if (options.coloring == ShapeColoring::FsrForce)
    scene.shape_colors = fsr_force_colors(sim.robot(), sim.fsr_forces(), options.max_fsr_force);
  scene.com_trail = std::move(com_trail);
  return scene;
}

}  // namespace sg
