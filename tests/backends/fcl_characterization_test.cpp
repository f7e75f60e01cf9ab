// Characterisation of the FCL capsule backend's error per degenerate class, in the style of
// Drake's distance_to_shape_characterize_test: for each class, many seeded random instances,
// the worst error of the signed distance against a high-precision reference (quad_reference.hpp),
// in units of the scene scale. The test fails if a class's worst error exceeds its budget, and
// also if it falls below a tenth of it (then the table is stale and must be tightened). The
// analytic backend is measured on the same instances for comparison.
//
// Measured on Debian libfcl 0.7.0, 400 instances per class (worst |error| / scene scale; the
// analytic backend on the same instances for comparison):
//   class                              fcl       analytic   budget
//   generic                            5.4e-15   5.2e-16    2e-14
//   parallel                           5.2e-15   4.9e-16    2e-14
//   nearly parallel (1e-12..1e-4 rad)  6.0e-09   1.6e-16    2e-08   characterised
//   colinear overlapping               8.0e-16   1.0e-16    4e-15
//   sphere vs capsule                  5.4e-14   7.0e-16    2e-13
//   sphere vs sphere                   5.4e-16   5.4e-16    2e-15
//   tiny segment (1e-15..1e-9)         4.5e-14   4.8e-16    2e-13
//   crossing cores                     1.7e-15   2.6e-16    8e-15
//   far from origin (1e4 m)            4.6e-16   2.2e-20    2e-15
//   small scale (1e-6)                 3.5e-03   2.9e-16    1e-02   characterised
//   small scale (1e-3)                 4.8e-15   2.9e-16    2e-14
//   large scale (1e6)                  4.9e-15   3.5e-16    2e-14
// FCL's segment routine compares squared lengths and determinants with absolute epsilons, so
// nearly parallel segments and micrometre scenes are where it loses accuracy; the shared
// backend suite requires 1e-12 of the scene scale everywhere else. Broad phase and pairwise
// run the same narrow phase and must agree exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string_view>

#include "backends/quad_reference.hpp"
#include "hriprox/backends.hpp"
#include "hriprox/testing/random_scenes.hpp"
#include "hriprox/testing/reference_cases.hpp"

