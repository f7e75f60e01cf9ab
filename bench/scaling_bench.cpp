// Cost growth with the number of actors: Scene<N>x<N> is the spread workcell with N humans and
// N arms (N from 1 to 20), each frame updating every actor and then, for each arm, its minimum
// to the humans (each query bounded by the best so far for that arm). Counters: actor pairs
// (N²), pair tests per frame. tools/plots/scaling.py fits the exponent and draws the log–log
// plot from a JSON run of these.
#include <benchmark/benchmark.h>

#include "analytic/workcell_scenes.hpp"
#include "hriprox/backends.hpp"

namespace {

using namespace hriprox;

constexpr int kFrames = 64;

// prefix + number by appending: GCC 12 warns (-Wrestrict, a false positive) on string + string&&.
std::string numbered(char prefix, int i) {
  std::string s(1, prefix);
  s += std::to_string(i);
  return s;
}

std::vector<std::string> names(char prefix, int n) {
  std::vector<std::string> v;
  for (int i = 0; i < n; ++i) v.push_back(numbered(prefix, i));
  return v;
}

void ScaleScene(benchmark::State& state, const std::string& backend_name) {
  const int n = static_cast<int>(state.range(0));
  const testing::Workcell cell(n, n, testing::Layout::Spread, 9);
  std::vector<testing::WorkcellFrame> frames;
  for (int i = 0; i < kFrames; ++i) frames.push_back(cell.frame(i));
  auto backend = makeBackend(backend_name);
  std::vector<ActorId> humans, robots;
  for (int i = 0; i < n; ++i) humans.push_back(backend->addActor(numbered('H', i), names('h', 18)));
  for (int i = 0; i < n; ++i) robots.push_back(backend->addActor(numbered('R', i), names('r', 8)));
  DistanceResult result;
  std::size_t k = 0, tests = 0;
  double checksum = 0.0;
  for (auto _ : state) {
    const testing::WorkcellFrame& f = frames[k++ % kFrames];
    for (std::size_t i = 0; i < humans.size(); ++i) backend->updateActor(humans[i], f.humans[i]);
    for (std::size_t i = 0; i < robots.size(); ++i) backend->updateActor(robots[i], f.robots[i]);
    for (ActorId r : robots) {
      DistanceRequest request;
      for (ActorId h : humans) {
        backend->distance(h, r, request, result);
        tests += result.pair_tests;
        if (result.found) request.max_distance = result.minimum.distance;
      }
      checksum += request.max_distance;
    }
    benchmark::DoNotOptimize(checksum);
  }
  state.counters["actor_pairs"] = static_cast<double>(n) * n;
  state.counters["pair_tests"] = benchmark::Counter(static_cast<double>(tests) / static_cast<double>(state.iterations()));
}

const bool registered = [] {
  for (const std::string name : {"analytic", "analytic_bruteforce", "fcl_broadphase"})
    benchmark::RegisterBenchmark(("ScaleScene/" + name).c_str(), ScaleScene, name)
        ->Arg(1)->Arg(2)->Arg(3)->Arg(5)->Arg(7)->Arg(10)->Arg(14)->Arg(20);
  return true;
}();

}  // namespace
