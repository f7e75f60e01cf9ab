#include "hriprox/io/bone_meshes.hpp"

#include <filesystem>

#include "hriprox/error.hpp"
#include "hriprox/io/mesh.hpp"

namespace hriprox::io {

std::string boneMeshPath(const Bone& bone, const std::string& model_path, const std::string& mesh_dir) {
  if (bone.mesh.empty()) return {};
  const std::filesystem::path mesh(bone.mesh);
  if (mesh.is_absolute()) return mesh.string();
  const std::filesystem::path beside = std::filesystem::path(model_path).parent_path() / mesh;
  if (mesh_dir.empty() || std::filesystem::exists(beside)) return beside.string();
  return (std::filesystem::path(mesh_dir) / mesh).string();
}

std::vector<std::shared_ptr<const volume::TriangleMesh>> loadBoneMeshes(const Skeleton& skeleton,
                                                                         const std::string& model_path,
                                                                         const std::string& mesh_dir) {
  std::vector<std::shared_ptr<const volume::TriangleMesh>> out;
  for (const Bone& bone : skeleton.bones()) {
    const std::string path = boneMeshPath(bone, model_path, mesh_dir);
    if (path.empty()) {
      out.emplace_back();
      continue;
    }
    try {
      out.push_back(std::make_shared<const volume::TriangleMesh>(readMesh(path)));
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) + " (mesh of bone '" + bone.name + "' in " + model_path +
                       (mesh_dir.empty() ? "; --meshes DIR says where the meshes are)" : ", looked for in --meshes " + mesh_dir + ")"));
    }
  }
  return out;
}

}  // namespace hriprox::io
