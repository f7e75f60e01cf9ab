// Volumes and fitted bounding volumes against closed forms and brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "hriprox/error.hpp"
#include "hriprox/volume/capsule_fit.hpp"
#include "hriprox/volume/enclosing_sphere.hpp"
#include "hriprox/volume/sphere_covering.hpp"
#include "hriprox/volume/sphere_union_volume.hpp"
#include "hriprox/volume/triangle_mesh.hpp"
#include "hriprox/volume/union_volume.hpp"
#include "volume/mesh_builders.hpp"

namespace hriprox {
namespace {

using Eigen::Vector3d;
using testing::box;
using testing::icosphere;
using testing::prism;
constexpr double kPi = std::numbers::pi;

TEST(MeshVolume, UnitCube) {
  const auto m = box(Vector3d::Zero(), Vector3d::Ones());
  EXPECT_EQ(volume::badEdgeCount(m), 0u);
  EXPECT_NEAR(volume::signedVolume(m), 1.0, 1e-15);
  const auto u = volume::unionVolume(m);
  EXPECT_NEAR(u.volume, 1.0, 1e-15);
  EXPECT_EQ(u.overlap, 0.0);
  EXPECT_EQ(u.unbalanced_columns, 0u);
  // Far from the origin the tetrahedra are large and cancel: still exact to rounding.
  const auto far = box(Vector3d(1000, -2000, 500), Vector3d(1001, -1999, 501));
  EXPECT_NEAR(volume::signedVolume(far), 1.0, 1e-6);
}

TEST(MeshVolume, PrismIsTheClosedFormOfATessellatedCylinder) {
  for (int n : {3, 12, 64}) {
    const double r = 0.07, h = 0.3;
    const auto m = prism(n, r, h);
    EXPECT_EQ(volume::badEdgeCount(m), 0u);
    const double exact = 0.5 * n * r * r * std::sin(2.0 * kPi / n) * h;
    EXPECT_NEAR(volume::signedVolume(m), exact, 1e-15) << n;
    const auto u = volume::unionVolume(m);
    EXPECT_NEAR(u.volume, exact, 1e-15) << n;
    EXPECT_EQ(u.unbalanced_columns, 0u);
  }
}

TEST(MeshVolume, TessellatedSphereApproachesTheBall) {
  const double r = 0.1;
  double previous_gap = 1.0;
  for (int levels = 1; levels <= 4; ++levels) {
    const auto m = icosphere(levels, r);
    EXPECT_EQ(volume::badEdgeCount(m), 0u);
    const double v = volume::signedVolume(m);
    const double ball = 4.0 / 3.0 * kPi * r * r * r;
    const double gap = (ball - v) / ball;
    EXPECT_GT(gap, 0.0);              // inscribed polyhedron
    EXPECT_LT(gap, previous_gap / 3);  // second order: about 4× smaller per level
    previous_gap = gap;
    EXPECT_NEAR(volume::unionVolume(m).volume, v, 1e-15);  // one shell: union = sum
  }
  EXPECT_LT(previous_gap, 3e-3);
}

TEST(UnionVolume, TwoOverlappingCubes) {
  volume::TriangleMesh m = box(Vector3d::Zero(), Vector3d::Ones());
  testing::append(m, box(Vector3d(0.5, 0.25, 0.1), Vector3d(1.5, 1.25, 1.1)));
  const double overlap = 0.5 * 0.75 * 0.9;
  const auto u = volume::unionVolume(m);
  EXPECT_NEAR(u.signed_sum, 2.0, 1e-14);
  EXPECT_NEAR(u.volume, 2.0 - overlap, 2e-3);
  EXPECT_LT(u.error_estimate, 1e-2);
  EXPECT_EQ(u.unbalanced_columns, 0u);
}

TEST(UnionVolume, CubeAndItsCopyTurnedByFortyFiveDegrees) {
  // Their intersection is a regular octagonal prism of inradius 1/2: area 2·tan(π/8)... ×8/4.
  volume::TriangleMesh m = box(Vector3d(-0.5, -0.5, 0), Vector3d(0.5, 0.5, 1));
  Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
  turn.rotate(Eigen::AngleAxisd(kPi / 4, Vector3d::UnitZ()));
  testing::append(m, testing::transformed(box(Vector3d(-0.5, -0.5, 0), Vector3d(0.5, 0.5, 1)), turn));
  const double octagon = 8.0 * std::tan(kPi / 8) * 0.25;
  volume::UnionVolumeOptions fine;
  fine.columns = 1024;
  const auto u = volume::unionVolume(m, fine);
  EXPECT_NEAR(u.volume, 2.0 - octagon, 1e-3);
  EXPECT_LE(std::fabs(u.volume - (2.0 - octagon)), 10 * u.error_estimate + 1e-6);
}

TEST(UnionVolume, NestedShellCountsOnce) {
  volume::TriangleMesh m = box(Vector3d::Zero(), Vector3d(2, 2, 2));
  testing::append(m, box(Vector3d(0.5, 0.5, 0.5), Vector3d(1.5, 1.5, 1.5)));
  const auto u = volume::unionVolume(m);
  EXPECT_NEAR(u.signed_sum, 9.0, 1e-13);
  EXPECT_NEAR(u.volume, 8.0, 1e-12);  // the inner cube's shadow is grid-aligned here
}

TEST(UnionVolume, OpenMeshIsReported) {
  auto m = box(Vector3d::Zero(), Vector3d::Ones());
  m.triangles.erase(m.triangles.begin() + 2);  // half of the top face
  EXPECT_GT(volume::badEdgeCount(m), 0u);
  EXPECT_GT(volume::unionVolume(m).unbalanced_columns, 0u);
}

TEST(UnionVolume, BadInputThrows) {
  volume::TriangleMesh empty;
  EXPECT_THROW(volume::unionVolume(empty), InputError);
  auto m = box(Vector3d::Zero(), Vector3d::Ones());
  m.triangles[0][1] = 99;
  EXPECT_THROW(volume::unionVolume(m), InputError);
  m = box(Vector3d::Zero(), Vector3d::Ones());
  m.vertices[0].x() = std::nan("");
  EXPECT_THROW(volume::unionVolume(m), InputError);
}

// Smallest sphere over all support sets of 1–4 points that contains every point.
Sphere bruteForceSphere(const std::vector<Vector3d>& p) {
  Sphere best{Vector3d::Zero(), std::numeric_limits<double>::infinity()};
  const int n = static_cast<int>(p.size());
  auto consider = [&](std::span<const Vector3d> support) {
    const Sphere s = volume::sphereThrough(support);
    if (s.radius >= best.radius) return;
    for (const Vector3d& q : p)
      if ((q - s.center).norm() > s.radius * (1 + 1e-12) + 1e-15) return;
    best = s;
  };
  for (int a = 0; a < n; ++a) {
    consider(std::array<Vector3d, 1>{p[a]});
    for (int b = a + 1; b < n; ++b) {
      consider(std::array<Vector3d, 2>{p[a], p[b]});
      for (int c = b + 1; c < n; ++c) {
        consider(std::array<Vector3d, 3>{p[a], p[b], p[c]});
        for (int d = c + 1; d < n; ++d) consider(std::array<Vector3d, 4>{p[a], p[b], p[c], p[d]});
      }
    }
  }
  return best;
}

TEST(EnclosingSphere, MatchesBruteForceOnRandomSets) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 12;
    std::vector<Vector3d> p;
    for (int i = 0; i < n; ++i) p.emplace_back(u(rng), 0.3 * u(rng), trial % 3 == 0 ? 0.0 : u(rng));
    const Sphere welzl = volume::minimalEnclosingSphere(p);
    const Sphere brute = bruteForceSphere(p);
    ASSERT_NEAR(welzl.radius, brute.radius, 1e-9 * (1 + brute.radius)) << "trial " << trial;
    EXPECT_LT((welzl.center - brute.center).norm(), 1e-6) << "trial " << trial;
    for (const Vector3d& q : p) EXPECT_LE((q - welzl.center).norm(), welzl.radius);
  }
}

