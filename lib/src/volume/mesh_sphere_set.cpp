#include "hriprox/volume/mesh_sphere_set.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "hriprox/error.hpp"
#include "hriprox/volume/sphere_covering.hpp"
#include "hriprox/volume/triangle_distance.hpp"

namespace hriprox::volumes {

double sphereSetExcess(const std::vector<Sphere>& spheres, const TriangleMesh& mesh) {
  double excess = 0.0;
  for (const Sphere& s : spheres) {
    const double d = closestPointMesh(s.center, mesh).closest.distance;
    const double depth = insideMesh(s.center, mesh) ? d : -d;
    excess = std::max(excess, s.radius - depth);
  }
  return excess;
}

MeshSphereSet fitSpheresToMesh(const TriangleMesh& mesh, int k) {
  validate(mesh, "<mesh>");
  if (k < 1) throw InputError("", 0, "k", "at least one sphere, got " + std::to_string(k));
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : mesh.vertices) mean += v;
  mean /= static_cast<double>(mesh.vertices.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& v : mesh.vertices) cov += (v - mean) * (v - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  MeshSphereSet best;
  best.excess = INFINITY;
  for (int axis = 2; axis >= 0; --axis) {  // longest axis first
    MeshSphereSet s;
    s.spheres = coverMeshWithSpheres(mesh, mean, eig.eigenvectors().col(axis), k);
    std::erase_if(s.spheres, [](const Sphere& x) { return !(x.radius > 0.0); });  // empty slabs
    s.excess = sphereSetExcess(s.spheres, mesh);
    if (s.excess < best.excess) best = std::move(s);
    if (k == 1) break;  // one sphere: the minimal enclosing sphere whatever the axis
  }
  return best;
}

std::vector<MeshSphereSet> splitSpheresOverMeshes(const std::vector<const TriangleMesh*>& meshes, int total) {
  if (total < static_cast<int>(meshes.size()))
    throw InputError("", 0, "spheres",
                     "at least one sphere per link (" + std::to_string(meshes.size()) + "), got " + std::to_string(total));
  std::vector<MeshSphereSet> sets;
  std::vector<int> counts(meshes.size(), 1);
  for (const TriangleMesh* m : meshes) sets.push_back(fitSpheresToMesh(*m, 1));
  for (int given = static_cast<int>(meshes.size()); given < total; ++given) {
    std::size_t worst = 0;
    for (std::size_t i = 1; i < sets.size(); ++i)
      if (sets[i].excess > sets[worst].excess) worst = i;
    ++counts[worst];
    MeshSphereSet next = fitSpheresToMesh(*meshes[worst], counts[worst]);
    // The slab heuristic is not monotone in k: keep the better set (fewer spheres are padded
    // by repeating one, so the count stays what was handed out).
    if (next.excess > sets[worst].excess) next = sets[worst];
    while (next.spheres.size() < static_cast<std::size_t>(counts[worst])) next.spheres.push_back(next.spheres.back());
    sets[worst] = std::move(next);
  }
  return sets;
}

}  // namespace hriprox::volumes
