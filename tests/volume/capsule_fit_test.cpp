// The free-axis minimum-volume capsule (fitMinimumCapsule) against closed forms derived here
// independently of the fit: a ball, a capsule's own end spheres, a long cylinder and a long box
// along their axes (the optimum of V(r) = πr²(L − 2√(r² − a²)) + 4/3πr³ by bisection on its
// derivative), all in random poses so the direction search has to find the axis; exact
// containment of every ball; and the gap to a dense direction search.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "hriprox/error.hpp"
#include "hriprox/volume/capsule_fit.hpp"

namespace {

using namespace hriprox;
using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

Eigen::Isometry3d randomPose(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
  t.translation() = Vector3d(0.3 * n(rng), 0.3 * n(rng), 0.3 * n(rng));
  return t;
}

// Minimum volume of a capsule on the axis of points lying on two circles of radius a at axial
// ±L/2 (a cylinder's rims, a box's corners): with x = r/a, l = L/a, w = √(x² − 1),
// V/(πa³) = x²(l − 2w) + 4/3 x³ and dV/dx ∝ l − 2w − x²/w + 2x, negative just above x = 1
// and positive after its first root, the minimum. Also the enclosing sphere, if smaller.
double axisCapsuleVolume(double a, double L) {
  const double l = L / a;
  const auto slope = [&](double x) {
    const double w = std::sqrt(x * x - 1.0);
    return l - 2.0 * w - x * x / w + 2.0 * x;
  };
  double lo = 1.0 + 1e-15, hi = 1.0 + 1e-6;
  while (slope(hi) < 0.0) hi = 1.0 + 2.0 * (hi - 1.0);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (slope(mid) < 0.0 ? lo : hi) = mid;
  }
  const double x = 0.5 * (lo + hi), w = std::sqrt(x * x - 1.0);
  const double capsule = kPi * a * a * a * (x * x * (l - 2.0 * w) + 4.0 / 3.0 * x * x * x);
  const double sphere = 4.0 / 3.0 * kPi * std::pow(std::hypot(a, 0.5 * L), 3);
  return std::min(capsule, sphere);
}

Vector3d axisOf(const Capsule& c) { return (c.b - c.a).normalized(); }

TEST(MinimumCapsule, BallIsItself) {
  const Sphere ball{Vector3d(0.1, -0.2, 0.3), 0.07};
  const Capsule c = volume::fitMinimumCapsule(std::vector<Sphere>{ball});
  EXPECT_LT(c.length(), 1e-9);
  EXPECT_NEAR(c.radius, 0.07, 1e-12);
  EXPECT_LT((c.a - ball.center).norm(), 1e-9);
}

TEST(MinimumCapsule, PointsOnASphereGiveTheSphere) {
  // 2000 points spread over a sphere of radius 0.2: no capsule holding them is much smaller
  // than the sphere (the polyhedron they span has 99.7 % of its volume), and the sphere holds them.
  std::vector<Vector3d> p;
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  const Eigen::Isometry3d pose = randomPose(3);
  for (int i = 0; i < 2000; ++i) {
    const double z = 1.0 - (i + 0.5) / 1000.0, rho = std::sqrt(1.0 - z * z);
    p.push_back(pose * (0.2 * Vector3d(rho * std::cos(golden * i), rho * std::sin(golden * i), z)));
  }
  const Capsule c = volume::fitMinimumCapsule(p);
  const double sphere = 4.0 / 3.0 * kPi * 0.008;
  EXPECT_LE(volumeOf(c), sphere * (1.0 + 1e-9));
  EXPECT_GE(volumeOf(c), 0.99 * sphere);
  EXPECT_LE(volume::farthestFromSegment(p, c), c.radius);
}

TEST(MinimumCapsule, CapsuleEndSpheresGiveTheCapsule) {
  const Eigen::Isometry3d pose = randomPose(5);
  const Vector3d a = pose * Vector3d(0, 0, -0.15), b = pose * Vector3d(0, 0, 0.15);
  const Capsule c = volume::fitMinimumCapsule(std::vector<Sphere>{{a, 0.04}, {b, 0.04}});
  const Capsule truth{a, b, 0.04};
  EXPECT_NEAR(volumeOf(c), volumeOf(truth), 1e-9 * volumeOf(truth));
  EXPECT_NEAR(c.radius, 0.04, 1e-9);
  EXPECT_GT(std::fabs(axisOf(c).dot((b - a).normalized())), 1.0 - 1e-9);
}

