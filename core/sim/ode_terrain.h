// The terrain's ODE geoms (the plane and rough terrain's tiles) and the broad phase that finds,
// for one robot geom, the ones it may touch. The tiles are static and lie on a grid, so a
// uniform grid of cells over their bounding boxes, built once, replaces ODE's spaces: a space's
// collide2 against the robot tests every one of the field's 833 tiles at every step (43 % of a
// rough-terrain step, docs/simulation.md "Where the time goes"), the grid a handful. The narrow
// phase is the same dCollide on the same geoms, so the surface is the same
// (tests/core/test_ode_terrain.cpp compares contacts with a space's on a grid of points).
#pragma once

#include <ode/ode.h>

#include <array>
#include <cstdint>
#include <vector>

#include "core/sim/terrain.h"

namespace sg {

class OdeTerrain {
 public:
  OdeTerrain() = default;
  ~OdeTerrain();
  OdeTerrain(const OdeTerrain&) = delete;
  OdeTerrain& operator=(const OdeTerrain&) = delete;

  // Creates the geoms (in no space) and the cell grid. Call once.
  void build(const Terrain& terrain);

  // The plane, then every tile whose bounding box overlaps `aabb` (ODE's layout: min x, max x,
  // min y, max y, min z, max z), each once and in the terrain's tile order: the contacts, and
  // so the run, do not depend on how the cells cut the field.
  template <typename Visit>
  void for_each_near(const dReal aabb[6], Visit&& visit) {
    visit(plane_);
    for (size_t i = 0; i < obstacles_.size(); ++i)
      if (overlaps(obstacle_boxes_[i], aabb)) visit(obstacles_[i]);
    if (tiles_.empty()) return;
    gather(aabb);
    for (std::uint32_t t : candidates_) visit(tiles_[t]);
  }

  // A bar of obstacle=H@X (added after the robot is placed: it stands relative to the start
  // COM). Few, so visited by a box test rather than the cell grid.
  void add_obstacle(const TerrainBox& box);
  bool is_obstacle(dGeomID geom) const;
  size_t obstacle_count() const { return obstacles_.size(); }
  dGeomID obstacle(size_t i) const { return obstacles_[i]; }

  size_t tile_count() const { return tiles_.size(); }
  dGeomID plane() const { return plane_; }
  dGeomID tile(size_t i) const { return tiles_[i]; }

 private:
  using Box = std::array<double, 6>;  // ODE AABB layout
  static bool overlaps(const Box& b, const dReal aabb[6]) {
    return !(b[0] > aabb[1] || b[1] < aabb[0] || b[2] > aabb[3] || b[3] < aabb[2] ||
             b[4] > aabb[5] || b[5] < aabb[4]);
  }
  // Fills candidates_ with the tiles overlapping aabb, ascending.
  void gather(const dReal aabb[6]);
  int cell_x(double x) const;
  int cell_y(double y) const;

  dGeomID plane_ = nullptr;
  std::vector<dGeomID> tiles_;
  std::vector<Box> tile_boxes_;
  // Cells of cell_size_ over [x0_, x0_ + nx_ * cell_size_) x [y0_, ...): tile indices per cell
  // (a tile in every cell its box overlaps), as offsets into cell_tiles_.
  double x0_ = 0, y0_ = 0, cell_size_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> cell_begin_, cell_tiles_;
  // Per tile, the last query that listed it: each tile once per query without a sort of
  // duplicates.
  std::vector<std::uint32_t> tile_stamp_;
  std::uint32_t stamp_ = 0;
  std::vector<std::uint32_t> candidates_;
  std::vector<dGeomID> obstacles_;
  std::vector<Box> obstacle_boxes_;
};

}  // namespace sg
