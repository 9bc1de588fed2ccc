// The rough field's tiles (core/sim/terrain.h) as one triangle mesh in world coordinates, each
// tile a box in its own shade, so that the renderer uploads them once and draws them in a few
// calls instead of one draw (and three uniform uploads) per tile. Plain data, no GL.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "core/sim/terrain.h"
#include "render/hsv_color.h"

namespace sg {

struct TileMesh {
  static constexpr int kFloatsPerVertex = 9;  // x y z, nx ny nz, r g b
  static constexpr int kVerticesPerTile = 24;
  static constexpr int kIndicesPerTile = 36;

  std::vector<float> vertices;  // kVerticesPerTile per tile, tile by tile
  // The indices of one tile's triangles relative to its first vertex (counter-clockwise seen
  // from outside, as the unit box of mesh_data.h).
  std::array<std::uint32_t, kIndicesPerTile> tile_indices{};
  // Each tile's 8 corners (for the shadow footprint) and centre (for drawing nearest first).
  std::vector<std::array<Eigen::Vector3d, 8>> corners;
  std::vector<Eigen::Vector3d> centers;
};

TileMesh make_tile_mesh(const std::vector<TerrainBox>& tiles);

// A small, fixed variation per tile so neighbouring tiles of the rough field stay apart.
Rgb tile_color(size_t index);

}  // namespace sg
