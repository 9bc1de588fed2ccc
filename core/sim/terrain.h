// The ground as plain data, built from a Condition: an infinite plane (tilted for a slope)
// and, for rough terrain, the paper's field of tiles (Sec. III-B). The simulation turns it into
// ODE geoms; the renderer draws the same description.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "core/sim/condition.h"

namespace sg {

struct TerrainBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // full extents
};

// The paper's recipe, with its numbers as defaults.
struct RoughTerrainRecipe {
  double grid_spacing = 0.50;                   // m between grid points
  Eigen::Vector3d tile_size{0.70, 0.70, 0.14};  // m
  double max_translation = 0.30;                // m: X and Y offsets each U[0, max]
  double max_tilt_deg = 3.0;                    // pitch and roll each U[0, max]
  // Extent of the grid: the robot starts at the origin and crawls along +x.
  double x_min = -1.5, x_max = 30.0, y_min = -3.0, y_max = 3.0;
};

struct Terrain {
  Eigen::Vector3d plane_normal = Eigen::Vector3d::UnitZ();  // plane through the origin
  double slope_rad = 0;
  std::vector<TerrainBox> tiles;
  std::uint64_t seed = 0;  // the seed the tiles were drawn with (rough only)
  // The bar of "obstacle=H@X" (condition.h). The Simulation adds it once it has placed the
  // robot: X counts from the start centre of mass.
  std::vector<TerrainBox> obstacles;
};

// run_seed is used for the tiles when the condition does not fix a terrain seed.
Terrain make_terrain(const Condition& condition, std::uint64_t run_seed,
                     const RoughTerrainRecipe& recipe = {});

// The bar of obstacle=H@X: on the terrain's plane (tilted with a slope), its near face X
// metres ahead of start_com along the plane's +x, centred on the start COM's y.
TerrainBox obstacle_bar(const Condition::Obstacle& obstacle, const Terrain& terrain,
                        const Eigen::Vector3d& start_com);

}  // namespace sg
