// The capsule covering by k equal spheres (hriprox/volume/sphere_covering.hpp) really contains
// each capsule (dense point samples of its surface and interior), is tight, beats the textbook
// end-point placement, and gives the closed-form excess for known cases.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "hriprox/volume/sphere_covering.hpp"

namespace hriprox::volume {
namespace {

using Eigen::Vector3d;

TEST(SphereCovering, ContainsTheCapsuleAndIsTight) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1), len(0, 1), rad(0, 0.2), unit(0, 1);
  std::normal_distribution<double> n;
  for (int trial = 0; trial < 300; ++trial) {
    const int k = 1 + trial % 8;
    Vector3d a(u(rng), u(rng), u(rng));
    Vector3d dir = Vector3d(n(rng), n(rng), n(rng)).normalized();
    const double length = trial % 17 == 0 ? 0.0 : len(rng);
    const Capsule c{a, a + length * dir, trial % 23 == 0 ? 0.0 : rad(rng)};
    std::vector<Vector3d> centres(k);
    std::vector<double> params(k);
    const CapsuleCovering cov = coverCapsule(c, centres, params);
    ASSERT_GE(cov.excess, 0.0);
    ASSERT_NEAR(cov.radius, c.radius + cov.excess, 1e-15);
    for (int i = 0; i < k; ++i) {
      EXPECT_NEAR((centres[i] - (c.a + params[i] * (c.b - c.a))).norm(), 0.0, 1e-15);
      EXPECT_GE(params[i], 0.0);
      EXPECT_LE(params[i], 1.0);
    }
    // Points of the capsule: random points of its surface and interior, plus the rims of the
    // cross-sections where coverage is tightest.
    const Vector3d perp = dir.unitOrthogonal();
    const auto nearest = [&](const Vector3d& p) {
      double best = std::numeric_limits<double>::infinity();
      for (const Vector3d& q : centres) best = std::min(best, (p - q).norm());
      return best;
    };
    double worst = 0.0;
    for (int s = 0; s < 3000; ++s) {
      const double t = unit(rng);
      Vector3d offset(n(rng), n(rng), n(rng));
      offset = offset.normalized() * c.radius * (s % 2 == 0 ? 1.0 : std::cbrt(unit(rng)));
      const Vector3d p = c.a + t * (c.b - c.a) + offset;
      // Points beyond the segment ends outside the end caps do not belong to the capsule.
      const double along = (p - c.a).dot(dir);
      if (length > 0.0 && (along < 0.0 || along > length) && std::min((p - c.a).norm(), (p - c.b).norm()) > c.radius)
        continue;
      const double d = nearest(p);
      worst = std::max(worst, d);
      ASSERT_LE(d, cov.radius * (1.0 + 1e-12) + 1e-15) << "trial " << trial << " k " << k;
    }
    for (int i = 0; i + 1 < k; ++i) {  // the rim half way between two neighbouring centres
      const Vector3d mid = 0.5 * (centres[i] + centres[i + 1]) + c.radius * perp;
      worst = std::max(worst, nearest(mid));
      ASSERT_LE(nearest(mid), cov.radius * (1.0 + 1e-12) + 1e-15);
    }
    for (const Vector3d& end_point : {Vector3d(c.a - c.radius * dir), Vector3d(c.b + c.radius * dir)}) {
      worst = std::max(worst, nearest(end_point));
      ASSERT_LE(nearest(end_point), cov.radius * (1.0 + 1e-12) + 1e-15);
    }
    // Tight: some point of the capsule needs (almost) the whole radius.
    EXPECT_GE(worst, cov.radius * (1.0 - 1e-9) - 1e-15) << "trial " << trial << " k " << k;
    // Never worse than the end-point placement sqrt(r² + (L / (2(k − 1)))²) (k >= 2).
    if (k >= 2) {
      const double simple = std::hypot(c.radius, length / (2.0 * (k - 1)));
      EXPECT_LE(cov.radius, simple * (1.0 + 1e-14) + 1e-16);
    }
  }
}

TEST(SphereCovering, KnownValues) {
  // k = 1: one sphere of radius r + L/2 at the middle.
  EXPECT_DOUBLE_EQ(coveringExcess(1.0, 0.1, 1), 0.5);
  // k = 2, L = 1, r = 0: u = L²/(4L + 8r) = 0.25, R = 0.25 (two spheres of diameter 0.5).
  EXPECT_DOUBLE_EQ(coveringExcess(1.0, 0.0, 2), 0.25);
  // Zero length: the capsule is a sphere, covered exactly.
  EXPECT_EQ(coveringExcess(0.0, 0.3, 5), 0.0);
  // More spheres, less excess.
  for (int k = 1; k < 12; ++k) EXPECT_LT(coveringExcess(0.4, 0.06, k + 1), coveringExcess(0.4, 0.06, k));
}

}  // namespace
}  // namespace hriprox::volume
