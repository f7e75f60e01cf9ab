// One backend test suite, instantiated for every backend of the registry (analytic, fcl,
// fcl_broadphase, bullet, bullet_2380, bullet_1886): peer cases with published answers,
// random human/robot scenes cross-checked against a brute-force reference over the core's
// kernel, overlapping, touching and zero-length capsules, disabled links, removed and
// re-registered actors, empty actors, unknown names.
//
// Each backend is held to its own accuracy contract (ProximityBackend::accuracy(), the
// registry's table in hriprox/backends.hpp): exact backends (analytic, fcl*) within their
// tolerance of the reference; conservative ones (bullet*) never above the capsule distance
// when the capsules are apart, an overlap wherever the capsules overlap (the sphere-pair
// depth can be shallower than the capsules'), and below the capsule distance by at most the
// two links' slack. FCL's degenerate classes are characterised separately
// (fcl_characterization_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <string>

#include "backends/backend_cases.hpp"
#include "hriprox/backends.hpp"
#include "hriprox/error.hpp"
#include "hriprox/pair_accumulator.hpp"
#include "hriprox/signed_distance.hpp"
#include "support/random_scenes.hpp"

namespace hriprox {
namespace {

using testing::HumanRobotFrame;
using testing::PeerCase;

const std::vector<std::string> kHuman{"hips", "chest", "neck", "head", "left_collar", "left_upper_arm",
                                      "left_forearm", "left_hand", "right_collar", "right_upper_arm",
                                      "right_forearm", "right_hand", "left_thigh", "left_shin",
                                      "left_foot", "right_thigh", "right_shin", "right_foot"};
const std::vector<std::string> kRobot{"base", "S1", "S2", "S3", "E1", "E2", "W1", "W2"};

double frameScale(const HumanRobotFrame& f) {
  double s = 0.0;
  for (const auto* v : {&f.human, &f.robot})
    for (const Capsule& c : *v) s = std::max({s, c.a.cwiseAbs().maxCoeff(), c.b.cwiseAbs().maxCoeff(), c.radius});
  return s;
}

// The reference every backend is compared with: the core's closed-form capsule distance for
// every enabled pair, no pruning, no broad phase.
class BruteForceReference final : public ProximityBackend {
 public:
  std::string_view name() const override { return "reference"; }
  std::unique_ptr<ProximityBackend> clone() const override {
    return std::make_unique<BruteForceReference>(*this);
  }
  Accuracy accuracy() const override { return Accuracy::exact(1e-15); }

 protected:
  void computeDistance(ActorId a, ActorId b, const DistanceRequest& request, DistanceResult& result) override {
    const Actor& A = actor(a);
    const Actor& B = actor(b);
    PairAccumulator acc(request, result, A.capsules.size());
    for (std::uint32_t i = 0; i < A.capsules.size(); ++i)
      for (std::uint32_t j = 0; j < B.capsules.size(); ++j) {
        if (!A.enabled[i] || !B.enabled[j]) continue;
        const SignedDistance d = signedDistance(A.capsules[i], B.capsules[j]);
        PairDistance p;
        p.a = {a, i};
        p.b = {b, j};
        p.distance = d.distance;
        p.point_a = d.point_a;
        p.point_b = d.point_b;
        p.normal = d.normal;
        p.normal_defined = d.normal_defined;
        p.s = d.s;
        p.t = d.t;
        acc.add(p);
        ++result.pair_tests;
      }
    acc.finish();
  }
};

class BackendSuite : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    backend_ = makeBackend(GetParam());
    reference_ = std::make_unique<BruteForceReference>();
    accuracy_ = backend_->accuracy();
  }
  bool exact() const { return accuracy_.isExact(); }
  // The contract's tolerance at a scene scale, plus the reference's own error (the core's
  // kernel: within 5e-16 of the scale against the exact rational reference).
  double tolerance(double scale) const { return accuracy_.tolerance(scale) + 1e-15 * scale; }

  static double slack(const ProximityBackend& b, ActorId id, std::uint32_t link) { return b.linkSlack(id, link); }

