// The sphere-set workload of the earlier work next to the capsule backends: every link pair
// (PerPair query, no distance limit), so the Bullet backends test every sphere pair (2380 or
// 1886 per frame) as the earlier systems did, while the capsule backends test 144. Same smooth
// workcell trajectory, frames 20 ms apart, as Frame18x8 (bench/distance_bench.cpp).
#include <benchmark/benchmark.h>

#include "analytic/workcell_scenes.hpp"
#include "hriprox/backends.hpp"
#include "hriprox/testing/random_scenes.hpp"

namespace {

using namespace hriprox;

constexpr int kFrames = 512;

const std::vector<testing::HumanRobotFrame>& trajectory() {
  static const auto v = [] {
    const testing::Workcell cell(1, 1, testing::Layout::Spread, 7);
    std::vector<testing::HumanRobotFrame> out;
    for (int i = 0; i < kFrames; ++i) {
      testing::WorkcellFrame f = cell.frame(i * 2);
      out.push_back({f.humans[0], f.robots[0]});
    }
    return out;
  }();
  return v;
}

void AllPairs18x8(benchmark::State& state, const std::string& name) {
  auto backend = makeBackend(name);
  std::vector<std::string> hl, rl;
  for (int i = 0; i < 18; ++i) hl.push_back(std::string("h").append(std::to_string(i)));
  for (int i = 0; i < 8; ++i) rl.push_back(std::string("r").append(std::to_string(i)));
  const ActorId h = backend->addActor("human", hl);
  const ActorId r = backend->addActor("robot", rl);
  DistanceResult result;
  result.pairs.reserve(256);
  const DistanceRequest request{QueryType::PerPair};
  const auto& f = trajectory();
  std::size_t i = 0, tests = 0;
  for (auto _ : state) {
    const auto& fr = f[i++ % kFrames];
    backend->updateActor(h, fr.human);
    backend->updateActor(r, fr.robot);
    backend->distance(h, r, request, result);
    tests += result.pair_tests;
    benchmark::DoNotOptimize(result.pairs.data());
  }
  state.counters["pair_tests"] = benchmark::Counter(static_cast<double>(tests) / state.iterations());
}

const bool registered = [] {
  for (const std::string& name : backendNames())
    benchmark::RegisterBenchmark(("AllPairs18x8/" + name).c_str(), AllPairs18x8, name);
  return true;
}();

}  // namespace
