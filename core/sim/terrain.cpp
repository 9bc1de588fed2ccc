#include "core/sim/terrain.h"

#include <cmath>
#include <random>

#include "core/robot/kinematics.h"

namespace sg {

namespace {

// Uniform double in [lo, hi] from the raw 64-bit draws, so the tiles are the same on every
// standard library (std::uniform_real_distribution's algorithm is implementation-defined).
double uniform(std::mt19937_64& rng, double lo, double hi) {
  const double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);  // [0, 1)
  return lo + (hi - lo) * u;
}

}  // namespace

Terrain make_terrain(const Condition& condition, std::uint64_t run_seed,
                     const RoughTerrainRecipe& r) {
  Terrain t;
  t.slope_rad = condition.slope_deg * M_PI / 180.0;
  // Ascending along +x: the surface rises by tan(slope) per metre of x.
  t.plane_normal = Eigen::Vector3d(-std::sin(t.slope_rad), 0, std::cos(t.slope_rad));
  if (!condition.rough) return t;

  t.seed = condition.rough_seed.value_or(run_seed);
  std::mt19937_64 rng(t.seed);
  const double tilt = condition.rough_scale * r.max_tilt_deg * M_PI / 180.0;
  const double translation = condition.rough_scale * r.max_translation;
  const Eigen::Matrix3d slope_rotation = rotation_from_rpy(0, -t.slope_rad, 0);
  for (double x = r.x_min; x <= r.x_max + 1e-9; x += r.grid_spacing) {
    for (double y = r.y_min; y <= r.y_max + 1e-9; y += r.grid_spacing) {
      // 1-2) a tile centred on each grid point of the floor;
      // 3) moved by a uniform random X-Y translation, each component in [0, max];
      // 4) pitch and roll each uniform in [0, max_tilt].
      TerrainBox b;
      const double dx = uniform(rng, 0, translation);
      const double dy = uniform(rng, 0, translation);
      const double pitch = uniform(rng, 0, tilt);
      const double roll = uniform(rng, 0, tilt);
      b.center = slope_rotation * Eigen::Vector3d(x + dx, y + dy, 0);
      b.rotation = slope_rotation * rotation_from_rpy(roll, pitch, 0);
      b.size = r.tile_size;
      t.tiles.push_back(b);
    }
  }
  return t;
}

TerrainBox obstacle_bar(const Condition::Obstacle& obstacle, const Terrain& terrain,
                        const Eigen::Vector3d& start_com) {
  const Eigen::Matrix3d slope_rotation = rotation_from_rpy(0, -terrain.slope_rad, 0);
  // The start COM in the plane's frame (x along the slope, z along its normal).
  const Eigen::Vector3d com = slope_rotation.transpose() * start_com;
  TerrainBox b;
  b.size = Eigen::Vector3d(Condition::kObstacleDepth, Condition::kObstacleWidth, obstacle.height_m);
  b.center = slope_rotation *
             Eigen::Vector3d(com.x() + obstacle.distance_m + 0.5 * Condition::kObstacleDepth,
                             com.y(), 0.5 * obstacle.height_m);
  b.rotation = slope_rotation;
  return b;
}

}  // namespace sg