  // Registers the same two actors in both backends.
  void addHumanRobot(ActorId& h, ActorId& r) {
    h = backend_->addActor("human", kHuman);
    r = backend_->addActor("robot", kRobot);
    ASSERT_EQ(reference_->addActor("human", kHuman), h);
    ASSERT_EQ(reference_->addActor("robot", kRobot), r);
  }
  void update(ActorId h, ActorId r, const HumanRobotFrame& f) {
    backend_->updateActor(h, f.human);
    backend_->updateActor(r, f.robot);
    reference_->updateActor(h, f.human);
    reference_->updateActor(r, f.robot);
  }

  // Checks the backend's answer to a Minimum query against the analytic backend: equal for
  // exact backends, within the covering bound for sphere sets.
  void expectMinimumMatches(ActorId h, ActorId r, double scale, const std::string& what) {
    DistanceResult got, ref, all;
    backend_->distance(h, r, {}, got);
    reference_->distance(h, r, {}, ref);
    reference_->distance(h, r, {QueryType::PerPair}, all);
    ASSERT_EQ(got.found, ref.found) << what;
    if (!ref.found) return;
    const double tol = tolerance(scale);
    const PairDistance& g = got.minimum;
    const PairDistance& e = ref.minimum;
    EXPECT_NEAR(std::abs(g.distance), (g.point_b - g.point_a).norm(), tol) << what;
    if (exact()) {
      EXPECT_NEAR(g.distance, e.distance, tol) << what;
      // The same pair, unless another pair ties within the tolerance.
      if (g.a.link != e.a.link || g.b.link != e.b.link) {
        bool tie = false;
        for (const PairDistance& p : all.pairs)
          tie |= p.a.link == g.a.link && p.b.link == g.b.link && std::abs(p.distance - e.distance) <= tol;
        EXPECT_TRUE(tie) << what << ": pair " << g.name_a << "/" << g.name_b << " vs " << e.name_a << "/"
                         << e.name_b;
      } else if (e.normal_defined && e.distance > 1e-6 * scale) {
        EXPECT_LE((g.point_a - e.point_a).norm(), 1e-9 * scale) << what;
        EXPECT_LE((g.point_b - e.point_b).norm(), 1e-9 * scale) << what;
        EXPECT_NEAR(g.s, e.s, 1e-6) << what;
        EXPECT_NEAR(g.t, e.t, 1e-6) << what;
      }
    } else {
      double lower = std::numeric_limits<double>::infinity();
      for (const PairDistance& p : all.pairs)
        lower = std::min(lower, p.distance - slack(*backend_, h, p.a.link) - slack(*backend_, r, p.b.link));
      // Separations are never overestimated, and an overlap is always reported as one (its
      // depth is the deepest sphere pair's, which may be shallower than the capsules').
      EXPECT_LE(g.distance, std::max(e.distance, 0.0) + tol) << what << ": sphere set must be conservative";
      EXPECT_GE(g.distance, lower - tol) << what << ": below the covering bound";
    }
  }

  std::unique_ptr<ProximityBackend> backend_;
  std::unique_ptr<ProximityBackend> reference_;
  Accuracy accuracy_;
};

TEST_P(BackendSuite, NameIsTheRegistryName) { EXPECT_EQ(backend_->name(), GetParam()); }