TEST(EnclosingSphere, CylinderVerticesClosedForm) {
  // Many cospherical points: the degenerate case of tessellated links.
  const auto m = prism(12, 0.06, 0.2);
  std::vector<Vector3d> v(m.vertices.begin(), m.vertices.end() - 2);
  const Sphere s = volume::minimalEnclosingSphere(v);
  EXPECT_NEAR(s.radius, std::hypot(0.06, 0.1), 1e-12);
  EXPECT_LT((s.center - Vector3d(0, 0, 0.1)).norm(), 1e-12);
  std::mt19937_64 rng(3);
  std::vector<Vector3d> big;
  std::normal_distribution<double> g;
  for (int i = 0; i < 20000; ++i) big.push_back(Vector3d(g(rng), g(rng), g(rng)).normalized() * 0.5);
  const Sphere sb = volume::minimalEnclosingSphere(big);
  EXPECT_LE(sb.radius, 0.5 + 1e-12);
  EXPECT_GT(sb.radius, 0.499);
  EXPECT_THROW(volume::minimalEnclosingSphere(std::vector<Vector3d>{}), InputError);
}

// Independent reference for the on-line fit: brute-force scan of the radius.
double bruteLineCapsuleVolume(const std::vector<Vector3d>& p, const Vector3d& o, const Vector3d& d) {
  double rho_max = 0;
  for (const auto& q : p) rho_max = std::max(rho_max, ((q - o) - (q - o).dot(d) * d).norm());
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= 200000; ++k) {
    const double r = rho_max * (1.0 + 2.0 * k / 200000.0);
    double t0 = 1e300, t1 = -1e300;
    for (const auto& q : p) {
      const double s = (q - o).dot(d), rho = ((q - o) - s * d).norm();
      const double h = std::sqrt(std::max(0.0, r * r - rho * rho));
      t0 = std::min(t0, s + h);
      t1 = std::max(t1, s - h);
    }
    best = std::min(best, kPi * r * r * std::max(0.0, t1 - t0) + 4.0 / 3.0 * kPi * r * r * r);
  }
  return best;
}

