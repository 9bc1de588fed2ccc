// The rough field's tiles on the GPU: one static vertex buffer (tile_mesh.h), uploaded when the
// tiles change, and an index buffer rewritten every frame with the tiles nearest the eye first.
// On llvmpipe shading fragments is the cost of a frame, and front to back the depth test
// rejects hidden ones before they are shaded; one draw per run of tiles replaces one draw per
// tile. Attributes: position 0, normal 1, colour 2. Needs a current context with GL loaded for
// its whole life.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/sim/terrain.h"
#include "render/tile_mesh.h"

namespace sg {

class TileBatch {
 public:
  TileBatch();
  ~TileBatch();
  TileBatch(const TileBatch&) = delete;
  TileBatch& operator=(const TileBatch&) = delete;

  // Uploads the tiles unless they equal the ones uploaded last (compared by value: a terrain
  // is a few hundred boxes, comparing them costs microseconds, a new upload a millisecond).
  void set_tiles(const std::vector<TerrainBox>& tiles);
  size_t size() const { return mesh_.centers.size(); }
  const TileMesh& mesh() const { return mesh_; }

  // Consecutive tiles, nearest the eye first, with the same `group` (one entry per tile given to
  // order()): one draw call.
  struct Run {
    size_t first = 0, count = 0;  // in tiles, in this frame's order
    char group = 0;
  };
  // Orders the tiles nearest the eye first into the index buffer and returns the runs.
  const std::vector<Run>& order(const Eigen::Vector3d& eye, const std::vector<char>& group);
  // Draws a run of the last order() with the program in use.
  void draw(const Run& run) const;

 private:
  unsigned vao_ = 0, vertex_buffer_ = 0, index_buffer_ = 0;
  std::vector<TerrainBox> uploaded_;
  TileMesh mesh_;
  std::vector<std::pair<double, std::uint32_t>> order_;  // reused every frame
  std::vector<std::uint32_t> indices_;
  std::vector<Run> runs_;
};

}  // namespace sg