TEST_P(BackendSuite, PeerCases) {
  for (const PeerCase& c : testing::peerCases()) {
    for (bool swapped : {false, true}) {
      auto b = makeBackend(GetParam());
      const std::array<std::string, 1> la{"a"}, lb{"b"};
      const ActorId x = b->addActor("x", la), y = b->addActor("y", lb);
      const Capsule& first = swapped ? c.b : c.a;
      const Capsule& second = swapped ? c.a : c.b;
      b->updateActor(x, std::span(&first, 1));
      b->updateActor(y, std::span(&second, 1));
      DistanceResult res;
      b->distance(x, y, {}, res);
      const std::string what = c.id + (swapped ? " (swapped)" : "");
      ASSERT_TRUE(res.found) << what;
      const double scale = testing::caseScale(c.a, c.b);
      // The published values carry 12 to 15 significant digits.
      const double tol = tolerance(scale) + 1e-12 * scale;
      const PairDistance& p = res.minimum;
      EXPECT_EQ(res.pair_tests > 0, true) << what;
      EXPECT_TRUE(std::isfinite(p.distance) && p.point_a.allFinite() && p.point_b.allFinite()) << what;
      EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12) << what;
      EXPECT_NEAR(std::abs(p.distance), (p.point_b - p.point_a).norm(), tol) << what;
      if (exact()) {
        EXPECT_NEAR(p.distance, c.distance, tol) << what;
        if (c.unique_witnesses) {
          const Eigen::Vector3d& wa = swapped ? c.point_b : c.point_a;
          const Eigen::Vector3d& wb = swapped ? c.point_a : c.point_b;
          EXPECT_LE((p.point_a - wa).norm(), 1e-9 * scale) << what;
          EXPECT_LE((p.point_b - wb).norm(), 1e-9 * scale) << what;
        }
      } else {
        const double bound = slack(*b, x, 0) + slack(*b, y, 0);
        EXPECT_LE(p.distance, std::max(c.distance, 0.0) + tol) << what;
        EXPECT_GE(p.distance, c.distance - bound - tol) << what;
        if (bound == 0.0 && c.unique_witnesses) {  // two spheres: the covering is exact
          const Eigen::Vector3d& wa = swapped ? c.point_b : c.point_a;
          EXPECT_LE((p.point_a - wa).norm(), 1e-9 * scale) << what;
        }
      }
    }
  }
}

TEST_P(BackendSuite, RandomHumanRobotScenesAgreeWithAnalytic) {
  ActorId h = 0, r = 0;
  addHumanRobot(h, r);
  std::mt19937_64 rng(2024);
  for (int frame = 0; frame < 150; ++frame) {
    const HumanRobotFrame f = testing::randomHumanRobotFrame(rng);
    update(h, r, f);
    expectMinimumMatches(h, r, frameScale(f), "frame " + std::to_string(frame));
  }
}

TEST_P(BackendSuite, PerPairAndPerLinkQueries) {
  ActorId h = 0, r = 0;
  addHumanRobot(h, r);
  std::mt19937_64 rng(99);
  for (int frame = 0; frame < 20; ++frame) {
    const HumanRobotFrame f = testing::randomHumanRobotFrame(rng);
    update(h, r, f);
    const double tol = tolerance(frameScale(f));
    for (const double max_d : {std::numeric_limits<double>::infinity(), 0.4}) {
      DistanceResult got, ref;
      backend_->distance(h, r, {QueryType::PerPair, max_d}, got);
      reference_->distance(h, r, {QueryType::PerPair, max_d}, ref);
      for (const PairDistance& p : got.pairs) EXPECT_LE(p.distance, max_d);
      if (exact()) {
        ASSERT_EQ(got.pairs.size(), ref.pairs.size()) << "frame " << frame;
      } else if (std::isinf(max_d)) {
        ASSERT_EQ(got.pairs.size(), 144u);
      } else {
        EXPECT_GE(got.pairs.size(), ref.pairs.size());  // sphere sets are never farther
      }
      for (const PairDistance& e : ref.pairs) {
        const auto it = std::find_if(got.pairs.begin(), got.pairs.end(), [&](const PairDistance& p) {
          return p.a.link == e.a.link && p.b.link == e.b.link;
        });
        ASSERT_NE(it, got.pairs.end()) << e.name_a << "/" << e.name_b;
        if (exact()) {
          EXPECT_NEAR(it->distance, e.distance, tol);
        } else {
          EXPECT_LE(it->distance, std::max(e.distance, 0.0) + tol);
          EXPECT_GE(it->distance, e.distance - slack(*backend_, h, e.a.link) - slack(*backend_, r, e.b.link) - tol);
        }
      }
    }
    DistanceResult got, ref;
    backend_->distance(h, r, {QueryType::PerLink}, got);
    reference_->distance(h, r, {QueryType::PerLink}, ref);
    ASSERT_EQ(got.pairs.size(), 18u);
    ASSERT_EQ(ref.pairs.size(), 18u);
    for (std::size_t i = 0; i < 18; ++i) {
      EXPECT_EQ(got.pairs[i].a.link, ref.pairs[i].a.link);
      if (exact()) {
        EXPECT_NEAR(got.pairs[i].distance, ref.pairs[i].distance, tol);
      } else {
        EXPECT_LE(got.pairs[i].distance, std::max(ref.pairs[i].distance, 0.0) + tol);
      }
    }
  }
}

