// Two capsules per link: the union volume of capsules against closed forms, and the
// two-capsule fit's containment of the whole mesh (surface samples and interior points, checked
// by distance to the segments, not by the fit's own construction) on an L-shaped solid and on
// the PA-10's link meshes.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "hriprox/error.hpp"
#include "hriprox/io/mesh.hpp"
#include "hriprox/io/model_file.hpp"
#include "hriprox/volume/capsule_fit.hpp"
#include "hriprox/volume/capsule_union_volume.hpp"
#include "hriprox/volume/pa10_links.hpp"
#include "hriprox/volume/triangle_distance.hpp"
#include "hriprox/volume/two_capsule_fit.hpp"
#include "support/data_files.hpp"
#include "volume/mesh_builders.hpp"

namespace hriprox::volume {
namespace {

constexpr double kPi = std::numbers::pi;
using testing::append;
using testing::box;

bool inUnion(const Eigen::Vector3d& p, const TwoCapsuleFit& f) {
  const std::span<const Eigen::Vector3d> one(&p, 1);
  return farthestFromSegment(one, f.first) <= f.first.radius + 1e-12 ||
         farthestFromSegment(one, f.second) <= f.second.radius + 1e-12;
}

TEST(CapsuleUnionVolume, ClosedForms) {
  const Capsule tilted{{0.1, -0.2, 0.3}, {0.5, 0.1, 0.1}, 0.07};
  EXPECT_NEAR(capsuleUnionVolume(std::array{tilted}), volumeOf(tilted), 1e-4 * volumeOf(tilted));
  // Apart: the sum. The same capsule twice: once.
  const Capsule apart{{2, 2, 2}, {2, 2.3, 2}, 0.05};
  EXPECT_NEAR(capsuleUnionVolume(std::array{tilted, apart}), volumeOf(tilted) + volumeOf(apart), 2e-3 * volumeOf(tilted));  // coarse: the grid spans both
  EXPECT_NEAR(capsuleUnionVolume(std::array{tilted, tilted}), volumeOf(tilted), 1e-4 * volumeOf(tilted));
  // Collinear and sharing an end ball: one capsule of the joint length.
  const Capsule first{{0, 0, 0}, {0.2, 0.1, 0.05}, 0.06}, second{first.b, {0.5, 0.25, 0.125}, 0.06};
  const Capsule joint{first.a, second.b, 0.06};
  EXPECT_NEAR(capsuleUnionVolume(std::array{first, second}), volumeOf(joint), 1e-4 * volumeOf(joint));
  // Vertical and horizontal axes (the chord's special cases) and a ball.
  const Capsule vertical{{0, 0, 0}, {0, 0, 0.4}, 0.1}, horizontal{{0, 0, 0}, {0.4, 0, 0}, 0.1};
  EXPECT_NEAR(capsuleUnionVolume(std::array{vertical}), volumeOf(vertical), 1e-4 * volumeOf(vertical));
  EXPECT_NEAR(capsuleUnionVolume(std::array{horizontal}), volumeOf(horizontal), 3e-4 * volumeOf(horizontal));
  const Capsule ball{{1, 1, 1}, {1, 1, 1}, 0.2};
  EXPECT_NEAR(capsuleUnionVolume(std::array{ball}), 4.0 / 3.0 * kPi * 0.008, 1e-4 * 4.0 / 3.0 * kPi * 0.008);
  // Crossing at right angles through both centres: less than the sum, more than either.
  const Capsule x{{-0.3, 0, 0}, {0.3, 0, 0}, 0.05}, y{{0, -0.3, 0}, {0, 0.3, 0}, 0.05};
  const double cross = capsuleUnionVolume(std::array{x, y});
  EXPECT_LT(cross, 2 * volumeOf(x));
  EXPECT_GT(cross, volumeOf(x));
  EXPECT_TRUE(capsuleUnionVolume(std::span<const Capsule>{}) == 0.0);
  EXPECT_THROW(capsuleUnionVolume(std::array{tilted}, 0), InputError);
  EXPECT_THROW(capsuleUnionVolume(std::array{Capsule{{NAN, 0, 0}, {0, 0, 0}, 0.1}}), InputError);
}

TEST(TwoCapsuleFit, CutKeepsVerticesAndEdgeCrossingsOnBothSides) {
  const TriangleMesh cube = box({0, 0, 0}, {1, 1, 1});
  const MeshCut c = cutMesh(cube, Eigen::Vector3d::UnitX(), 0.5);
  // 4 vertices each side; every crossing (the 4 edges along x, each used by two triangles,
  // and the face diagonals that cross) lies on x = 0.5 and is on both sides.
  std::size_t crossings = 0;
  for (const Eigen::Vector3d& p : c.below) {
    EXPECT_LE(p.x(), 0.5 + 1e-15);
    crossings += std::fabs(p.x() - 0.5) < 1e-15;
  }
  EXPECT_EQ(c.below.size() - crossings, 4u);
  EXPECT_EQ(c.above.size(), c.below.size());
  EXPECT_GE(crossings, 4u);
}

// Points on every triangle (a barycentric grid) and random points inside the solid must lie
// in one of the two capsules.
void expectHoldsMesh(const TriangleMesh& mesh, const TwoCapsuleFit& f, int interior_samples) {
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    constexpr int n = 6;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const Eigen::Vector3d p = a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n);
        ASSERT_TRUE(inUnion(p, f)) << p.transpose();
      }
  }
  Eigen::Vector3d lo = mesh.vertices[0], hi = lo;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int inside = 0;
  for (int k = 0; k < 40 * interior_samples && inside < interior_samples; ++k) {
    const Eigen::Vector3d p = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    if (!insideMesh(p, mesh)) continue;
    ++inside;
    ASSERT_TRUE(inUnion(p, f)) << p.transpose();
  }
  EXPECT_EQ(inside, interior_samples);
}

