// Property tests of the capsule signed distance over 2·10⁵ random pairs (generic and every
// degenerate class, scales 1e-6 to 1e3 m): symmetry, invariance under rigid motions, zero-length
// capsule = sphere oracle, exact radius inflation, witnesses on the surfaces with |p_b − p_a| =
// |d| and a unit normal from a to b; every case is also checked against the exact reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "hriprox/testing/degenerate_scenes.hpp"
#include "core/kernel_checks.hpp"
#include "hriprox/signed_distance.hpp"
#include "hriprox/testing/random_scenes.hpp"

namespace hriprox {
namespace {

using Eigen::Vector3d;
using testing::kDoubleEps;

constexpr int kCases = 200000;
constexpr int kExactEvery = 1;  // every case against the rational reference

// Point–segment distance by clamped projection, written independently of the kernel.
double pointSegmentDistance(const Vector3d& p, const Segment& s) {
  const Vector3d d = s.b - s.a;
  const double dd = d.dot(d);
  const double t = dd > 0 ? std::clamp((p - s.a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (p - (s.a + t * d)).norm();
}

struct Scene {
  Capsule a, b;
  double scale;  // largest coordinate or radius
};

class SceneSource {
 public:
  explicit SceneSource(std::uint64_t seed) : rng_(seed), degenerate_(seed + 1) {}

  Scene next() {
    static constexpr double kScales[3] = {1e-6, 1.0, 1e3};
    const double scale = kScales[std::uniform_int_distribution<int>(0, 2)(rng_)];
    Capsule a, b;
    if (std::bernoulli_distribution(0.4)(rng_)) {
      std::tie(a, b) = testing::randomCapsulePair(rng_, scale);
    } else {
      const auto kind = testing::kAllDegeneracies[std::uniform_int_distribution<int>(0, 5)(rng_)];
      const auto [s1, s2] = degenerate_.next(kind, scale);
      a = {s1.a, s1.b, radius(scale)};
      b = {s2.a, s2.b, radius(scale)};
    }
    return {a, b, testing::sceneScale(a, b)};
  }

  std::mt19937_64& rng() { return rng_; }

 private:
  double radius(double scale) {
    return std::bernoulli_distribution(0.1)(rng_) ? 0.0 : std::uniform_real_distribution<double>(0, 0.1)(rng_) * scale;
  }
  std::mt19937_64 rng_;
  testing::DegenerateScenes degenerate_;
};

Eigen::Isometry3d randomMotion(std::mt19937_64& rng, double extent) {
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(-extent, extent);
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.linear() = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
  x.translation() = Vector3d(u(rng), u(rng), u(rng));
  return x;
}

std::string describe(const Scene& s) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "scene %.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g",
                s.a.a.x(), s.a.a.y(), s.a.a.z(), s.a.b.x(), s.a.b.y(), s.a.b.z(), s.a.radius, s.b.a.x(),
                s.b.a.y(), s.b.a.z(), s.b.b.x(), s.b.b.y(), s.b.b.z(), s.b.radius);
  return buf;
}

Capsule moved(const Eigen::Isometry3d& x, const Capsule& c) { return {x * c.a, x * c.b, c.radius}; }

// The largest deviation seen per property, in units of the scene scale (printed for the record).
struct Worst {
  double symmetry = 0, motion = 0, sphere = 0, inflation = 0, surface = 0, gap = 0, exact = 0;
};

TEST(KernelProperties, HoldOnRandomAndDegeneratePairs) {
  SceneSource source(2024);
  std::uniform_real_distribution<double> unit(0, 1);
  Worst w;
  for (int i = 0; i < kCases; ++i) {
    const Scene sc = source.next();
    const Capsule& a = sc.a;
    const Capsule& b = sc.b;
    const double tol = 64 * kDoubleEps * sc.scale;
    const SignedDistance ab = signedDistance(a, b);
    ASSERT_TRUE(std::isfinite(ab.distance)) << i;

    // Witnesses on their surfaces, unit normal from a to b, |p_b − p_a| = |d|.
    const double surface = std::max(std::abs(pointSegmentDistance(ab.point_a, a.segment()) - a.radius),
                                    std::abs(pointSegmentDistance(ab.point_b, b.segment()) - b.radius));
    const double gap = std::max((ab.point_b - ab.point_a - ab.distance * ab.normal).norm(),
                                std::abs((ab.point_b - ab.point_a).norm() - std::abs(ab.distance)));
    w.surface = std::max(w.surface, surface / sc.scale);
    w.gap = std::max(w.gap, gap / sc.scale);
    ASSERT_LE(surface, tol) << describe(sc);
    // Where the cores meet (gap under the kernel's noise level of 64 eps·scale) the normal is
    // a chosen perpendicular, so p_b − p_a = d·n holds to √2 × that level.
    ASSERT_LE(gap, 2 * tol) << describe(sc);
    ASSERT_NEAR(ab.normal.norm(), 1.0, 4 * kDoubleEps) << i;

    // Symmetry: the same distance with the roles swapped; where the closest pair is unique
    // and well conditioned (cores far from parallel and apart), the same witnesses and
    // opposite normals.
    const SignedDistance ba = signedDistance(b, a);
    w.symmetry = std::max(w.symmetry, std::abs(ab.distance - ba.distance) / sc.scale);
    ASSERT_NEAR(ab.distance, ba.distance, tol) << i;
    const Vector3d u1 = a.b - a.a, u2 = b.b - b.a;
    const bool skew = u1.cross(u2).norm() > 0.1 * u1.norm() * u2.norm();
    const bool clear_gap = ab.distance + a.radius + b.radius > 1e-6 * sc.scale;  // direction well defined
    if (skew && clear_gap) {
      ASSERT_LE((ab.point_a - ba.point_b).norm(), 1e-9 * sc.scale) << i;
      ASSERT_LE((ab.normal + ba.normal).norm(), 1e-9) << i;
    }

    // Invariance under a rigid motion of both capsules.
    const Eigen::Isometry3d x = randomMotion(source.rng(), sc.scale);
    const SignedDistance m = signedDistance(moved(x, a), moved(x, b));
    const double moved_tol = 64 * kDoubleEps * testing::sceneScale(moved(x, a), moved(x, b));
    w.motion = std::max(w.motion, std::abs(m.distance - ab.distance) / sc.scale);
    ASSERT_NEAR(m.distance, ab.distance, std::max(tol, moved_tol)) << i;

    // Inflating a radius by Δr lowers the distance by exactly Δr (to the rounding of the sum)
    // and leaves the other witness and the normal untouched.
    const double dr = unit(source.rng()) * 0.1 * sc.scale;
    const Capsule fat{a.a, a.b, a.radius + dr};
    const SignedDistance f = signedDistance(fat, b);
    const double inflation = std::abs(f.distance - (ab.distance - dr));
    w.inflation = std::max(w.inflation, inflation / sc.scale);
    ASSERT_LE(inflation, 4 * kDoubleEps * (sc.scale + std::abs(ab.distance) + dr)) << i;
    ASSERT_EQ(f.point_b, ab.point_b) << i;
    ASSERT_EQ(f.normal, ab.normal) << i;

    // A zero-length capsule is a sphere: against the independent point–segment oracle and,
    // for two points, |c1 − c2| − r1 − r2.
    const Sphere sa{a.a, a.radius};
    const SignedDistance sd = signedDistance(sa, b);
    const double oracle = pointSegmentDistance(a.a, b.segment()) - a.radius - b.radius;
    w.sphere = std::max(w.sphere, std::abs(sd.distance - oracle) / sc.scale);
    ASSERT_NEAR(sd.distance, oracle, 16 * kDoubleEps * sc.scale) << i;
    ASSERT_EQ(signedDistance(Capsule{a.a, a.a, a.radius}, b).distance, sd.distance) << i;
    const Sphere sb{b.b, b.radius};
    const double two = signedDistance(sa, sb).distance;
    ASSERT_NEAR(two, (a.a - b.b).norm() - a.radius - b.radius, 8 * kDoubleEps * sc.scale) << i;

    if (i % kExactEvery == 0) {
      const double err = testing::expectConsistent(a, b, ab, 64);
      w.exact = std::max(w.exact, err / sc.scale);
      if (::testing::Test::HasFailure()) FAIL() << "case " << i;
    }
  }
  std::printf("worst / scene scale over %d pairs: symmetry %.2e  motion %.2e  sphere %.2e  "
              "inflation %.2e  surface %.2e  |pb-pa|=|d| %.2e  exact %.2e\n",
              kCases, w.symmetry, w.motion, w.sphere, w.inflation, w.surface, w.gap, w.exact);
  // The README's figure: worst error 6.4e-16 of the scene scale against the exact reference.
  EXPECT_LT(w.exact, 6.45e-16);
}

}  // namespace
}  // namespace hriprox
