// The backend conformance suite (hriprox/testing/backend_conformance.hpp, the same header
// users instantiate for their own backends) on every backend of the registry, each held to
// its own accuracy contract; and what only the registry promises: names, unknown names, the
// documented accuracy table and the pair-test counts of each representation.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <string>
#include <vector>

#include "hriprox/backends.hpp"
#include "hriprox/error.hpp"
#include "hriprox/testing/backend_conformance.hpp"
#include "hriprox/testing/random_scenes.hpp"

namespace hriprox {
namespace {

std::vector<testing::BackendUnderTest> registeredBackends() {
  std::vector<testing::BackendUnderTest> out;
  for (const std::string& name : backendNames())
    out.push_back({name, [name] { return makeBackend(name); }, makeBackend(name)->accuracy()});
  return out;
}

using testing::BackendConformance;
INSTANTIATE_TEST_SUITE_P(Registry, BackendConformance, ::testing::ValuesIn(registeredBackends()),
                         testing::backendTestName);

class RegistryBackend : public ::testing::TestWithParam<std::string> {};

TEST_P(RegistryBackend, NameIsTheRegistryName) {
  EXPECT_EQ(makeBackend(GetParam())->name(), GetParam());
  EXPECT_EQ(makeBackend(GetParam())->clone()->name(), GetParam());
}

TEST_P(RegistryBackend, UnknownNamesListTheKnownOnes) {
  try {
    makeBackend(GetParam() + "_nope");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam()), std::string::npos) << e.what();
  }
}

// The registry's documented table (hriprox/backends.hpp) is each backend's contract.
TEST_P(RegistryBackend, AccuracyIsTheDocumentedTable) {
  const std::map<std::string, Accuracy> table{
      {"analytic", Accuracy::exact(1e-14)},           {"fcl", Accuracy::exact(5e-8, 5e-7)},
      {"fcl_broadphase", Accuracy::exact(5e-8, 5e-7)}, {"fcl_mesh", Accuracy::exact(1e-14)},
      {"bullet", Accuracy::conservative(1e-12)},
      {"bullet_2380", Accuracy::conservative(1e-12)},   {"bullet_1886", Accuracy::conservative(1e-12)}};
  ASSERT_TRUE(table.contains(GetParam())) << "a backend missing from the table";
  const Accuracy& expected = table.at(GetParam());
  const auto backend = makeBackend(GetParam());
  const Accuracy got = backend->accuracy();
  EXPECT_EQ(got.kind, expected.kind);
  EXPECT_EQ(got.relative, expected.relative);
  EXPECT_EQ(got.absolute, expected.absolute);
  // Sphere sets reach beyond every capsule with a core: their slack is the covering excess.
  const std::vector<std::string> links{"a", "b"};
  const ActorId id = backend->addActor("two", links);
  const std::vector<Capsule> capsules{{{0, 0, 0}, {0, 0, 0.3}, 0.05}, {{1, 0, 0}, {1, 0, 0}, 0.05}};
  backend->updateActor(id, capsules);
  if (expected.isExact()) {
    EXPECT_EQ(backend->linkSlack(id, 0), 0.0);
  } else {
    EXPECT_GT(backend->linkSlack(id, 0), 0.0);
  }
  EXPECT_EQ(backend->linkSlack(id, 1), 0.0);  // a sphere is covered exactly by any sphere set
}

// Pair tests of the minimum, and of every pair: all primitive pairs of the representation.
TEST_P(RegistryBackend, CountsPairTests) {
  const std::vector<std::string> human{"hips",         "chest",         "neck",          "head",
                                       "left_collar",  "left_upper_arm", "left_forearm", "left_hand",
                                       "right_collar", "right_upper_arm", "right_forearm", "right_hand",
                                       "left_thigh",   "left_shin",     "left_foot",     "right_thigh",
                                       "right_shin",   "right_foot"};
  const std::vector<std::string> robot{"base", "S1", "S2", "S3", "E1", "E2", "W1", "W2"};
  const auto backend = makeBackend(GetParam());
  const ActorId h = backend->addActor("human", human), r = backend->addActor("robot", robot);
  std::mt19937_64 rng(15);
  const testing::HumanRobotFrame f = testing::randomHumanRobotFrame(rng);
  backend->updateActor(h, f.human);
  backend->updateActor(r, f.robot);
  DistanceResult res;
  backend->distance(h, r, {}, res);
  if (GetParam() == "fcl") {
    EXPECT_EQ(res.pair_tests, 144u);
  }
  if (GetParam() == "fcl_broadphase") {
    EXPECT_LE(res.pair_tests, 144u);
  }
  const std::size_t all = backend->primitiveCount(h) * backend->primitiveCount(r);
  const std::map<std::string, std::size_t> primitive_pairs{{"analytic", 144}, {"fcl", 144},
                                                           {"fcl_broadphase", 144}, {"fcl_mesh", 144}, {"bullet", 18 * 8 * 16},
                                                           {"bullet_2380", 2380}, {"bullet_1886", 1886}};
  ASSERT_TRUE(primitive_pairs.contains(GetParam()));
  EXPECT_EQ(all, primitive_pairs.at(GetParam()));
  backend->distance(h, r, {QueryType::PerPair}, res);
  EXPECT_EQ(res.pair_tests, all);
}

std::string paramName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

INSTANTIATE_TEST_SUITE_P(AllBackends, RegistryBackend, ::testing::ValuesIn(backendNames()), paramName);

}  // namespace
}  // namespace hriprox