TEST_P(BackendSuite, RandomOverlappingPairs) {
  // Random capsules in a unit cube: many overlap, some cross; one link per actor.
  const std::array<std::string, 1> la{"a"}, lb{"b"};
  const ActorId x = backend_->addActor("x", la), y = backend_->addActor("y", lb);
  ASSERT_EQ(reference_->addActor("x", la), x);
  ASSERT_EQ(reference_->addActor("y", lb), y);
  std::mt19937_64 rng(5);
  int overlapping = 0;
  for (int i = 0; i < 1500; ++i) {
    auto [a, b] = testing::randomCapsulePair(rng);
    if (i % 10 == 0) b.b = b.a;  // a sphere
    if (i % 15 == 0) a.b = a.a;
    backend_->updateActor(x, std::span(&a, 1));
    backend_->updateActor(y, std::span(&b, 1));
    reference_->updateActor(x, std::span(&a, 1));
    reference_->updateActor(y, std::span(&b, 1));
    DistanceResult ref;
    reference_->distance(x, y, {}, ref);
    overlapping += ref.minimum.distance < 0.0;
    expectMinimumMatches(x, y, 1.0, "pair " + std::to_string(i));
  }
  EXPECT_GT(overlapping, 10);
}

TEST_P(BackendSuite, DisabledLinksTakeNoPart) {
  ActorId h = 0, r = 0;
  addHumanRobot(h, r);
  std::mt19937_64 rng(11);
  const HumanRobotFrame f = testing::randomHumanRobotFrame(rng);
  update(h, r, f);
  DistanceResult first;
  backend_->distance(h, r, {}, first);
  ASSERT_TRUE(first.found);
  // Disable the closest human link in both: the answer moves to another pair.
  for (ProximityBackend* b : {backend_.get(), reference_.get()}) b->setLinkEnabled(h, first.minimum.a.link, false);
  DistanceResult second;
  backend_->distance(h, r, {}, second);
  ASSERT_TRUE(second.found);
  EXPECT_NE(second.minimum.a.link, first.minimum.a.link);
  EXPECT_GE(second.minimum.distance, first.minimum.distance);
  expectMinimumMatches(h, r, frameScale(f), "one link disabled");
  DistanceResult per_pair;
  backend_->distance(h, r, {QueryType::PerPair}, per_pair);
  for (const PairDistance& p : per_pair.pairs) EXPECT_NE(p.a.link, first.minimum.a.link);
  // Every robot link disabled: nothing to report.
  for (std::uint32_t j = 0; j < 8; ++j) backend_->setLinkEnabled(r, j, false);
  DistanceResult none;
  backend_->distance(h, r, {}, none);
  EXPECT_FALSE(none.found);
  EXPECT_EQ(none.pair_tests, 0u);
  // Enabled again: the first answer comes back.
  for (std::uint32_t j = 0; j < 8; ++j) backend_->setLinkEnabled(r, j, true);
  backend_->setLinkEnabled(h, first.minimum.a.link, true);
  DistanceResult again;
  backend_->distance(h, r, {}, again);
  EXPECT_EQ(again.minimum.distance, first.minimum.distance);
}

