// No heap allocation in the per-frame path of any backend once warmed up: updateActor and a
// Minimum / PerLink query per frame. Counts every operator new of this executable (each test
// file is its own executable) and, for Bullet, every btAlignedAlloc (Bullet allocates through
// its own hook, not operator new).
#include <gtest/gtest.h>

#if __has_include("hriprox/bullet/bullet_backend.hpp")
#include <bullet/LinearMath/btAlignedAllocator.h>
#define HRIPROX_TEST_BULLET 1
#endif

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "hriprox/backends.hpp"
#include "support/allocation_counter.hpp"
#include "hriprox/testing/random_scenes.hpp"

static std::atomic<long> g_bullet_allocations{0};

namespace {

#ifdef HRIPROX_TEST_BULLET
void* countingBulletAlloc(size_t size) {
  ++g_allocations;
  ++g_bullet_allocations;
  return std::malloc(size);
}
void bulletFree(void* p) { std::free(p); }
#endif

using namespace hriprox;

class BackendAllocation : public ::testing::TestWithParam<std::string> {};

TEST_P(BackendAllocation, NoneOncePerFramePathIsWarm) {
#ifdef HRIPROX_TEST_BULLET
  btAlignedAllocSetCustom(countingBulletAlloc, bulletFree);
#endif
  auto backend = makeBackend(GetParam());
  std::vector<std::string> human, robot;
  for (int i = 0; i < 18; ++i) human.push_back(std::string("h").append(std::to_string(i)));
  for (int i = 0; i < 8; ++i) robot.push_back(std::string("r").append(std::to_string(i)));
  const ActorId h = backend->addActor("human", human);
  const ActorId r = backend->addActor("robot", robot);
#ifdef HRIPROX_TEST_BULLET
  // The hook sees Bullet's allocations (its world, shapes and objects).
  if (GetParam().starts_with("bullet")) {
    EXPECT_GT(g_bullet_allocations.load(), 100);
  }
#endif
  std::mt19937_64 rng(21);
  std::vector<hriprox::testing::HumanRobotFrame> frames;
  for (int i = 0; i < 64; ++i) frames.push_back(hriprox::testing::randomHumanRobotFrame(rng));
  DistanceResult result;
  const DistanceRequest minimum, per_link{QueryType::PerLink};
  const auto step = [&](const hriprox::testing::HumanRobotFrame& f) {
    backend->updateActor(h, f.human);
    backend->updateActor(r, f.robot);
    backend->distance(h, r, minimum, result);
    backend->distance(h, r, per_link, result);
  };
  for (int pass = 0; pass < 2; ++pass)  // warm up: every buffer reaches its size
    for (const auto& f : frames) step(f);
  const long before = g_allocations.load();
  for (int pass = 0; pass < 3; ++pass)
    for (const auto& f : frames) step(f);
  EXPECT_EQ(g_allocations.load() - before, 0) << GetParam();
  EXPECT_TRUE(result.found);
  backend.reset();
#ifdef HRIPROX_TEST_BULLET
  btAlignedAllocSetCustom(nullptr, nullptr);
#endif
}

std::string paramName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

INSTANTIATE_TEST_SUITE_P(AllBackends, BackendAllocation, ::testing::ValuesIn(backendNames()), paramName);

}  // namespace

// The counter itself: a heap allocation of this executable is seen.
TEST(AllocationCounter, SeesAnAllocation) {
  const long before = g_allocations.load();
  auto* volatile p = new int(7);
  EXPECT_EQ(g_allocations.load() - before, 1);
  delete p;
}
