// Sphere sets fitted to link meshes: the union holds every triangle (dense samples on every
// face, not only the vertices), the stated excess bounds how far the union reaches beyond the
// solid (checked against the exact distance to a box), the split hands out exactly the total,
// and Bullet on spheres fitted to the PA-10 meshes is conservative against the real surface
// (fcl_mesh) within that excess.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "hriprox/backends.hpp"
#include "hriprox/bullet/bullet_backend.hpp"
#include "hriprox/bullet/sphere_covering.hpp"
#include "hriprox/bullet/sphere_set_model.hpp"
#include "hriprox/error.hpp"
#include "hriprox/io/bone_meshes.hpp"
#include "hriprox/io/mesh.hpp"
#include "hriprox/io/model_file.hpp"
#include "hriprox/volume/mesh_sphere_set.hpp"
#include "hriprox/volume/pa10_links.hpp"
#include "hriprox/volume/triangle_distance.hpp"
#include "volume/mesh_builders.hpp"

namespace hriprox::volumes {
namespace {

using Eigen::Vector3d;

const std::string kStl = std::string(HRIPROX_SHARED_DATA) + "/pa10-derived/choreonoid_stl/";
const std::string kModels = std::string(HRIPROX_SOURCE_DIR) + "/models/";

// Largest distance by which a point sampled on a triangle lies outside every sphere (<= 0: held).
double worstOutside(const TriangleMesh& mesh, const std::vector<Sphere>& spheres, int n) {
  double worst = -INFINITY;
  for (const auto& t : mesh.triangles) {
    const Vector3d a = mesh.vertices[static_cast<std::size_t>(t[0])], b = mesh.vertices[static_cast<std::size_t>(t[1])],
                   c = mesh.vertices[static_cast<std::size_t>(t[2])];
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const Vector3d p = a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n);
        double best = INFINITY;
        for (const Sphere& s : spheres) best = std::min(best, (p - s.center).norm() - s.radius);
        worst = std::max(worst, best);
      }
  }
  return worst;
}

TEST(MeshSphereSet, HoldsEveryTriangleAndBoundsTheExcess) {
  const TriangleMesh box = testing::box({-0.1, -0.05, 0.0}, {0.1, 0.05, 0.4});
  for (int k : {1, 2, 3, 5, 8}) {
    SCOPED_TRACE(k);
    const MeshSphereSet set = fitSpheresToMesh(box, k);
    EXPECT_LE(set.spheres.size(), static_cast<std::size_t>(k));
    EXPECT_LE(worstOutside(box, set.spheres, 12), 1e-12);
    // The excess bound against the true distance of sphere points to the box.
    std::mt19937 rng(k);
    std::normal_distribution<double> n;
    double reach = 0.0;
    for (const Sphere& s : set.spheres)
      for (int i = 0; i < 2000; ++i) {
        const Vector3d p = s.center + Vector3d(n(rng), n(rng), n(rng)).normalized() * s.radius;
        const Vector3d q = p.cwiseMax(Vector3d(-0.1, -0.05, 0.0)).cwiseMin(Vector3d(0.1, 0.05, 0.4));
        reach = std::max(reach, (p - q).norm());
      }
    EXPECT_LE(reach, set.excess + 1e-12);
    EXPECT_GT(reach, 0.5 * set.excess);  // and it is not loose by much
  }
  // More spheres, less excess on a long box.
  EXPECT_LT(fitSpheresToMesh(box, 6).excess, fitSpheresToMesh(box, 2).excess);
  EXPECT_THROW(fitSpheresToMesh(box, 0), InputError);
}

TEST(MeshSphereSet, SplitHandsOutTheTotalToTheWorstLink) {
  const TriangleMesh longer = testing::box({0, 0, 0}, {0.1, 0.1, 0.6});
  const TriangleMesh ball = testing::icosphere(2, 0.05);
  const std::vector<const TriangleMesh*> meshes{&longer, &ball};
  const std::vector<MeshSphereSet> sets = splitSpheresOverMeshes(meshes, 7);
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].spheres.size() + sets[1].spheres.size(), 7u);
  EXPECT_GT(sets[0].spheres.size(), sets[1].spheres.size());  // the long box needs more
  EXPECT_THROW(splitSpheresOverMeshes(meshes, 1), InputError);
}

