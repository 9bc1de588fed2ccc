// Triangle meshes of the unit shapes the robot and terrain are drawn with, as plain arrays
// (no GL): scaled per draw to a collision shape's size. Triangles wind counter-clockwise seen
// from outside, so back faces can be culled; every vertex carries its outward normal.
#pragma once

#include <cstdint>
#include <vector>

#include "core/robot/mesh_file.h"

namespace sg {

struct MeshData {
  std::vector<float> vertices;         // x y z nx ny nz per vertex
  std::vector<std::uint32_t> indices;  // three per triangle

  static constexpr int kFloatsPerVertex = 6;
  int vertex_count() const { return static_cast<int>(vertices.size()) / kFloatsPerVertex; }
};

// Cube of side 1 centred at the origin, flat-shaded (4 vertices per face).
MeshData make_unit_box();
// Sphere of radius 1 centred at the origin; slices around z, stacks pole to pole.
MeshData make_unit_sphere(int slices = 24, int stacks = 12);
// Cylinder of radius 1 and length 1 along z, centred at the origin, with flat caps.
MeshData make_unit_cylinder(int slices = 24);
// Cone of base radius 1 and height 1 along z: base at z = -0.5 (capped), apex at z = +0.5 (an
// arrow's head, Scene::forces).
MeshData make_unit_cone(int slices = 24);
// A mesh file's triangles as they are (a robot's <mesh> collision shape), flat-shaded and
// two-sided: each triangle twice, once per winding with its normal, because mesh files do not
// all wind their triangles alike (and some are not closed), so culling must not lose faces.
MeshData make_two_sided_mesh(const TriangleMesh& mesh);
// Square of side 1 in the z = 0 plane centred at the origin, facing +z.
MeshData make_unit_quad();

}  // namespace sg
