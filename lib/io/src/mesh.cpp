#include "hriprox/io/mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <map>
#include <tuple>

#include "hriprox/error.hpp"

namespace hriprox::io {

volume::TriangleMesh readMesh(const std::string& path, const MeshReadOptions& options) {
  if (!std::isfinite(options.scale) || options.scale <= 0.0)
    throw InputError(path, 0, "scale", "a finite scale > 0");
  Assimp::Importer importer;
  // Points and lines are dropped; no step that reorders or flips triangles.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (scene == nullptr)
    throw InputError(path, 0, "", std::string("a mesh file assimp can read (") + importer.GetErrorString() + ")");

  volume::TriangleMesh mesh;
  std::map<std::tuple<double, double, double>, int> index;  // weld by exact position
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    if (!(am->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    std::vector<int> remap(am->mNumVertices);
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      const Eigen::Vector3d q = options.scale * Eigen::Vector3d(p.x, p.y, p.z);
      if (!q.allFinite()) throw InputError(path, 0, "vertex " + std::to_string(v), "finite coordinates");
      const auto [it, inserted] = index.try_emplace({q.x(), q.y(), q.z()}, static_cast<int>(mesh.vertices.size()));
      if (inserted) mesh.vertices.push_back(q);
      remap[v] = it->second;
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.triangles.push_back({remap[face.mIndices[0]], remap[face.mIndices[1]], remap[face.mIndices[2]]});
    }
  }
  if (mesh.triangles.empty()) throw InputError(path, 0, "", "a mesh with at least one triangle");
  return mesh;
}

}  // namespace hriprox::io