TEST(CapsuleFit, OnLineMatchesBruteForceAndContainsEveryPoint) {
  const auto m = prism(12, 0.06, 0.25);
  std::vector<Vector3d> v = m.vertices;
  const Capsule c = volume::fitCapsuleOnLine(v, Vector3d::Zero(), Vector3d::UnitZ());
  EXPECT_LE(volume::farthestFromSegment(v, c), c.radius);
  EXPECT_NEAR(volumeOf(c), bruteLineCapsuleVolume(v, Vector3d::Zero(), Vector3d::UnitZ()), 1e-8 * volumeOf(c));
  // Segment on the line.
  EXPECT_LT(Vector3d(c.a.x(), c.a.y(), 0).norm(), 1e-15);
  EXPECT_LT(Vector3d(c.b.x(), c.b.y(), 0).norm(), 1e-15);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<Vector3d> p;
    for (int i = 0; i < 40; ++i) p.emplace_back(u(rng), u(rng), 3 * u(rng));
    const Vector3d d = Vector3d(u(rng), u(rng), 0.3).normalized();
    const Capsule f = volume::fitCapsuleOnLine(p, Vector3d::Zero(), d);
    EXPECT_LE(volume::farthestFromSegment(p, f), f.radius);
    EXPECT_NEAR(volumeOf(f), bruteLineCapsuleVolume(p, Vector3d::Zero(), d), 1e-6 * volumeOf(f));
  }
}

TEST(CapsuleFit, RecoversAKnownCapsuleAndASphere) {
  // Points on the surface of a capsule (including its extreme points) give it back.
  const Capsule truth{Vector3d(0.1, 0.2, 0.0), Vector3d(0.1, 0.2, 0.4), 0.05};
  std::vector<Vector3d> p;
  for (int k = 0; k < 36; ++k) {
    const double a = 2 * kPi * k / 36;
    for (double z : {0.0, 0.1, 0.4}) p.emplace_back(0.1 + 0.05 * std::cos(a), 0.2 + 0.05 * std::sin(a), z);
  }
  p.emplace_back(0.1, 0.2, -0.05);
  p.emplace_back(0.1, 0.2, 0.45);
  const Capsule c = volume::fitCapsuleOnLine(p, Vector3d(0.1, 0.2, 7.0), Vector3d(0, 0, -2));
  EXPECT_NEAR(c.radius, 0.05, 1e-12);
  EXPECT_NEAR(volumeOf(c), volumeOf(truth), 1e-12);
  // Points on a sphere centred on the line: the best capsule is the sphere itself.
  const auto ball = icosphere(2, 0.3);
  const Capsule s = volume::fitCapsuleOnLine(ball.vertices, Vector3d::Zero(), Vector3d(1, 1, 0));
  EXPECT_NEAR(volumeOf(s), 4.0 / 3.0 * kPi * 0.027, 1e-9);
  // The free fit finds the tilted axis of a tilted cylinder from a wrong start.
  Eigen::Isometry3d tilt = Eigen::Isometry3d::Identity();
  tilt.rotate(Eigen::AngleAxisd(0.3, Vector3d::UnitX()));
  const auto cyl = testing::transformed(prism(16, 0.05, 0.4), tilt);
  const Capsule on_z = volume::fitCapsuleOnLine(cyl.vertices, Vector3d::Zero(), Vector3d::UnitZ());
  const Capsule free = volume::fitCapsuleFree(cyl.vertices, Segment{Vector3d::Zero(), Vector3d::UnitZ()});
  const Capsule on_axis = volume::fitCapsuleOnLine(cyl.vertices, Vector3d::Zero(), tilt.linear() * Vector3d::UnitZ());
  EXPECT_LE(volume::farthestFromSegment(cyl.vertices, free), free.radius);
  EXPECT_LT(volumeOf(free), 0.5 * volumeOf(on_z));
  EXPECT_LE(volumeOf(free), volumeOf(on_axis) * (1 + 1e-6));
}

