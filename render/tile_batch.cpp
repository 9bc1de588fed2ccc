#include "render/tile_batch.h"

#include <glad/gl.h>

#include <algorithm>
#include <stdexcept>

namespace sg {

namespace {

bool same_tiles(const std::vector<TerrainBox>& a, const std::vector<TerrainBox>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const TerrainBox& x, const TerrainBox& y) {
                      return x.center == y.center && x.rotation == y.rotation && x.size == y.size;
                    });
}

}  // namespace

TileBatch::TileBatch() {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vertex_buffer_);
  glGenBuffers(1, &index_buffer_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_);
  const GLsizei stride = TileMesh::kFloatsPerVertex * sizeof(float);
  for (GLuint a = 0; a < 3; ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(3 * a * sizeof(float)));
  }
  glBindVertexArray(0);
}

TileBatch::~TileBatch() {
  glDeleteVertexArrays(1, &vao_);
  glDeleteBuffers(1, &vertex_buffer_);
  glDeleteBuffers(1, &index_buffer_);
}

void TileBatch::set_tiles(const std::vector<TerrainBox>& tiles) {
  if (same_tiles(tiles, uploaded_)) return;
  uploaded_ = tiles;
  mesh_ = make_tile_mesh(tiles);
  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh_.vertices.size() * sizeof(float)),
               mesh_.vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

const std::vector<TileBatch::Run>& TileBatch::order(const Eigen::Vector3d& eye,
                                                    const std::vector<char>& group) {
  const size_t n = size();
  runs_.clear();
  if (n == 0) return runs_;
  if (group.size() != n) throw std::invalid_argument("tile batch: one group per tile");
  order_.resize(n);
  for (size_t i = 0; i < n; ++i)
    order_[i] = {(mesh_.centers[i] - eye).squaredNorm(), static_cast<std::uint32_t>(i)};
  std::sort(order_.begin(), order_.end());
  indices_.clear();
  indices_.reserve(n * TileMesh::kIndicesPerTile);
  for (size_t k = 0; k < n; ++k) {
    const std::uint32_t tile = order_[k].second;
    const std::uint32_t first = tile * TileMesh::kVerticesPerTile;
    for (const std::uint32_t i : mesh_.tile_indices) indices_.push_back(first + i);
    if (runs_.empty() || runs_.back().group != group[tile]) runs_.push_back({k, 0, group[tile]});
    ++runs_.back().count;
  }
  glBindVertexArray(vao_);
  // Orphan and refill: the driver need not wait for the previous frame's draw.
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(indices_.size() * sizeof(std::uint32_t)), indices_.data(),
               GL_STREAM_DRAW);
  glBindVertexArray(0);
  return runs_;
}

void TileBatch::draw(const Run& run) const {
  glBindVertexArray(vao_);
  glDrawElements(
      GL_TRIANGLES, static_cast<GLsizei>(run.count * TileMesh::kIndicesPerTile), GL_UNSIGNED_INT,
      reinterpret_cast<const void*>(run.first * TileMesh::kIndicesPerTile * sizeof(std::uint32_t)));
}

}  // namespace sg
