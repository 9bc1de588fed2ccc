#include "render/mesh_data.h"

#include <Eigen/Geometry>
#include <cmath>

namespace sg {

namespace {

std::uint32_t add_vertex(MeshData& mesh, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  const std::uint32_t index = static_cast<std::uint32_t>(mesh.vertex_count());
  for (double v : {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()})
    mesh.vertices.push_back(static_cast<float>(v));
  return index;
}

void add_triangle(MeshData& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// A planar quad p0 p1 p2 p3, counter-clockwise seen from the side `normal` points to.
void add_quad(MeshData& mesh, const Eigen::Vector3d (&p)[4], const Eigen::Vector3d& normal) {
  std::uint32_t i[4];
  for (int k = 0; k < 4; ++k) i[k] = add_vertex(mesh, p[k], normal);
  add_triangle(mesh, i[0], i[1], i[2]);
  add_triangle(mesh, i[0], i[2], i[3]);
}

}  // namespace

MeshData make_unit_box() {
  MeshData mesh;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d n = sign * Eigen::Vector3d::Unit(axis);
      // u x v = n: the cyclic successors of the axis, swapped on the negative side.
      Eigen::Vector3d u = 0.5 * Eigen::Vector3d::Unit((axis + 1) % 3);
      Eigen::Vector3d v = 0.5 * Eigen::Vector3d::Unit((axis + 2) % 3);
      if (sign < 0) std::swap(u, v);
      const Eigen::Vector3d c = 0.5 * n;
      const Eigen::Vector3d corners[4] = {c - u - v, c + u - v, c + u + v, c - u + v};
      add_quad(mesh, corners, n);
    }
  }
  return mesh;
}

MeshData make_unit_sphere(int slices, int stacks) {
  MeshData mesh;
  for (int i = 0; i <= stacks; ++i) {
    const double theta = M_PI * i / stacks;  // from the +z pole
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2 * M_PI * j / slices;
      const Eigen::Vector3d p(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      add_vertex(mesh, p, p);
    }
  }
  const int row = slices + 1;
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = i * row + j, b = (i + 1) * row + j;
      // Going down (i + 1) then east (j + 1) is counter-clockwise seen from outside.
      if (i > 0) add_triangle(mesh, a, b, a + 1);
      if (i + 1 < stacks) add_triangle(mesh, a + 1, b, b + 1);
    }
  }
  return mesh;
}

MeshData make_unit_cylinder(int slices) {
  MeshData mesh;
  // The side: a ring of vertices at each end with radial normals.
  for (int j = 0; j <= slices; ++j) {
    const double phi = 2 * M_PI * j / slices;
    const Eigen::Vector3d radial(std::cos(phi), std::sin(phi), 0);
    add_vertex(mesh, radial + Eigen::Vector3d(0, 0, -0.5), radial);
    add_vertex(mesh, radial + Eigen::Vector3d(0, 0, 0.5), radial);
  }
  for (int j = 0; j < slices; ++j) {
    const std::uint32_t bottom = 2 * j, top = 2 * j + 1, next_bottom = 2 * j + 2,
                        next_top = 2 * j + 3;
    add_triangle(mesh, bottom, next_bottom, next_top);
    add_triangle(mesh, bottom, next_top, top);
  }
  // The caps: a fan around a centre vertex, facing out along +z and -z.
  for (double side : {1.0, -1.0}) {
    const Eigen::Vector3d n(0, 0, side);
    const std::uint32_t centre = add_vertex(mesh, 0.5 * n, n);
    const std::uint32_t first = static_cast<std::uint32_t>(mesh.vertex_count());
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2 * M_PI * j / slices;
      add_vertex(mesh, Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.5 * side), n);
    }
    for (int j = 0; j < slices; ++j) {
      if (side > 0)
        add_triangle(mesh, centre, first + j, first + j + 1);
      else
        add_triangle(mesh, centre, first + j + 1, first + j);
    }
  }
  return mesh;
}

MeshData make_unit_cone(int slices) {
  MeshData mesh;
  // The side: per slice a base vertex and an apex vertex, both with the side's normal at that
  // angle (slope 1: radius 1 over height 1), so the side shades smoothly around.
  for (int j = 0; j <= slices; ++j) {
    const double phi = 2 * M_PI * j / slices;
    const Eigen::Vector3d radial(std::cos(phi), std::sin(phi), 0);
    const Eigen::Vector3d n = (radial + Eigen::Vector3d::UnitZ()).normalized();
    add_vertex(mesh, radial + Eigen::Vector3d(0, 0, -0.5), n);
    add_vertex(mesh, Eigen::Vector3d(0, 0, 0.5), n);
  }
  for (int j = 0; j < slices; ++j) add_triangle(mesh, 2 * j, 2 * j + 2, 2 * j + 1);
  // The base: a fan facing -z.
  const Eigen::Vector3d down(0, 0, -1);
  const std::uint32_t centre = add_vertex(mesh, 0.5 * down, down);
  const std::uint32_t first = static_cast<std::uint32_t>(mesh.vertex_count());
  for (int j = 0; j <= slices; ++j) {
    const double phi = 2 * M_PI * j / slices;
    add_vertex(mesh, Eigen::Vector3d(std::cos(phi), std::sin(phi), -0.5), down);
  }
  for (int j = 0; j < slices; ++j) add_triangle(mesh, centre, first + j + 1, first + j);
  return mesh;
}

MeshData make_unit_quad() {
  MeshData mesh;
  const Eigen::Vector3d corners[4] = {
      {-0.5, -0.5, 0}, {0.5, -0.5, 0}, {0.5, 0.5, 0}, {-0.5, 0.5, 0}};
  add_quad(mesh, corners, Eigen::Vector3d::UnitZ());
  return mesh;
}

MeshData make_two_sided_mesh(const TriangleMesh& mesh) {
  MeshData out;
  out.vertices.reserve(mesh.triangles.size() * 6 * MeshData::kFloatsPerVertex);
  out.indices.reserve(mesh.triangles.size() * 6);
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d& b = mesh.vertices[t[1]];
    const Eigen::Vector3d& c = mesh.vertices[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (!(n.norm() > 0)) continue;  // degenerate: nothing to draw
    for (const double side : {1.0, -1.0}) {
      const Eigen::Vector3d normal = side * n.normalized();
      const auto first = static_cast<std::uint32_t>(out.vertex_count());
      for (const Eigen::Vector3d* p : {&a, &b, &c}) {
        for (int k = 0; k < 3; ++k) out.vertices.push_back(static_cast<float>((*p)[k]));
        for (int k = 0; k < 3; ++k) out.vertices.push_back(static_cast<float>(normal[k]));
      }
      if (side > 0) {
        out.indices.insert(out.indices.end(), {first, first + 1, first + 2});
      } else {
        out.indices.insert(out.indices.end(), {first, first + 2, first + 1});
      }
    }
  }
  return out;
}

}  // namespace sg
