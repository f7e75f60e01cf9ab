// Drake's capsule–capsule characterisation case (github.com/RobotLocomotion/drake,
// geometry/proximity/test/distance_to_shape_characterize_test.cc): capsule A (r 0.2, length 0.102) and capsule B
// (r 0.038, length 0.2), each with two tangent samples — a point on the barrel and one on the
// +z cap, with their outward normals. B is posed so that its sample point lies 2 mm outside
// (or inside) A's sample point along A's normal, with the normals anti-parallel, in two world
// frames, in both query orders. Both axis points are then the segments' closest points (the
// offset between them is along both normals, which are perpendicular to a barrel's axis or
// point outward from a cap's end), so the signed distance is exactly ±2 mm. Drake holds FCL's
// signed GJK/EPA to 2e-5 on it; the exact backends here must be within 1e-12 of the scene
// scale, and the sphere sets below the capsule distance by at most their covering excess.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "hriprox/backends.hpp"
#include "hriprox/signed_distance.hpp"

namespace hriprox {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;
constexpr double kOffset = 0.002;  // Drake's kDistance

struct Shape {
  double radius, length;  // FCL/Drake convention: centred, axis +z, length = segment length
};

struct Sample {
  Vector3d point, normal;  // in the shape's frame, on its surface; outward unit normal
};

std::array<Sample, 2> tangentSamples(const Shape& s) {
  const double theta = 6.0 * kPi / 7.0;
  const Vector3d barrel_n(std::cos(theta), std::sin(theta), 0.0);
  const Sample barrel{s.radius * barrel_n + Vector3d(0, 0, 0.3 * s.length), barrel_n};
  const Vector3d cap_n = Vector3d(2.0, 0.3, 1.1).normalized();
  const Sample cap{Vector3d(0, 0, 0.5 * s.length) + s.radius * cap_n, cap_n};
  return {barrel, cap};
}

Capsule posed(const Shape& s, const Eigen::Isometry3d& X) {
  return {X * Vector3d(0, 0, -0.5 * s.length), X * Vector3d(0, 0, 0.5 * s.length), s.radius};
}

struct Case {
  Capsule first, second;
  double expected;
  Vector3d on_first, on_second;  // the two sample points in the world: the witness points
  std::string label;
};

std::vector<Case> drakeCases() {
  const Shape a{0.2, 0.102}, b{0.038, 0.2};
  const std::array<Eigen::Isometry3d, 2> frames = [] {
    Eigen::Isometry3d x1 = Eigen::Isometry3d::Identity(), x2 = Eigen::Isometry3d::Identity();
    x1.linear() = Eigen::AngleAxisd(5.0 * kPi / 9.0, Vector3d(-1, -1, 1).normalized()).toRotationMatrix();
    x1.translation() = Vector3d(-0.2, 0.15, -0.3);
    x2.linear() = Eigen::AngleAxisd(22.0 * kPi / 9.0, Vector3d(-1, 1, -1).normalized()).toRotationMatrix();
    x2.translation() = Vector3d(-10.0, 20.2, -12.3);
    return std::array{x1, x2};
  }();
  std::vector<Case> cases;
  const char* names[] = {"barrel", "cap"};
  for (int f = 0; f < 2; ++f)
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        for (const double d : {kOffset, -kOffset}) {
          const Eigen::Isometry3d& X_WA = frames[static_cast<std::size_t>(f)];
          const Sample sa = tangentSamples(a)[static_cast<std::size_t>(i)];
          const Sample sb = tangentSamples(b)[static_cast<std::size_t>(j)];
          const Vector3d target = X_WA * (sa.point + d * sa.normal);
          const Vector3d m = X_WA.linear() * sa.normal;
          Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
          X_WB.linear() = Eigen::Quaterniond::FromTwoVectors(sb.normal, -m).toRotationMatrix();
          X_WB.translation() = target - X_WB.linear() * sb.point;
          const Capsule ca = posed(a, X_WA), cb = posed(b, X_WB);
          const std::string label = std::string("frame ") + std::to_string(f + 1) + ", A " + names[i] + ", B " +
                                    names[j] + ", d " + (d > 0 ? "+" : "-") + "2 mm";
          const Vector3d pa = X_WA * sa.point, pb = X_WB * sb.point;
          cases.push_back({ca, cb, d, pa, pb, label + ", (A, B)"});
          cases.push_back({cb, ca, d, pb, pa, label + ", (B, A)"});
        }
  return cases;
}

double scaleOf(const Case& c) {
  return std::max({c.first.a.cwiseAbs().maxCoeff(), c.first.b.cwiseAbs().maxCoeff(), c.second.a.cwiseAbs().maxCoeff(),
                   c.second.b.cwiseAbs().maxCoeff(), 1.0});
}

TEST(DrakeTangentCases, KernelIsExact) {
  double worst = 0.0;
  for (const Case& c : drakeCases()) {
    const SignedDistance r = signedDistance(c.first, c.second);
    const double err = std::abs(r.distance - c.expected) / scaleOf(c);
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-14) << c.label << ": " << r.distance;
    // The witness points are the two sample points, and the normal is the first's outward one.
    EXPECT_LT((r.point_a - c.on_first).norm(), 1e-14 * scaleOf(c)) << c.label;
    EXPECT_LT((r.point_b - c.on_second).norm(), 1e-14 * scaleOf(c)) << c.label;
    EXPECT_NEAR(r.normal.dot(c.on_second - c.on_first), c.expected, 1e-14 * scaleOf(c)) << c.label;
  }
  EXPECT_EQ(drakeCases().size(), 32u);
  std::printf("kernel: worst |d - (+-2 mm)| / scene scale over 32 tangent cases: %.2e\n", worst);
}

double backendDistance(ProximityBackend& backend, const Capsule& a, const Capsule& b, double& slack) {
  const std::array<std::string, 1> la{"a"}, lb{"b"};
  const ActorId ia = backend.addActor("first", la), ib = backend.addActor("second", lb);
  backend.updateActor(ia, std::span(&a, 1));
  backend.updateActor(ib, std::span(&b, 1));
  DistanceResult result;
  backend.distance(ia, ib, {}, result);
  slack = backend.linkSlack(ia, 0) + backend.linkSlack(ib, 0);
  return result.found ? result.minimum.distance : NAN;
}

TEST(DrakeTangentCases, EveryBackend) {
  for (const std::string& name : backendNames()) {
    SCOPED_TRACE(name);
    double worst = 0.0;
    for (const Case& c : drakeCases()) {
      auto backend = makeBackend(name);
      double slack = 0.0;
      const double d = backendDistance(*backend, c.first, c.second, slack);
      ASSERT_TRUE(std::isfinite(d)) << c.label;
      const Accuracy accuracy = backend->accuracy();
      const double tol = accuracy.tolerance(scaleOf(c));
      if (accuracy.isExact()) {
        const double err = std::abs(d - c.expected) / scaleOf(c);
        worst = std::max(worst, err);
        EXPECT_LE(std::abs(d - c.expected), tol) << c.label << ": " << d;
      } else {
        // A covering of the capsules: never farther, never closer by more than the slack,
        // and an overlap where the capsules overlap.
        EXPECT_LE(d, c.expected + tol) << c.label;
        EXPECT_GE(d, c.expected - slack - tol) << c.label;
        if (c.expected < 0) {
          EXPECT_LT(d, 0.0) << c.label;
        }
      }
    }
    if (worst > 0.0) std::printf("%s: worst |d - (+-2 mm)| / scene scale: %.2e\n", name.c_str(), worst);
  }
}

}  // namespace
}  // namespace hriprox
