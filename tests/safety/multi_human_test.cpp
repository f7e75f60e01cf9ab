// Checks with two and three humans on the replay path: one human faults (NaN, lost frames, no
// distance, a NaN distance listed before a finite one) while the others are far, and nothing
// masks it; when none faults, the nearest human decides, as with that human alone.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "hriprox/backends.hpp"
#include "hriprox/io/scenario.hpp"
#include "hriprox/scenario/replay.hpp"
#include "support/scripted_backend.hpp"

namespace hriprox::scenario {
namespace {

const std::string kCrossing = std::string(HRIPROX_SOURCE_DIR) + "/models/scenarios/crossing.yaml";

// crossing.yaml plus `extra` standing humans 14 m and more away; the check lists them
// around the walking human: [far0, human, far1] for extra = 2, [far0, human] for extra = 1.
std::shared_ptr<Scenario> withFarHumans(std::size_t extra) {
  auto sc = io::readScenario(kCrossing);
  const std::size_t walker = static_cast<std::size_t>(sc->findActor("human"));
  std::vector<std::size_t> humans;
  for (std::size_t k = 0; k < extra; ++k) {
    ActorSpec far = sc->actors[walker];
    far.name = "far" + std::to_string(k);
    far.root_path = RootPath{};
    far.base = Eigen::Translation3d(10.0 + 3.0 * static_cast<double>(k), 10.0, 0.0) * far.base;
    sc->actors.push_back(far);
    humans.push_back(sc->actors.size() - 1);
  }
  std::vector<std::size_t> order;
  if (extra > 0) order.push_back(humans[0]);
  order.push_back(walker);
  for (std::size_t k = 1; k < extra; ++k) order.push_back(humans[k]);
  sc->checks[0].humans = order;
  return sc;
}

ReplayResult run(std::shared_ptr<Scenario> sc, std::function<void(MeasuredFrame&)> inject = {},
                 std::unique_ptr<ProximityBackend> backend = nullptr) {
  ReplayOptions o;
  o.inject = std::move(inject);
  return replayScenario(std::move(sc), backend ? std::move(backend) : makeBackend("analytic"), o);
}

TEST(MultiHuman, TheNearestHumanDecidesAsIfAlone) {
  const ReplayResult alone = run(withFarHumans(0));
  for (const std::size_t extra : {1u, 2u}) {
    const ReplayResult r = run(withFarHumans(extra));
    ASSERT_EQ(r.frameCount(), alone.frameCount());
    for (std::size_t f = 0; f < r.frameCount(); ++f) {
      ASSERT_EQ(r.monitor(f, 0).state, alone.monitor(f, 0).state) << f;
      ASSERT_EQ(r.monitor(f, 0).reason, alone.monitor(f, 0).reason) << f;
      ASSERT_DOUBLE_EQ(r.monitor(f, 0).distance, alone.monitor(f, 0).distance) << f;
      ASSERT_EQ(r.link_names[static_cast<std::size_t>(r.monitor(f, 0).link_b)].rfind("human/", 0), 0u) << f;
    }
  }
}

TEST(MultiHuman, OneFaultyHumanStopsTheRobotWhileTheOthersAreFar) {
  for (const std::size_t extra : {1u, 2u}) {
    auto sc = withFarHumans(extra);
    const std::size_t far0 = static_cast<std::size_t>(sc->findActor("far0"));
    const std::size_t walker = static_cast<std::size_t>(sc->findActor("human"));
    const ReplayResult r = run(sc, [&](MeasuredFrame& m) {
      if (m.actor == far0 && m.frame == 10) m.q[4] = std::numeric_limits<double>::quiet_NaN();
      if (m.actor == far0 && m.frame >= 20 && m.frame <= 21) m.drop = true;
      if (m.actor == walker && m.frame == 30) m.q[2] = std::numeric_limits<double>::infinity();
    });
    EXPECT_EQ(r.monitor(9, 0).state, MonitorState::Run) << extra;
    EXPECT_EQ(r.monitor(10, 0).reason, Status::NonFinite) << extra;
    EXPECT_EQ(r.monitor(11, 0).state, MonitorState::Run) << extra;
    EXPECT_EQ(r.monitor(20, 0).state, MonitorState::Run) << extra;  // one frame lost: tolerated
    EXPECT_EQ(r.monitor(21, 0).reason, Status::Late) << extra;      // two: late
    EXPECT_EQ(r.monitor(22, 0).state, MonitorState::Run) << extra;
    EXPECT_EQ(r.monitor(30, 0).reason, Status::NonFinite) << extra;
  }
}

TEST(MultiHuman, AHumanWithoutADistanceIsNeverSkipped) {
  for (const std::size_t extra : {1u, 2u}) {
    auto sc = withFarHumans(extra);
    const ActorId robot = ActorId(static_cast<std::uint32_t>(sc->findActor("robot")));
    const ActorId far0 = ActorId(static_cast<std::uint32_t>(sc->findActor("far0")));
    const ActorId walker = ActorId(static_cast<std::uint32_t>(sc->findActor("human")));
    auto backend = std::make_unique<hriprox::testing::ScriptedBackend>();
    std::size_t frame = 0;
    backend->on_distance = [&](ActorId a, ActorId b, DistanceResult& res) {
      ASSERT_EQ(a, robot);
      // far0 is queried first: a NaN there must not be overwritten by the walker's value.
      if (frame == 12 && b == far0) res.minimum.distance = std::numeric_limits<double>::quiet_NaN();
      if (frame == 16 && b == far0) res.found = false;
      if (frame == 24 && b == walker) res.found = false;
      if (b == walker) ++frame;  // the walker's query comes second in every frame
    };
    const ReplayResult r = run(sc, {}, std::move(backend));
    for (const std::size_t f : {12u, 16u, 24u}) {
      EXPECT_EQ(r.monitor(f, 0).state, MonitorState::Stop) << extra << " " << f;
      EXPECT_EQ(r.monitor(f, 0).reason, Status::NoDistance) << extra << " " << f;
      EXPECT_TRUE(std::isnan(r.monitor(f, 0).distance)) << f;
      EXPECT_EQ(r.monitor(f + 1, 0).state, MonitorState::Run) << extra << " " << f;
    }
  }
}

}  // namespace
}  // namespace hriprox::scenario