TEST(SphereUnion, BracketsClosedForms) {
  const Sphere a{Vector3d(0.01, 0.02, 0.03), 0.1};
  const double va = 4.0 / 3.0 * kPi * 1e-3;
  const auto one = volume::sphereUnionVolume(std::array<Sphere, 1>{a});
  EXPECT_LE(one.lower, va);
  EXPECT_GE(one.upper, va);
  EXPECT_NEAR(one.volume, va, 1e-4 * va);
  EXPECT_LT(one.upper - one.lower, 0.02 * va);
  // Two overlapping spheres: sum minus the lens.
  const double r1 = 0.1, r2 = 0.07, d = 0.12;
  const Sphere b{a.center + Vector3d(0.0, d * 0.6, d * 0.8), r2};
  const double lens = kPi * std::pow(r1 + r2 - d, 2) *
                      (d * d + 2 * d * r2 - 3 * r2 * r2 + 2 * d * r1 + 6 * r1 * r2 - 3 * r1 * r1) / (12 * d);
  const double exact = va + 4.0 / 3.0 * kPi * r2 * r2 * r2 - lens;
  const auto two = volume::sphereUnionVolume(std::array<Sphere, 2>{a, b}, 2048);
  EXPECT_LE(two.lower, exact);
  EXPECT_GE(two.upper, exact);
  EXPECT_NEAR(two.volume, exact, 1e-4 * exact);
  // A sphere inside another counts once.
  const auto nested = volume::sphereUnionVolume(std::array<Sphere, 2>{a, Sphere{a.center, 0.05}});
  EXPECT_NEAR(nested.volume, va, 1e-4 * va);
}

TEST(SphereCovering, CoversEveryVertexAndTightensWithK) {
  const auto m = prism(12, 0.06, 0.4);
  double previous = std::numeric_limits<double>::infinity();
  for (int k : {1, 2, 4, 8}) {
    const auto s = volume::coverMeshWithSpheres(m, Vector3d::Zero(), Vector3d::UnitZ(), k);
    ASSERT_EQ(s.size(), static_cast<std::size_t>(k));
    // Every point of the surface on a fine sample is in some sphere.
    for (const auto& t : m.triangles)
      for (double u = 0; u <= 1.0; u += 0.125)
        for (double w = 0; u + w <= 1.0; w += 0.125) {
          const Vector3d p = m.vertices[t[0]] + u * (m.vertices[t[1]] - m.vertices[t[0]]) +
                             w * (m.vertices[t[2]] - m.vertices[t[0]]);
          bool inside = false;
          for (const Sphere& b : s) inside = inside || (p - b.center).norm() <= b.radius * (1 + 1e-12);
          ASSERT_TRUE(inside) << "k=" << k;
        }
    const double v = volume::sphereUnionVolume(s).upper;
    EXPECT_LT(v, previous);
    previous = v;
  }
  EXPECT_THROW(volume::coverMeshWithSpheres(m, Vector3d::Zero(), Vector3d::UnitZ(), 0), InputError);
}

}  // namespace
}  // namespace hriprox
