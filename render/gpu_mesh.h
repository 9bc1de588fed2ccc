// Geometry on the GPU. GpuMesh: a static indexed triangle mesh (mesh_data.h) with positions at
// attribute 0 and normals at 1. StreamedGeometry: positions rewritten every frame (grid lines,
// the trail ribbon). Both need a current context with GL loaded for their whole life.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "render/mesh_data.h"

namespace sg {

class GpuMesh {
 public:
  explicit GpuMesh(const MeshData& mesh);
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  void draw() const;

 private:
  unsigned vao_ = 0, vertex_buffer_ = 0, index_buffer_ = 0;
  int index_count_ = 0;
};

class StreamedGeometry {
 public:
  enum class Primitive { Lines, TriangleStrip };

  StreamedGeometry();
  ~StreamedGeometry();
  StreamedGeometry(const StreamedGeometry&) = delete;
  StreamedGeometry& operator=(const StreamedGeometry&) = delete;

  // Uploads the points (positions only, attribute 0) and draws them.
  void draw(const std::vector<Eigen::Vector3d>& points, Primitive primitive);

 private:
  unsigned vao_ = 0, buffer_ = 0;
  std::vector<float> staging_;
};

}  // namespace sg
