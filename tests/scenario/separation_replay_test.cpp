// Speed and separation monitoring through the whole replay path on the paper's assembly task:
// every frame's threshold is the protective separation distance of the robot's recorded
// speed, the robot stops earlier than with the fixed 0.5 m, only ever further away, and the
// threshold reaches frames.csv.
#include <gtest/gtest.h>

#include <memory>
#include <sstream>

#include "hriprox/backends.hpp"
#include "hriprox/io/scenario.hpp"
#include "hriprox/io/scenario_output.hpp"
#include "hriprox/scenario/replay.hpp"

namespace hriprox::scenario {
namespace {

const std::string kAssembly = std::string(HRIPROX_SOURCE_DIR) + "/models/scenarios/assembly.yaml";

TEST(SeparationReplay, ThresholdIsTheProtectiveDistanceOfTheRobotsSpeed) {
  const std::shared_ptr<Scenario> fixed = io::readScenario(kAssembly);
  auto ssm = std::make_shared<Scenario>(*fixed);
  ssm->monitor.separation = SpeedSeparation{};
  ReplayOptions open_loop;
  open_loop.closed_loop = false;  // the same motion in both runs
  const ReplayResult a = replayScenario(fixed, makeBackend("analytic"), open_loop);
  const ReplayResult b = replayScenario(ssm, makeBackend("analytic"), open_loop);
  ASSERT_EQ(a.frameCount(), b.frameCount());
  double fastest = 0.0;
  for (std::size_t f = 1; f < b.frameCount(); ++f) {
    const MonitorRecord& fa = a.monitor(f, 0);
    const MonitorRecord& fb = b.monitor(f, 0);
    ASSERT_EQ(fa.threshold, 0.5) << f;
    EXPECT_DOUBLE_EQ(fb.threshold, protectiveSeparation(*ssm->monitor.separation, fb.robot_speed)) << f;
    EXPECT_GE(fb.threshold, 0.64) << f;
    // The pair that binds S_p (each robot link's closest pair counts, with its own directed
    // speed) is never closer than the closest pair.
    if (fb.binding_link >= 0) {
      EXPECT_GE(fb.binding_distance, fb.distance) << f;
    }
    fastest = std::max(fastest, fb.robot_speed);
    // Open loop, same distances: whenever the fixed threshold stops for the distance, so does S_p.
    if (fa.reason == Status::TooClose && fa.distance < 0.5) {
      EXPECT_EQ(fb.state, MonitorState::Stop) << f;
    }
  }
  EXPECT_GT(fastest, 0.1);  // the robot does move, so S_p varies
  const auto first = [](const ReplayResult& r) {
    for (const StopInterval& s : stopIntervals(r, 0))
      if (s.reason == Status::TooClose) return s.start;
    return 1e9;
  };
  EXPECT_LT(first(b), first(a));
  std::ostringstream csv;
  io::writeFramesCsv(b, csv);
  const std::string header = csv.str().substr(0, csv.str().find('\n'));
  EXPECT_NE(header.find(",threshold,robot_speed,"), std::string::npos) << header;
}

}  // namespace
}  // namespace hriprox::scenario