TEST_P(BackendSuite, RemovedAndReRegisteredActors) {
  ActorId h = 0, r = 0;
  addHumanRobot(h, r);
  std::mt19937_64 rng(12);
  const HumanRobotFrame f = testing::randomHumanRobotFrame(rng);
  update(h, r, f);
  DistanceResult before;
  backend_->distance(h, r, {}, before);
  // Link names are valid while their actor is registered: keep a copy across the removal.
  const std::string before_name_b(before.minimum.name_b);
  backend_->removeActor(r);
  EXPECT_FALSE(backend_->hasActor(r));
  DistanceResult res;
  EXPECT_THROW(backend_->distance(h, r, {}, res), InputError);
  EXPECT_THROW(backend_->updateActor(r, f.robot), InputError);
  const ActorId r2 = backend_->addActor("robot", kRobot);
  EXPECT_NE(r2, r);
  backend_->updateActor(r2, f.robot);
  DistanceResult after;
  backend_->distance(h, r2, {}, after);
  ASSERT_TRUE(after.found);
  EXPECT_EQ(after.minimum.distance, before.minimum.distance);
  EXPECT_EQ(after.minimum.b.actor, r2);
  EXPECT_EQ(after.minimum.name_b, before_name_b);
  // Removing the human too and adding both back in the other order still works.
  backend_->removeActor(h);
  const ActorId h2 = backend_->addActor("human", kHuman);
  backend_->updateActor(h2, f.human);
  backend_->distance(r2, h2, {}, after);
  EXPECT_NEAR(after.minimum.distance, before.minimum.distance, 1e-12);
}

TEST_P(BackendSuite, EmptyAndUnupdatedActors) {
  const ActorId empty = backend_->addActor("empty", std::span<const std::string>{});
  const ActorId robot = backend_->addActor("robot", kRobot);
  DistanceResult res;
  res.found = true;
  backend_->distance(empty, robot, {}, res);
  EXPECT_FALSE(res.found);
  EXPECT_EQ(res.pair_tests, 0u);
  backend_->distance(robot, empty, {QueryType::PerLink}, res);
  EXPECT_FALSE(res.found);
  EXPECT_TRUE(res.pairs.empty());
  // Never updated: every capsule is a point at the origin, all at distance 0.
  const ActorId human = backend_->addActor("human", kHuman);
  backend_->distance(human, robot, {}, res);
  ASSERT_TRUE(res.found);
  EXPECT_EQ(res.minimum.distance, 0.0);
  EXPECT_FALSE(res.minimum.normal_defined);
}

TEST_P(BackendSuite, UnknownNamesAndBadInput) {
  const ActorId robot = backend_->addActor("robot", kRobot);
  EXPECT_THROW(backend_->actorId("nobody"), InputError);
  EXPECT_THROW(backend_->addActor("robot", kRobot), InputError);
  DistanceResult res;
  EXPECT_THROW(backend_->distance(robot, 77, {}, res), InputError);
  EXPECT_THROW(backend_->distance(robot, robot, {}, res), InputError);
  std::vector<Capsule> bad(8);
  bad[3].a.x() = std::nan("");
  EXPECT_THROW(backend_->updateActor(robot, bad), InputError);
  bad[3].a.x() = 0.0;
  bad[5].radius = -1.0;
  EXPECT_THROW(backend_->updateActor(robot, bad), InputError);
  try {
    makeBackend(GetParam() + "_nope");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam()), std::string::npos) << e.what();
  }
}

TEST_P(BackendSuite, MaxDistanceCulls) {
  ActorId h = 0, r = 0;
  addHumanRobot(h, r);
  std::mt19937_64 rng(13);
  const HumanRobotFrame f = testing::randomHumanRobotFrame(rng);
  update(h, r, f);
  DistanceResult all;
  backend_->distance(h, r, {}, all);
  ASSERT_TRUE(all.found);
  DistanceResult culled;
  backend_->distance(h, r, {QueryType::Minimum, all.minimum.distance - 1e-3}, culled);
  EXPECT_FALSE(culled.found);
  backend_->distance(h, r, {QueryType::Minimum, all.minimum.distance}, culled);
  ASSERT_TRUE(culled.found);
  EXPECT_EQ(culled.minimum.distance, all.minimum.distance);
}

