#include "core/sim/ode_terrain.h"

#include <algorithm>
#include <cmath>

namespace sg {

OdeTerrain::~OdeTerrain() {
  for (dGeomID g : obstacles_) dGeomDestroy(g);
  for (dGeomID g : tiles_) dGeomDestroy(g);
  if (plane_) dGeomDestroy(plane_);
}

namespace {

dGeomID create_box_geom(const TerrainBox& t) {
  dGeomID g = dCreateBox(nullptr, t.size.x(), t.size.y(), t.size.z());
  dGeomSetPosition(g, t.center.x(), t.center.y(), t.center.z());
  dMatrix3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i * 4 + j] = t.rotation(i, j);
    r[i * 4 + 3] = 0;
  }
  dGeomSetRotation(g, r);
  return g;
}

}  // namespace

void OdeTerrain::add_obstacle(const TerrainBox& box) {
  dGeomID g = create_box_geom(box);
  dReal aabb[6];
  dGeomGetAABB(g, aabb);
  obstacles_.push_back(g);
  obstacle_boxes_.push_back({aabb[0], aabb[1], aabb[2], aabb[3], aabb[4], aabb[5]});
}

bool OdeTerrain::is_obstacle(dGeomID geom) const {
  return std::find(obstacles_.begin(), obstacles_.end(), geom) != obstacles_.end();
}

void OdeTerrain::build(const Terrain& terrain) {
  const Eigen::Vector3d& n = terrain.plane_normal;
  plane_ = dCreatePlane(nullptr, n.x(), n.y(), n.z(), 0);
  double x_min = INFINITY, x_max = -INFINITY, y_min = INFINITY, y_max = -INFINITY;
  double extent = 0;
  for (const TerrainBox& t : terrain.tiles) {
    dGeomID g = create_box_geom(t);
    dReal aabb[6];
    dGeomGetAABB(g, aabb);
    tiles_.push_back(g);
    tile_boxes_.push_back({aabb[0], aabb[1], aabb[2], aabb[3], aabb[4], aabb[5]});
    x_min = std::min(x_min, static_cast<double>(aabb[0]));
    x_max = std::max(x_max, static_cast<double>(aabb[1]));
    y_min = std::min(y_min, static_cast<double>(aabb[2]));
    y_max = std::max(y_max, static_cast<double>(aabb[3]));
    extent = std::max(
        {extent, static_cast<double>(aabb[1] - aabb[0]), static_cast<double>(aabb[3] - aabb[2])});
  }
  tile_stamp_.assign(tiles_.size(), 0);
  if (tiles_.empty()) return;
  // Cells as large as the largest tile: a tile overlaps at most four, and a robot geom (a few
  // centimetres) at most four.
  cell_size_ = extent;
  x0_ = x_min;
  y0_ = y_min;
  nx_ = std::max(1, static_cast<int>(std::ceil((x_max - x_min) / cell_size_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((y_max - y_min) / cell_size_)));
  std::vector<std::vector<std::uint32_t>> cells(static_cast<size_t>(nx_) * ny_);
  for (size_t t = 0; t < tiles_.size(); ++t) {
    const Box& b = tile_boxes_[t];
    for (int i = cell_x(b[0]); i <= cell_x(b[1]); ++i)
      for (int j = cell_y(b[2]); j <= cell_y(b[3]); ++j)
        cells[static_cast<size_t>(i) * ny_ + j].push_back(static_cast<std::uint32_t>(t));
  }
  cell_begin_.assign(cells.size() + 1, 0);
  for (size_t c = 0; c < cells.size(); ++c) {
    cell_begin_[c + 1] = cell_begin_[c] + static_cast<std::uint32_t>(cells[c].size());
    cell_tiles_.insert(cell_tiles_.end(), cells[c].begin(), cells[c].end());
  }
}

int OdeTerrain::cell_x(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - x0_) / cell_size_)), 0, nx_ - 1);
}

int OdeTerrain::cell_y(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - y0_) / cell_size_)), 0, ny_ - 1);
}

void OdeTerrain::gather(const dReal aabb[6]) {
  candidates_.clear();
  // Wholly outside the field (or not a number): no tile can touch it. The clamped cell indices
  // below would otherwise send a geom far away to the border cells, which is only slower.
  if (!(aabb[1] >= x0_ && aabb[0] <= x0_ + nx_ * cell_size_ && aabb[3] >= y0_ &&
        aabb[2] <= y0_ + ny_ * cell_size_))
    return;
  if (++stamp_ == 0) {  // wrapped: forget every old stamp
    std::fill(tile_stamp_.begin(), tile_stamp_.end(), 0);
    stamp_ = 1;
  }
  for (int i = cell_x(aabb[0]); i <= cell_x(aabb[1]); ++i) {
    for (int j = cell_y(aabb[2]); j <= cell_y(aabb[3]); ++j) {
      const size_t c = static_cast<size_t>(i) * ny_ + j;
      for (std::uint32_t k = cell_begin_[c]; k < cell_begin_[c + 1]; ++k) {
        const std::uint32_t t = cell_tiles_[k];
        if (tile_stamp_[t] == stamp_) continue;
        tile_stamp_[t] = stamp_;
        const Box& b = tile_boxes_[t];
        if (b[0] > aabb[1] || b[1] < aabb[0] || b[2] > aabb[3] || b[3] < aabb[2] ||
            b[4] > aabb[5] || b[5] < aabb[4])
          continue;
        candidates_.push_back(t);
      }
    }
  }
  std::sort(candidates_.begin(), candidates_.end());
}

}  // namespace sg