TEST(TwoCapsuleFit, LShapedSolidIsHeldByTwoCapsulesAtAFractionOfOne) {
  // Two bars at right angles (0.6 × 0.1 × 0.1 m each), overlapping at the corner.
  TriangleMesh l = box({0, 0, 0}, {0.6, 0.1, 0.1});
  append(l, box({0, 0, 0}, {0.1, 0.6, 0.1}));
  const Capsule one = fitMinimumCapsule(std::span<const Eigen::Vector3d>(l.vertices));
  const TwoCapsuleFit two = fitTwoCapsules(l, one.b - one.a);
  std::printf("L: one capsule %.1f cm3, two %.1f cm3\n", volumeOf(one) * 1e6, two.union_volume * 1e6);
  EXPECT_LT(two.union_volume, 0.5 * volumeOf(one));
  expectHoldsMesh(l, two, 200);
  EXPECT_THROW(fitTwoCapsules(l, Eigen::Vector3d(NAN, 0, 0)), InputError);
  TwoCapsuleFitOptions bad;
  bad.splits = 0;
  EXPECT_THROW(fitTwoCapsules(l, Eigen::Vector3d::Zero(), bad), InputError);
}

TEST(TwoCapsuleFit, Pa10LinksAreHeldAndNoCapsuleGrows) {
  HRIPROX_DATA_OR_SKIP(meshes, "pa10-derived/choreonoid_stl");
  for (const Pa10Link& link : kPa10Links) {
    if (link.bone != "S2" && link.bone != "W1") continue;  // two links: the suite stays fast
    SCOPED_TRACE(std::string(link.table_name));
    const TriangleMesh mesh = io::readMesh(meshes + "/" + std::string(link.mesh));
    const Capsule one = fitMinimumCapsule(std::span<const Eigen::Vector3d>(mesh.vertices));
    const TwoCapsuleFit two = fitTwoCapsules(mesh, one.b - one.a);
    std::printf("%s: one %.0f cm3, two %.0f cm3\n", std::string(link.table_name).c_str(), volumeOf(one) * 1e6,
                two.union_volume * 1e6);
    EXPECT_LT(two.union_volume, 0.8 * volumeOf(one));
    expectHoldsMesh(mesh, two, 100);
  }
}

// The shipped models/robots/pa10_two_capsules.yaml (`hriprox fit --capsules-per-link 2`): each
// link's capsules (bones NAME and NAME_2) hold its mesh, surface and solid.
TEST(TwoCapsuleFit, ShippedTwoCapsuleModelHoldsEveryLinkMesh) {
  HRIPROX_DATA_OR_SKIP(meshes, "pa10-derived/choreonoid_stl");
  const Skeleton robot = io::loadSkeleton(std::string(HRIPROX_SOURCE_DIR) + "/models/robots/pa10_two_capsules.yaml");
  EXPECT_EQ(robot.bones().size(), 14u);  // Base and W2 one capsule each, the others two: 18 × 14 = 252 pairs
  for (const Pa10Link& link : kPa10Links) {
    SCOPED_TRACE(std::string(link.table_name));
    std::vector<Capsule> caps;
    for (const Bone& b : robot.bones())
      if (b.name == link.bone || b.name == std::string(link.bone) + "_2") caps.push_back({b.start, b.end, b.surface_radius});
    ASSERT_GE(caps.size(), 1u);
    ASSERT_LE(caps.size(), 2u);
    TwoCapsuleFit f;
    f.first = caps.front();
    f.second = caps.back();
    expectHoldsMesh(io::readMesh(meshes + "/" + std::string(link.mesh)), f, 100);
  }
}

}  // namespace
}  // namespace hriprox::volume
