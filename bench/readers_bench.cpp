// Reading time against input size, N = 10 … 10^4: BVH joints (a chain N deep) and frames, URDF
// links (a chain), model YAML nodes and scenario waypoints. Each reader must be linear; the
// O(N) fit's RMS is in the output, and `tools/bench/report.py readers RESULT.json` fits the
// exponent k of t ~ N^k from the JSON output (the README quotes it). The inputs are generated in memory
// (tests/support/hostile_inputs.hpp), so disk speed does not enter.
#include <benchmark/benchmark.h>

#include <sstream>

#include "hriprox/io/bvh.hpp"
#include "hriprox/io/model_yaml.hpp"
#include "hriprox/io/scenario.hpp"
#include "hriprox/io/urdf.hpp"
#include "support/hostile_inputs.hpp"

namespace {

void readBvhText(benchmark::State& state, const std::string& text) {
  for (auto _ : state) {
    std::istringstream in(text);
    benchmark::DoNotOptimize(hriprox::io::parseBvh(in, "bench.bvh"));
  }
  state.SetComplexityN(state.range(0));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

void BvhJoints(benchmark::State& state) {
  readBvhText(state, hriprox::testing::bvhChain(static_cast<std::size_t>(state.range(0)), 1));
}

void BvhFrames(benchmark::State& state) {
  readBvhText(state, hriprox::testing::bvhChain(21, static_cast<std::size_t>(state.range(0))));
}

void UrdfLinks(benchmark::State& state) {
  const std::string text = hriprox::testing::urdfChain(static_cast<std::size_t>(state.range(0)));
  hriprox::io::UrdfOptions options;
  options.warn = [](const std::string&) {};
  for (auto _ : state) benchmark::DoNotOptimize(hriprox::io::parseUrdf(text, "bench.urdf", options));
  state.SetComplexityN(state.range(0));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

void ModelYamlNodes(benchmark::State& state) {
  const std::string text = hriprox::testing::modelYamlChain(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(hriprox::io::parseModelYaml(text, "bench.yaml"));
  state.SetComplexityN(state.range(0));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

void ScenarioWaypoints(benchmark::State& state) {
  std::string text = "period: 0.01\nduration: 10\nactors:\n  - name: robot\n    model: ../robots/pa10.yaml\n"
                     "    motion:\n      waypoints:\n        points:\n";
  for (std::int64_t i = 0; i < state.range(0); ++i)
    text += "          - {q: {S1: " + std::to_string(0.001 * static_cast<double>(i % 100)) + ", E1: 0.5}, duration: 0.5}\n";
  const std::string dir = std::string(HRIPROX_SOURCE_DIR) + "/models/scenarios";
  for (auto _ : state) benchmark::DoNotOptimize(hriprox::io::parseScenario(text, "bench.yaml", dir));
  state.SetComplexityN(state.range(0));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

#define HRIPROX_READER_BENCH(name) \
  BENCHMARK(name)->RangeMultiplier(10)->Range(10, 10000)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN)

HRIPROX_READER_BENCH(BvhJoints);
HRIPROX_READER_BENCH(BvhFrames);
HRIPROX_READER_BENCH(UrdfLinks);
HRIPROX_READER_BENCH(ModelYamlNodes);
HRIPROX_READER_BENCH(ScenarioWaypoints);

}  // namespace
