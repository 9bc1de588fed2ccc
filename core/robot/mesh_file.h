// Triangle meshes read from files (STL binary and ASCII, OBJ, DAE and whatever else assimp
// reads): a URDF's <mesh> collision shapes here, its visual meshes in the renderer.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace sg {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;  // in the mesh's frame, scale applied
  std::vector<std::array<std::uint32_t, 3>> triangles;
  Eigen::Vector3d lower = Eigen::Vector3d::Zero();  // bounding box of the vertices
  Eigen::Vector3d upper = Eigen::Vector3d::Zero();
};

// A mesh file that cannot be used; what() is the reason without the file:line.
class MeshFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads every mesh of the file, node transforms applied, scaled per axis by `scale` (URDF's
// <mesh scale>). Throws MeshFileError when the file cannot be read, has no triangles, or a
// coordinate is not finite.
TriangleMesh read_mesh_file(const std::string& path,
                            const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace sg
