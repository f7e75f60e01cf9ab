// The whole per-frame algorithm of the paper (Fig. 3) for one human (18 bones) and one PA-10
// (8 bones): rate estimators, forward kinematics, velocity propagation, dynamic radii, then
// the 144 capsule pair tests and their minimum on a backend. The paper reports 0.0625 s per
// frame for this on a Core 2. The motion is synthetic, smooth and periodic over 1000 frames
// of 10 ms (every coordinate a sinusoid of its own whole number of cycles), so the series
// never jumps and the estimators' windows stay as they would on a live stream. The
// "Recorded" variant drives the human with real capture (Boxing_Toes.bvh on gypsy18).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include <filesystem>
#include <string>
#include <vector>

#include "hriprox/actor_tracker.hpp"
#include "hriprox/backends.hpp"
#include "hriprox/io/bvh.hpp"
#include "hriprox/io/bvh_mapping.hpp"
#include "hriprox/io/model_file.hpp"
#include "support/test_skeletons.hpp"

namespace {

using namespace hriprox;

constexpr int kFrames = 1000;
constexpr double kPeriod = 0.01;

struct Recording {
  std::vector<std::vector<double>> q;  // per frame
};

Recording periodicMotion(const Skeleton& s, double angle_amplitude, double linear_amplitude, int seed) {
  Recording r;
  const double total = kFrames * kPeriod;
  const std::size_t n = s.coordinateCount();
  for (int k = 0; k < kFrames; ++k) {
    std::vector<double> q(n);
    const double t = k * kPeriod;
    for (std::size_t i = 0; i < n; ++i) {
      const double cycles = 1.0 + static_cast<double>((i * 7 + static_cast<std::size_t>(seed)) % 8);  // 0.1–0.8 Hz
      const double amplitude = s.coordinates()[i].angular ? angle_amplitude : linear_amplitude;
      q[i] = amplitude * std::sin(2 * std::numbers::pi * cycles * t / total + static_cast<double>(i));
    }
    r.q.push_back(std::move(q));
  }
  return r;
}

std::vector<std::string> boneNames(const Skeleton& s) {
  std::vector<std::string> names;
  for (const Bone& b : s.bones()) names.push_back(b.name);
  return names;
}

struct Scene {
  std::shared_ptr<const Skeleton> human = hriprox::testing::humanModel();
  std::shared_ptr<const Skeleton> robot = hriprox::testing::pa10Model();
  Recording human_motion = periodicMotion(*human, 0.4, 0.1, 3);
  Recording robot_motion = periodicMotion(*robot, 0.8, 0.0, 5);
  // The human's actor frame is Y up: stand it 0.9 m in front of the robot in the Z-up world.
  Eigen::Isometry3d human_base = [] {
    Eigen::Isometry3d b = Eigen::Isometry3d::Identity();
    b.translation() = Eigen::Vector3d(0.9, 0.0, 0.0);
    b.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    return b;
  }();
};

const Scene& scene() {
  static const Scene s;
  return s;
}

const std::string kBvh = std::string(HRIPROX_SHARED_DATA) + "/bvh-assimp/Boxing_Toes.bvh";
const std::string kBvhMap = std::string(HRIPROX_SOURCE_DIR) + "/models/bvh/boxing_toes.yaml";
const std::string kHumanModel = std::string(HRIPROX_SOURCE_DIR) + "/models/human/gypsy18.yaml";

// The scene with the human replaced by the capture, its first hips position put where the
// synthetic human stands (loaded on first use only).
const Scene& recordedScene() {
  static const Scene s = [] {
    Scene sc;
    const io::MappedMotion m = io::mapBvhToModel(io::readBvh(kBvh), io::loadSkeleton(kHumanModel),
                                                 io::readBvhMapping(kBvhMap));
    sc.human = std::make_shared<const Skeleton>(m.skeleton);
    sc.human_motion.q.clear();
    for (std::size_t k = 0; k < m.frame_count; ++k) {
      const auto f = m.frame(k);
      sc.human_motion.q.emplace_back(f.begin(), f.end());
    }
    const auto& first = sc.human_motion.q.front();  // free root: position x, y, z first (Y up)
    sc.human_base.translation() -= sc.human_base.linear() * Eigen::Vector3d(first[0], 0.0, first[2]);
    return sc;
  }();
  return s;
}

// Both trackers only: estimators, FK, velocities and radii of 26 bones.
void PipelineTrackers(benchmark::State& state, RateEstimator estimator) {
  const Scene& sc = scene();
  TrackerOptions o;
  o.estimator = estimator;
  o.radius.period = kPeriod;
  ActorTracker h(sc.human, o), r(sc.robot, o);
  double t = 0.0;
  int k = 0;
  for (auto _ : state) {
    t += kPeriod;
    k = k + 1 == kFrames ? 0 : k + 1;
    h.push(t, sc.human_motion.q[static_cast<std::size_t>(k)], sc.human_base);
    r.push(t, sc.robot_motion.q[static_cast<std::size_t>(k)], Eigen::Isometry3d::Identity());
    benchmark::DoNotOptimize(h.capsules().data());
    benchmark::DoNotOptimize(r.capsules().data());
  }
  state.SetItemsProcessed(state.iterations());
}

// The whole frame: both trackers, both capsule batches into the backend, the minimum.
void Pipeline18x8(benchmark::State& state, const std::string& backend_name, bool recorded) {
  const Scene& sc = recorded ? recordedScene() : scene();
  const int frames = static_cast<int>(sc.human_motion.q.size());
  TrackerOptions o;
  o.radius.period = kPeriod;  // adaptive window, ε = 0.0052, 32 samples, eq. 1 radii
  ActorTracker h(sc.human, o), r(sc.robot, o);
  auto backend = makeBackend(backend_name);
  const ActorId hid = backend->addActor("human", boneNames(*sc.human));
  const ActorId rid = backend->addActor("robot", boneNames(*sc.robot));
  DistanceResult result;
  result.pairs.reserve(256);
  const DistanceRequest request;
  double t = 0.0, min_sum = 0.0;
  int k = 0;
  std::size_t tests = 0;
  for (; k < 64; ++k) {  // warm the estimators' windows
    t += kPeriod;
    h.push(t, sc.human_motion.q[static_cast<std::size_t>(k)], sc.human_base);
    r.push(t, sc.robot_motion.q[static_cast<std::size_t>(k % kFrames)], Eigen::Isometry3d::Identity());
  }
  for (auto _ : state) {
    t += kPeriod;
    k = k + 1 == frames ? 0 : k + 1;
    h.push(t, sc.human_motion.q[static_cast<std::size_t>(k)], sc.human_base);
    r.push(t, sc.robot_motion.q[static_cast<std::size_t>(k % kFrames)], Eigen::Isometry3d::Identity());
    backend->updateActor(hid, h.capsules(), h.surfaceRadii());
    backend->updateActor(rid, r.capsules(), r.surfaceRadii());
    backend->distance(hid, rid, request, result);
    tests += result.pair_tests;
    min_sum += result.minimum.distance;
    benchmark::DoNotOptimize(result.minimum.distance);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["pair_tests"] = benchmark::Counter(static_cast<double>(tests) / n);
  state.counters["mean_min_distance_m"] = benchmark::Counter(min_sum / n);
  state.SetItemsProcessed(state.iterations());
}

const bool registered = [] {
  for (const RateEstimator e : {RateEstimator::FiniteDifference, RateEstimator::AdaptiveWindow,
                                RateEstimator::AdaptiveWindowBestFit})
    benchmark::RegisterBenchmark(("PipelineTrackers/" + std::string(toString(e))).c_str(), PipelineTrackers, e);
  // analytic_bruteforce: all 144 pair tests, as the paper's algorithm runs them.
  std::vector<std::string> names = backendNames();
  names.insert(names.begin() + 1, "analytic_bruteforce");
  for (const std::string& name : names)
    benchmark::RegisterBenchmark(("Pipeline18x8/" + name).c_str(), Pipeline18x8, name, false);
  if (std::filesystem::exists(kBvh) && std::filesystem::exists(kBvhMap))
    benchmark::RegisterBenchmark("Pipeline18x8Recorded/analytic", Pipeline18x8, std::string("analytic"), true);
  return true;
}();

}  // namespace