TEST(MinimumCapsule, LongCylinderAlongItsAxis) {
  // Rims of 90 points each on the circle: along the axis every point is at radial distance a,
  // so the closed form is the capsule on that axis exactly; a tilted axis could at best gain
  // the inscribed polygon's margin, a relative 1 − cos(π/90) ≈ 6e-4 in radius.
  const double a = 0.05, L = 0.6;
  for (const unsigned seed : {7u, 8u, 9u}) {
    const Eigen::Isometry3d pose = randomPose(seed);
    std::vector<Vector3d> p;
    for (int i = 0; i < 90; ++i) {
      const double t = 2.0 * kPi * i / 90;
      for (const double z : {-0.5 * L, 0.5 * L}) p.push_back(pose * Vector3d(a * std::cos(t), a * std::sin(t), z));
    }
    const Capsule c = volume::fitMinimumCapsule(p);
    const double expected = axisCapsuleVolume(a, L);
    std::printf("cylinder a %.3f L %.3f: fit %.9e m^3, closed form %.9e (rel %.1e), axis off by %.1e rad\n", a, L,
                volumeOf(c), expected, volumeOf(c) / expected - 1.0,
                std::acos(std::min(1.0, std::fabs(axisOf(c).dot(pose.linear().col(2))))));
    EXPECT_NEAR(volumeOf(c), expected, 1e-4 * expected);
    EXPECT_GT(std::fabs(axisOf(c).dot(pose.linear().col(2))), std::cos(1e-3));
    EXPECT_LE(volume::farthestFromSegment(p, c), c.radius);
  }
}

TEST(MinimumCapsule, LongBoxAlongItsLongAxis) {
  const Vector3d half(0.03, 0.05, 0.25);
  for (const unsigned seed : {11u, 12u}) {
    const Eigen::Isometry3d pose = randomPose(seed);
    std::vector<Vector3d> corners;
    for (int i = 0; i < 8; ++i)
      corners.push_back(pose * Vector3d(i & 1 ? half.x() : -half.x(), i & 2 ? half.y() : -half.y(), i & 4 ? half.z() : -half.z()));
    const Capsule c = volume::fitMinimumCapsule(corners);
    const double expected = axisCapsuleVolume(std::hypot(half.x(), half.y()), 2.0 * half.z());
    std::printf("box %.2f x %.2f x %.2f: fit %.9e m^3, closed form %.9e (rel %.1e)\n", 2 * half.x(), 2 * half.y(),
                2 * half.z(), volumeOf(c), expected, volumeOf(c) / expected - 1.0);
    EXPECT_NEAR(volumeOf(c), expected, 1e-6 * expected);
    EXPECT_GT(std::fabs(axisOf(c).dot(pose.linear().col(2))), std::cos(1e-3));
    EXPECT_LE(volume::farthestFromSegment(corners, c), c.radius);
  }
}

// Random clouds and mixed balls: every ball inside exactly, and the fit within 1 % of (in
// practice at or below) a dense search of 5000 directions.
TEST(MinimumCapsule, ContainsEveryBallAndMatchesADenseDirectionSearch) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0), r(0.0, 0.02);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::Isometry3d pose = randomPose(30 + trial);
    std::vector<Sphere> balls;
    for (int i = 0; i < 60; ++i)
      balls.push_back({pose * Vector3d(0.05 * u(rng), 0.08 * u(rng), 0.2 * u(rng)), trial == 2 ? r(rng) : 0.0});
    const Capsule fit = volume::fitMinimumCapsule(balls);
    const Capsule dense = volume::denseDirectionSearch(balls, 5000, 16);
    std::printf("cloud %d: fit %.6e m^3, dense search %.6e, gap %+.3f %%\n", trial, volumeOf(fit), volumeOf(dense),
                100.0 * (volumeOf(fit) / volumeOf(dense) - 1.0));
    EXPECT_LE(volume::farthestFromSegment(balls, fit), fit.radius);
    EXPECT_LE(volume::farthestFromSegment(balls, dense), dense.radius);
    EXPECT_LE(volumeOf(fit), 1.01 * volumeOf(dense));
  }
}

TEST(MinimumCapsule, RefusesBadInput) {
  EXPECT_THROW(volume::fitMinimumCapsule(std::vector<Vector3d>{}), InputError);
  EXPECT_THROW(volume::fitMinimumCapsule(std::vector<Vector3d>{Vector3d(NAN, 0, 0)}), InputError);
  EXPECT_THROW(volume::fitMinimumCapsule(std::vector<Sphere>{{Vector3d::Zero(), -1.0}}), InputError);
}

}  // namespace