namespace hriprox {
namespace {

using Eigen::Vector3d;
using Generator = std::function<std::pair<Capsule, Capsule>(std::mt19937_64&)>;

Vector3d randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  Vector3d v(n(rng), n(rng), n(rng));
  return v.normalized();
}

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Vector3d randomPoint(std::mt19937_64& rng, double half) {
  return Vector3d(uniform(rng, -half, half), uniform(rng, -half, half), uniform(rng, -half, half));
}

std::pair<Capsule, Capsule> scaled(std::pair<Capsule, Capsule> p, double k, const Vector3d& offset) {
  for (Capsule* c : {&p.first, &p.second}) {
    c->a = k * c->a + offset;
    c->b = k * c->b + offset;
    c->radius *= k;
  }
  return p;
}

struct DegenerateClass {
  const char* name;
  Generator generate;
  double fcl_budget;  // worst |error| / scale allowed for the FCL backends
};

std::vector<DegenerateClass> classes() {
  std::vector<DegenerateClass> c;
  c.push_back({"generic", [](auto& rng) { return testing::randomCapsulePair(rng); }, 2e-14});
  c.push_back({"parallel", [](auto& rng) {
                 const Vector3d u = randomUnit(rng);
                 const Vector3d p = randomPoint(rng, 0.5), q = randomPoint(rng, 0.5);
                 const double l1 = uniform(rng, 0.05, 0.6), l2 = uniform(rng, 0.05, 0.6);
                 return std::pair{Capsule{p, p + l1 * u, uniform(rng, 0, 0.1)},
                                  Capsule{q, q + l2 * u, uniform(rng, 0, 0.1)}};
               }, 2e-14});
  c.push_back({"nearly parallel (1e-12..1e-4 rad)", [](auto& rng) {
                 const Vector3d u = randomUnit(rng);
                 const Vector3d axis = u.cross(randomUnit(rng)).normalized();
                 const double angle = std::pow(10.0, uniform(rng, -12, -4));
                 const Vector3d w = Eigen::AngleAxisd(angle, axis) * u;
                 const Vector3d p = randomPoint(rng, 0.3);
                 const Vector3d q = p + uniform(rng, -0.3, 0.3) * u + uniform(rng, 0.01, 0.3) * axis.cross(u);
                 return std::pair{Capsule{p, p + uniform(rng, 0.1, 0.6) * u, uniform(rng, 0, 0.05)},
                                  Capsule{q, q + uniform(rng, 0.1, 0.6) * w, uniform(rng, 0, 0.05)}};
               }, 2e-8});
  c.push_back({"colinear overlapping", [](auto& rng) {
                 const Vector3d u = randomUnit(rng);
                 const Vector3d p = randomPoint(rng, 0.3);
                 const double s0 = uniform(rng, -0.2, 0.2);
                 return std::pair{Capsule{p, p + 0.4 * u, uniform(rng, 0, 0.1)},
                                  Capsule{p + s0 * u, p + (s0 + uniform(rng, 0.05, 0.5)) * u, uniform(rng, 0, 0.1)}};
               }, 4e-15});
  c.push_back({"sphere vs capsule", [](auto& rng) {
                 auto p = testing::randomCapsulePair(rng);
                 p.second.b = p.second.a;
                 return p;
               }, 2e-13});
  c.push_back({"sphere vs sphere", [](auto& rng) {
                 auto p = testing::randomCapsulePair(rng);
                 p.first.b = p.first.a;
                 p.second.b = p.second.a;
                 return p;
               }, 2e-15});
  c.push_back({"tiny segment (1e-15..1e-9)", [](auto& rng) {
                 auto p = testing::randomCapsulePair(rng);
                 p.first.b = p.first.a + std::pow(10.0, uniform(rng, -15, -9)) * randomUnit(rng);
                 return p;
               }, 2e-13});
  c.push_back({"crossing cores", [](auto& rng) {
                 const Vector3d x = randomPoint(rng, 0.3);
                 const Vector3d u = randomUnit(rng), v = randomUnit(rng);
                 const double l1 = uniform(rng, 0.1, 0.6), l2 = uniform(rng, 0.1, 0.6);
                 const double s = uniform(rng, 0, 1), t = uniform(rng, 0, 1);
                 return std::pair{Capsule{x - s * l1 * u, x + (1 - s) * l1 * u, uniform(rng, 0, 0.1)},
                                  Capsule{x - t * l2 * v, x + (1 - t) * l2 * v, uniform(rng, 0, 0.1)}};
               }, 8e-15});
  c.push_back({"far from origin (1e4 m)", [](auto& rng) {
                 return scaled(testing::randomCapsulePair(rng), 1.0, Vector3d(1e4, -1e4, 1e4));
               }, 2e-15});
  c.push_back({"small scale (1e-6)", [](auto& rng) {
                 return scaled(testing::randomCapsulePair(rng), 1e-6, Vector3d::Zero());
               }, 1e-2});
  c.push_back({"small scale (1e-3)", [](auto& rng) {
                 return scaled(testing::randomCapsulePair(rng), 1e-3, Vector3d::Zero());
               }, 2e-14});
  c.push_back({"large scale (1e6)", [](auto& rng) {
                 return scaled(testing::randomCapsulePair(rng), 1e6, Vector3d::Zero());
               }, 2e-14});
  return c;
}

// Worst |error| / scale of a backend over the instances of a class.
double worstError(const std::string& backend_name, const DegenerateClass& cls, int instances) {
  auto backend = makeBackend(backend_name);
  const std::array<std::string, 1> la{"a"}, lb{"b"};
  const ActorId x = backend->addActor("x", la), y = backend->addActor("y", lb);
  std::mt19937_64 rng(1234);
  DistanceResult res;
  double worst = 0.0;
  for (int i = 0; i < instances; ++i) {
    const auto [a, b] = cls.generate(rng);
    backend->updateActor(x, std::span(&a, 1));
    backend->updateActor(y, std::span(&b, 1));
    backend->distance(x, y, {}, res);
    EXPECT_TRUE(res.found);
    const double scale = testing::sceneScale(a, b);
    const double err = std::abs(res.minimum.distance - testing::quadCapsuleDistance(a, b)) / scale;
    EXPECT_TRUE(std::isfinite(err)) << cls.name << " instance " << i;
    worst = std::max(worst, err);
  }
  return worst;
}

// The README's figures of this table, at the precision it prints them: FCL's worst error per
// class (value, half a unit of the last printed digit), and the analytic bound in every class.
struct ReadmeFigure {
  const char* name;
  double value, half_unit;
};
constexpr ReadmeFigure kReadmeFcl[] = {{"generic", 5e-15, 0.5e-15},
                                       {"nearly parallel (1e-12..1e-4 rad)", 6e-9, 0.5e-9},
                                       {"small scale (1e-6)", 3.5e-3, 0.05e-3}};
constexpr double kReadmeAnalyticBound = 7e-16;  // "stays below 7e-16 in every class"

TEST(FclCharacterization, ErrorPerDegenerateClassWithinBudget) {
  constexpr int kInstances = 400;
  int readme_rows = 0;
  std::printf("%-36s %12s %12s %12s %12s\n", "class", "fcl", "fcl_broad", "analytic", "budget");
  for (const DegenerateClass& cls : classes()) {
    const double fcl = worstError("fcl", cls, kInstances);
    const double broad = worstError("fcl_broadphase", cls, kInstances);
    const double analytic = worstError("analytic", cls, kInstances);
    std::printf("%-36s %12.3g %12.3g %12.3g %12.3g\n", cls.name, fcl, broad, analytic, cls.fcl_budget);
    EXPECT_LE(fcl, cls.fcl_budget) << cls.name << ": FCL's error grew";
    EXPECT_LE(broad, cls.fcl_budget) << cls.name << ": FCL broad phase's error grew";
    EXPECT_EQ(broad, fcl) << cls.name << ": both modes run the same narrow phase";
    EXPECT_LT(analytic, kReadmeAnalyticBound) << cls.name;
    for (const ReadmeFigure& f : kReadmeFcl)
      if (std::string_view(f.name) == cls.name) {
        EXPECT_NEAR(fcl, f.value, f.half_unit) << cls.name << ": the README's figure";
        ++readme_rows;
      }
    if (cls.fcl_budget > 1e-13) {
      EXPECT_GE(fcl, 0.1 * cls.fcl_budget) << cls.name << ": FCL got better, tighten the budget";
    }
  }
  EXPECT_EQ(readme_rows, 3) << "every README figure names a class of this table";
}

}  // namespace
}  // namespace hriprox
