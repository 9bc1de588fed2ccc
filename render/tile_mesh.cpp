#include "render/tile_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <stdexcept>

#include "render/mesh_data.h"

namespace sg {

namespace {

const Rgb kTileColor{0.66, 0.57, 0.46};

}  // namespace

Rgb tile_color(size_t index) {
  std::uint32_t h = static_cast<std::uint32_t>(index) * 2654435761u;
  h ^= h >> 15;
  const double f = 0.80 + 0.40 * static_cast<double>(h % 1000) / 999.0;
  return {std::min(1.0, kTileColor.r * f), std::min(1.0, kTileColor.g * f),
          std::min(1.0, kTileColor.b * f)};
}

TileMesh make_tile_mesh(const std::vector<TerrainBox>& tiles) {
  const MeshData box = make_unit_box();
  if (box.vertex_count() != TileMesh::kVerticesPerTile ||
      box.indices.size() != static_cast<size_t>(TileMesh::kIndicesPerTile))
    throw std::logic_error("tile mesh: the unit box changed shape");
  TileMesh mesh;
  std::copy(box.indices.begin(), box.indices.end(), mesh.tile_indices.begin());
  mesh.vertices.reserve(tiles.size() * TileMesh::kVerticesPerTile * TileMesh::kFloatsPerVertex);
  for (size_t i = 0; i < tiles.size(); ++i) {
    const TerrainBox& t = tiles[i];
    const Rgb c = tile_color(i);
    for (int v = 0; v < box.vertex_count(); ++v) {
      const float* src = &box.vertices[static_cast<size_t>(v) * MeshData::kFloatsPerVertex];
      const Eigen::Vector3d p(src[0], src[1], src[2]), n(src[3], src[4], src[5]);
      const Eigen::Vector3d world = t.center + t.rotation * p.cwiseProduct(t.size);
      // The unit box's normals are along its axes, so scaling does not turn them.
      const Eigen::Vector3d normal = (t.rotation * n).normalized();
      mesh.vertices.insert(
          mesh.vertices.end(),
          {static_cast<float>(world.x()), static_cast<float>(world.y()),
           static_cast<float>(world.z()), static_cast<float>(normal.x()),
           static_cast<float>(normal.y()), static_cast<float>(normal.z()), static_cast<float>(c.r),
           static_cast<float>(c.g), static_cast<float>(c.b)});
    }
    std::array<Eigen::Vector3d, 8> corners;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d unit((k & 1) ? 0.5 : -0.5, (k & 2) ? 0.5 : -0.5, (k & 4) ? 0.5 : -0.5);
      corners[static_cast<size_t>(k)] = t.center + t.rotation * unit.cwiseProduct(t.size);
    }
    mesh.corners.push_back(corners);
    mesh.centers.push_back(t.center);
  }
  return mesh;
}

}  // namespace sg
