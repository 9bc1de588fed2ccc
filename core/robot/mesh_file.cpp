#include "core/robot/mesh_file.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

namespace sg {

TriangleMesh read_mesh_file(const std::string& path, const Eigen::Vector3d& scale) {
  Assimp::Importer importer;
  // Only triangles are kept: points and lines (SortByPType puts them in meshes of their own)
  // have no surface to collide with. PreTransformVertices bakes the node hierarchy into the
  // vertices, so a multi-part file (DAE, OBJ groups) comes out in one frame.
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_SortByPType | aiProcess_PreTransformVertices);
  if (!scene || !scene->mRootNode) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "unknown reason";
    throw MeshFileError("mesh file '" + path + "' cannot be read: " + why);
  }
  TriangleMesh out;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& mesh = *scene->mMeshes[m];
    const auto first = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      out.vertices.push_back(scale.cwiseProduct(Eigen::Vector3d(p.x, p.y, p.z)));
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      out.triangles.push_back(
          {first + face.mIndices[0], first + face.mIndices[1], first + face.mIndices[2]});
    }
  }
  if (out.triangles.empty()) throw MeshFileError("mesh file '" + path + "' has no triangles");
  out.lower = out.upper = out.vertices.front();
  for (const Eigen::Vector3d& v : out.vertices) {
    if (!v.allFinite()) throw MeshFileError("mesh file '" + path + "' has a non-finite vertex");
    out.lower = out.lower.cwiseMin(v);
    out.upper = out.upper.cwiseMax(v);
  }
  return out;
}

}  // namespace sg
