// The Scene (scene.h) of a running Simulation: its robot in its current link poses, its
// terrain, shapes coloured by link or by FSR force, a push=F@T push as an arrow while it acts,
// and a centre-of-mass trail the caller collects. The Scene points into the Simulation: keep the
// Simulation alive while drawing.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/sim/simulation.h"
#include "render/scene.h"

namespace sg {

enum class ShapeColoring { Links, FsrForce };

struct SimulationSceneOptions {
  ShapeColoring coloring = ShapeColoring::Links;
  double max_fsr_force = 10;  // N: shapes reading this much or more are fully red
};

// The arrow of a push on the robot's root link (torso) at its centre of mass, where ODE
// applies it, its tip on the torso's surface.
ForceArrow push_arrow(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& link_poses,
                      const Eigen::Vector3d& force);

Scene simulation_scene(const Simulation& sim, const SimulationSceneOptions& options = {},
                       std::vector<Eigen::Vector3d> com_trail = {});

}  // namespace sg
