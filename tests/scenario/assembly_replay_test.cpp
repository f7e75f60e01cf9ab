// Replay of the paper's assembly task (models/scenarios/assembly.yaml): robot 1 stops in
// phase 2 and resumes before phase 3, never stops in phases 1 and 3; FCL gives the same
// stops as the analytic backend; the sphere-set backends are conservative.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "hriprox/backends.hpp"
#include "hriprox/io/model_file.hpp"
#include "hriprox/io/scenario.hpp"
#include "hriprox/scenario/replay.hpp"

namespace hriprox::scenario {
namespace {

const std::string kAssembly = std::string(HRIPROX_SOURCE_DIR) + "/models/scenarios/assembly.yaml";

bool hasBackend(const std::string& name) {
  const auto names = backendNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

// Stops caused by the task (not the one-frame warm-up at t = 0).
std::vector<StopInterval> taskStops(const ReplayResult& r) {
  std::vector<StopInterval> out;
  for (const StopInterval& s : stopIntervals(r, 0))
    if (s.reason != Status::WarmingUp) out.push_back(s);
  return out;
}

class AssemblyReplay : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = io::readScenario(kAssembly);
    analytic_ = std::make_unique<ReplayResult>(replayScenario(scenario_, makeBackend("analytic")));
  }
  static void TearDownTestSuite() {
    analytic_.reset();
    scenario_.reset();
  }
  static std::shared_ptr<Scenario> scenario_;
  static std::unique_ptr<ReplayResult> analytic_;
};
std::shared_ptr<Scenario> AssemblyReplay::scenario_;
std::unique_ptr<ReplayResult> AssemblyReplay::analytic_;

TEST_F(AssemblyReplay, RecordsEveryFrame) {
  const ReplayResult& r = *analytic_;
  EXPECT_EQ(r.frameCount(), 2001u);
  EXPECT_EQ(r.monitor_names, std::vector<std::string>{"robot1"});
  EXPECT_EQ(r.link_names.size(), 8u + 8u + 18u);
  EXPECT_EQ(r.radii.size(), r.frameCount() * r.link_names.size());
  for (std::size_t f = 0; f < r.frameCount(); ++f)
    for (std::size_t a = 0; a < r.actor_names.size(); ++a) ASSERT_EQ(r.input(f, a), Status::Ok) << f;
  // Only the first frame is a warm-up stop.
  EXPECT_EQ(r.monitor(0, 0).reason, Status::WarmingUp);
  EXPECT_EQ(r.monitor(1, 0).state, MonitorState::Run);
}

TEST_F(AssemblyReplay, Robot1StopsInPhase2AndResumesBeforePhase3) {
  const std::vector<StopInterval> stops = taskStops(*analytic_);
  ASSERT_FALSE(stops.empty());
  for (const StopInterval& s : stops) {
    EXPECT_EQ(s.reason, Status::TooClose);
    EXPECT_FALSE(s.open);
    EXPECT_GE(s.start, 36.0) << "stop in phase 1 at " << s.start;
    EXPECT_LT(s.end, 68.0) << "still stopped in phase 3 at " << s.end;
  }
  // A real stop (seconds, like the paper's 53–67 s), not a flicker.
  double longest = 0.0;
  for (const StopInterval& s : stops) longest = std::max(longest, s.end - s.start);
  EXPECT_GT(longest, 5.0);
  // While stopped the distance was below the threshold at the stop frame.
  const ReplayResult& r = *analytic_;
  for (const MonitorEvent& e : r.events[0]) {
    if (e.reason == Status::TooClose) {
      EXPECT_LT(e.distance, scenario_->monitor.threshold);
    }
  }
}

TEST_F(AssemblyReplay, NoStopInPhases1And3) {
  const ReplayResult& r = *analytic_;
  for (std::size_t f = 1; f < r.frameCount(); ++f) {
    const double t = r.frames[f].time;
    if (t <= 35.0 || t >= 68.0) {
      ASSERT_EQ(r.monitor(f, 0).state, MonitorState::Run) << "t = " << t;
    }
  }
}

TEST_F(AssemblyReplay, ClosedLoopPausesTheRobotsTrajectory) {
  ReplayEngine engine(scenario_, makeBackend("analytic"));
  const std::size_t robot = static_cast<std::size_t>(scenario_->findActor("robot1"));
  const std::size_t human = static_cast<std::size_t>(scenario_->findActor("human"));
  double stopped = 0.0;
  while (!engine.done()) {
    const double before = engine.motionTime(robot);
    engine.step();
    const bool stop = engine.monitor(0).state() == MonitorState::Stop;
    if (stop) {
      stopped += scenario_->period;
      EXPECT_EQ(engine.motionTime(robot), before);  // holds where it stopped
    } else {
      EXPECT_NEAR(engine.motionTime(robot), before + scenario_->period, 1e-12);
    }
  }
  const double end = static_cast<double>(engine.frameCount()) * scenario_->period;
  EXPECT_NEAR(engine.motionTime(robot), end - stopped, 1e-6);
  EXPECT_NEAR(engine.motionTime(human), end, 1e-6);  // humans are not paused
  EXPECT_GT(stopped, 5.0);
}

TEST_F(AssemblyReplay, FclGivesTheSameStopIntervals) {
  for (const char* name : {"fcl", "fcl_broadphase"}) {
    if (!hasBackend(name)) continue;
    const ReplayResult r = replayScenario(scenario_, makeBackend(name));
    const auto a = stopIntervals(*analytic_, 0);
    const auto b = stopIntervals(r, 0);
    ASSERT_EQ(a.size(), b.size()) << name;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].start, b[i].start) << name;
      EXPECT_EQ(a[i].end, b[i].end) << name;
    }
    EXPECT_NEAR(minimumDistance(r), minimumDistance(*analytic_), 1e-9) << name;
  }
  if (!hasBackend("fcl")) GTEST_SKIP() << "built without FCL";
}