// Bullet on spheres fitted to the PA-10 meshes (a sphere-set model with link_spheres) against
// fcl_mesh on the meshes: never farther, and nearer by at most the robot sets' excess plus the
// human capsule's covering excess.
TEST(MeshSphereSet, BulletOnFittedSpheresIsConservativeAgainstTheSurface) {
  const std::string pa10 = kModels + "robots/pa10.yaml";
  const Skeleton robot = io::loadSkeleton(pa10);
  const auto meshes = io::loadBoneMeshes(robot, pa10, kStl);
  std::vector<const TriangleMesh*> ptrs;
  for (const auto& m : meshes) ptrs.push_back(m.get());
  const std::vector<MeshSphereSet> sets = splitSpheresOverMeshes(ptrs, 16);
  SphereSetModel model;
  model.name = "fitted";
  SphereSetModel::Group robot_group{"robot", {}}, human_group{"human", {{"left_forearm", 4}}};
  double robot_excess = 0.0;
  std::vector<std::string> links;
  for (std::size_t l = 0; l < robot.bones().size(); ++l) {
    links.push_back(robot.bones()[l].name);
    robot_group.links.emplace_back(links.back(), static_cast<int>(sets[l].spheres.size()));
    model.link_spheres.emplace_back(links.back(), sets[l].spheres);
    robot_excess = std::max(robot_excess, sets[l].excess);
    EXPECT_LE(worstOutside(*meshes[l], sets[l].spheres, 3), 1e-9) << links.back();
  }
  model.groups = {human_group, robot_group};
  BulletOptions options;
  options.model = model;
  auto spheres = std::make_unique<BulletBackend>(options);
  auto truth = makeBackend("fcl_mesh");
  const std::vector<std::string> bone{"left_forearm"};
  ActorId r[2], h[2];
  ProximityBackend* backends[2] = {spheres.get(), truth.get()};
  for (int k = 0; k < 2; ++k) {
    r[k] = backends[k]->addActor("robot", links);
    h[k] = backends[k]->addActor("human", bone);
    for (std::uint32_t l = 0; l < links.size(); ++l) backends[k]->setLinkMesh(r[k], l, meshes[l]);
  }
  EXPECT_EQ(spheres->sphereCount(r[0]), 16u);
  std::mt19937 rng(9);
  std::normal_distribution<double> n;
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Eigen::Isometry3d> poses;
    std::vector<Capsule> caps;
    for (std::size_t l = 0; l < links.size(); ++l) {
      Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
      p.linear() = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
      p.translation() = Vector3d(n(rng), n(rng), n(rng)) * 0.5;
      poses.push_back(p);
      caps.push_back(Capsule{p.translation(), p.translation(), 0.3});
    }
    const Vector3d c = Vector3d(n(rng), n(rng), n(rng)) * 0.6;
    const Capsule arm{c, c + Vector3d(n(rng), n(rng), n(rng)).normalized() * 0.27, 0.055};
    DistanceResult rs, rt;
    for (int k = 0; k < 2; ++k) {
      backends[k]->updateActor(r[k], caps, {}, poses);
      backends[k]->updateActor(h[k], std::span(&arm, 1));
    }
    spheres->distance(r[0], h[0], {}, rs);
    truth->distance(r[1], h[1], {}, rt);
    if (!(rt.minimum.distance > 0.0)) continue;
    ++compared;
    EXPECT_LE(rs.minimum.distance, rt.minimum.distance + 1e-9);
    EXPECT_GE(rs.minimum.distance, rt.minimum.distance - robot_excess - coveringExcess(0.27, 0.055, 4) - 1e-9);
  }
  EXPECT_GT(compared, 20);
}

}  // namespace
}  // namespace hriprox::volumes
