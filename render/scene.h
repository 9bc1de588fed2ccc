// What the 3D renderer draws, as plain data: the robot in a posture, the ground, a grid on it
// and the centre-of-mass trail. Filled from a Simulation (simulation_scene.h), from forward
// kinematics (a posture thumbnail) or by the desktop app; the renderer reads nothing else.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "core/robot/robot_model.h"
#include "core/sim/terrain.h"
#include "render/hsv_color.h"

namespace sg {

// A posture drawn as a translucent robot of one colour over the scene (the editor's onion
// skin: the keys before and after the playhead).
struct GhostPosture {
  std::vector<Eigen::Isometry3d> link_poses;  // one per link of Scene::robot
  Rgb color{0.5, 0.5, 0.5};
  float alpha = 0.35f;
};

// An external force on the robot drawn as an arrow whose tip touches the point it acts on (a
// push=F@T condition's push on the torso): its length grows with the force.
struct ForceArrow {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // world: where the force acts
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // world, N
  double standoff = 0;          // m: the tip stops this short of the point (on the body's surface)
  Rgb color{0.85, 0.10, 0.45};  // magenta: no link or FSR colour is
};

// The arrow's length for a force: 5 mm per newton from 10 cm, so 5 N and 40 N differ at a
// glance and 40 N (0.3 m) still fits beside the 0.3 m robot.
inline double force_arrow_length(double newtons) {
  return 0.10 + 0.005 * newtons;
}

struct Scene {
  // The robot: not owned, may be null (terrain only). link_poses: world pose of each link.
  const RobotModel* robot = nullptr;
  std::vector<Eigen::Isometry3d> link_poses;
  // One colour per collision shape in FSR order (scene_colors.h); empty: link_colors().
  std::vector<Rgb> shape_colors;

  // The ground: not owned; null draws no ground, grid or shadow.
  const Terrain* terrain = nullptr;
  // Without the plane (a thumbnail on a white or transparent background) the shadow still
  // shows where the ground is; the grid needs the plane.
  bool draw_ground_plane = true;
  bool draw_grid = true;
  double grid_spacing = 0.1;  // m; every fifth line is darker
  // The robot's shadow from the sun, on the terrain and on itself (shadow_map.h).
  bool draw_shadow = true;

  // Drawn after everything solid and the grid, depth-tested against them: a ghost hidden
  // behind the robot does not show, one in front tints what it covers.
  std::vector<GhostPosture> ghosts;

  // Drawn solid, lit, not casting shadows (they are no bodies).
  std::vector<ForceArrow> forces;

  std::vector<Eigen::Vector3d> com_trail;  // world points, oldest first; drawn as a ribbon
  Rgb trail_color{0.10, 0.35, 0.95};

  // RGBA in [0, 1]; alpha 0 gives a transparent background in the read-back image.
  std::array<float, 4> background{0.84f, 0.88f, 0.93f, 1.0f};
};

}  // namespace sg