TEST_P(BackendSuite, CloneIsIndependent) {
  ActorId h = 0, r = 0;
  addHumanRobot(h, r);
  std::mt19937_64 rng(14);
  const HumanRobotFrame f1 = testing::randomHumanRobotFrame(rng), f2 = testing::randomHumanRobotFrame(rng);
  update(h, r, f1);
  auto copy = backend_->clone();
  EXPECT_EQ(copy->name(), backend_->name());
  DistanceResult a, b;
  backend_->distance(h, r, {}, a);
  copy->distance(h, r, {}, b);
  EXPECT_EQ(a.minimum.distance, b.minimum.distance);
  copy->updateActor(h, f2.human);
  copy->updateActor(r, f2.robot);
  DistanceResult a2;
  backend_->distance(h, r, {}, a2);
  EXPECT_EQ(a2.minimum.distance, a.minimum.distance);
  copy.reset();  // destroying the clone leaves the original intact
  backend_->distance(h, r, {}, a2);
  EXPECT_EQ(a2.minimum.distance, a.minimum.distance);
}

TEST_P(BackendSuite, CountsPairTests) {
  ActorId h = 0, r = 0;
  addHumanRobot(h, r);
  std::mt19937_64 rng(15);
  update(h, r, testing::randomHumanRobotFrame(rng));
  DistanceResult res;
  backend_->distance(h, r, {}, res);
  EXPECT_GT(res.pair_tests, 0u);
  if (GetParam() == "fcl") {
    EXPECT_EQ(res.pair_tests, 144u);
  }
  if (GetParam() == "fcl_broadphase") {
    EXPECT_LE(res.pair_tests, 144u);
  }
  // Every primitive pair is a candidate when every pair is asked for.
  const std::size_t all = backend_->primitiveCount(h) * backend_->primitiveCount(r);
  backend_->distance(h, r, {QueryType::PerPair}, res);
  EXPECT_EQ(res.pair_tests, all);
  const std::size_t expected = GetParam() == "bullet_2380" ? 2380u
                               : GetParam() == "bullet_1886" ? 1886u
                               : GetParam() == "bullet"      ? 18u * 8u * 16u
                                                             : 144u;
  EXPECT_EQ(all, expected);
  EXPECT_THROW(backend_->primitiveCount(77), InputError);
  EXPECT_THROW(backend_->linkSlack(h, 18), InputError);
}

// The registry's documented table (hriprox/backends.hpp) is each backend's contract.
TEST_P(BackendSuite, AccuracyIsTheRegistryTable) {
  const std::map<std::string, Accuracy> table{
      {"analytic", Accuracy::exact(1e-14)},           {"fcl", Accuracy::exact(1e-12, 2e-8)},
      {"fcl_broadphase", Accuracy::exact(1e-12, 2e-8)}, {"bullet", Accuracy::conservative(1e-12)},
      {"bullet_2380", Accuracy::conservative(1e-12)},   {"bullet_1886", Accuracy::conservative(1e-12)}};
  ASSERT_TRUE(table.contains(GetParam())) << "a backend missing from the table";
  const Accuracy& expected = table.at(GetParam());
  const bool sphere_set = !expected.isExact();
  EXPECT_EQ(accuracy_.kind, expected.kind);
  EXPECT_EQ(accuracy_.relative, expected.relative);
  EXPECT_EQ(accuracy_.absolute, expected.absolute);
  ActorId h = 0, r = 0;
  addHumanRobot(h, r);
  std::mt19937_64 rng(16);
  update(h, r, testing::randomHumanRobotFrame(rng));
  for (std::uint32_t l = 0; l < 8; ++l) {
    const double s = backend_->linkSlack(r, l);
    if (sphere_set) {
      EXPECT_GT(s, 0.0);  // every robot link has a core length > 0: its spheres reach out
    } else {
      EXPECT_EQ(s, 0.0);
    }
  }
}

std::string paramName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

INSTANTIATE_TEST_SUITE_P(AllBackends, BackendSuite, ::testing::ValuesIn(backendNames()), paramName);

}  // namespace
}  // namespace hriprox