TEST_F(AssemblyReplay, SphereSetStopsContainTheAnalyticOnes) {
  // Open loop, no minimum stop time: the robot follows the same path for both backends, so
  // a covering of each capsule (distances never larger) must stop at least whenever the
  // exact capsules do. (Closed loop the two robots move differently once their stops differ.)
  auto sc = std::make_shared<Scenario>(*scenario_);
  sc->monitor.min_stop_time = 0.0;
  ReplayOptions open;
  open.closed_loop = false;
  open.record_radii = false;
  const ReplayResult exact = replayScenario(sc, makeBackend("analytic"), open);
  ASSERT_FALSE(taskStops(exact).empty());
  int tested = 0;
  for (const char* name : {"bullet", "bullet_2380", "bullet_1886"}) {
    if (!hasBackend(name)) continue;
    ++tested;
    const ReplayResult spheres = replayScenario(sc, makeBackend(name), open);
    ASSERT_EQ(spheres.frameCount(), exact.frameCount());
    for (std::size_t f = 0; f < exact.frameCount(); ++f) {
      ASSERT_LE(spheres.monitor(f, 0).distance, exact.monitor(f, 0).distance + 1e-9) << name << " frame " << f;
      if (exact.monitor(f, 0).state == MonitorState::Stop) {
        ASSERT_EQ(spheres.monitor(f, 0).state, MonitorState::Stop) << name << " t = " << exact.frames[f].time;
      }
    }
    for (const StopInterval& s : taskStops(exact)) {
      bool inside = false;
      for (const StopInterval& o : taskStops(spheres)) inside = inside || (o.start <= s.start && s.end <= o.end);
      EXPECT_TRUE(inside) << name << ": analytic stop " << s.start << "-" << s.end;
    }
  }
  if (tested == 0) GTEST_SKIP() << "built without Bullet";
}

// The README's demo figures (analytic, closed loop), with the PA-10's capsules fitted to its
// link meshes (pa10.yaml) and with the earlier bone-bound ones (pa10_bone_bound.yaml).
TEST_F(AssemblyReplay, DemoStopsWithFittedAndBoneBoundCapsules) {
  struct Expected {
    std::vector<std::pair<double, double>> stops;  // s, to the frame
    double min_distance;                           // m, to 5e-4
    double at;                                     // s
  };
  const auto check = [](const ReplayResult& r, const Expected& e) {
    const std::vector<StopInterval> stops = taskStops(r);
    ASSERT_EQ(stops.size(), e.stops.size());
    for (std::size_t k = 0; k < stops.size(); ++k) {
      EXPECT_NEAR(stops[k].start, e.stops[k].first, 1e-6) << k;
      EXPECT_NEAR(stops[k].end, e.stops[k].second, 1e-6) << k;
    }
    double best = INFINITY, at = 0.0;
    for (std::size_t f = 0; f < r.frameCount(); ++f)
      if (r.monitor(f, 0).distance < best) {
        best = r.monitor(f, 0).distance;
        at = r.frames[f].time;
      }
    EXPECT_NEAR(best, e.min_distance, 5e-4);
    EXPECT_NEAR(at, e.at, 1e-6);
  };
  check(*analytic_, {{{56.70, 58.35}, {58.70, 60.35}, {60.70, 66.35}}, 0.485, 62.70});
  auto bone_bound = std::make_shared<Scenario>(*scenario_);
  const auto arm = std::make_shared<const Skeleton>(
      io::loadSkeleton(std::string(HRIPROX_SOURCE_DIR) + "/models/robots/pa10_bone_bound.yaml"));
  for (ActorSpec& a : bone_bound->actors)
    if (a.kind == ActorKind::Robot) a.skeleton = arm;
  check(replayScenario(bone_bound, makeBackend("analytic")), {{{52.90, 66.20}}, 0.488, 52.90});
  // The README's reason: W1's capsule is 0.149 m in radius bone-bound, 0.057 m fitted.
  const auto w1_radius = [](const Skeleton& s) { return s.bones()[static_cast<std::size_t>(s.findBone("W1"))].surface_radius; };
  EXPECT_NEAR(w1_radius(*arm), 0.149, 0.0005);
  EXPECT_NEAR(w1_radius(io::loadSkeleton(std::string(HRIPROX_SOURCE_DIR) + "/models/robots/pa10.yaml")), 0.057,
              0.0005);
}

}  // namespace
}  // namespace hriprox::scenario
