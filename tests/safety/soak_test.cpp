// A soak run: one hour at 100 Hz (360 000 frames) of a robot and two humans with random faults
// (lost frames, NaN, duplicated and reordered times, jumps, joints outside their limits,
// queries that find nothing) and random distances. After warm-up the engine allocates only
// for the events it records (memory does not grow otherwise), frames.csv has one row per
// frame, and the events alternate as the recorded states do: every change of state in the
// frames is one event, a RUN always follows a STOP.
//
// Tiny actors (one prismatic joint each) keep the hour to a few seconds; HRIPROX_SOAK_FRAMES
// sets another length.
#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>
#include <memory>
#include <ostream>
#include <random>
#include <streambuf>
#include <string>
#include <vector>

#include "hriprox/io/scenario_output.hpp"
#include "hriprox/scenario/replay.hpp"
#include "support/allocation_counter.hpp"
#include "support/scripted_backend.hpp"
#include "support/slider_scenario.hpp"

namespace hriprox::scenario {
namespace {

// Counts the lines written to it, keeps nothing.
class LineCounter : public std::streambuf {
 public:
  std::size_t lines = 0;

 protected:
  int_type overflow(int_type c) override {
    if (c == '\n') ++lines;
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    for (std::streamsize i = 0; i < n; ++i)
      if (s[i] == '\n') ++lines;
    return n;
  }
};

std::size_t soakFrames() {
  const char* env = std::getenv("HRIPROX_SOAK_FRAMES");
  return env ? static_cast<std::size_t>(std::strtoull(env, nullptr, 10)) : 360000;
}

TEST(Soak, AnHourAt100HzWithRandomFaults) {
  const std::size_t frames = soakFrames();
  constexpr double kDt = 0.01;
  MonitorOptions monitor;
  monitor.hysteresis = 0.05;
  monitor.min_stop_time = 0.1;
  const auto sc = hriprox::testing::sliderScenario(2, frames, kDt, monitor, 20.0);
  std::mt19937_64 rng(3600);
  std::uniform_real_distribution<double> u(0.0, 1.0);

  auto backend = std::make_unique<hriprox::testing::ScriptedBackend>(std::unique_ptr<ProximityBackend>());  // the script answers
  double scripted = 2.0;  // m, this frame's distance (a slow random walk through the threshold)
  backend->on_distance = [&](ActorId, ActorId, DistanceResult& r) {
    if (u(rng) < 0.002) {
      r.found = false;
    } else {
      r.found = true;
      r.minimum.distance = scripted;
    }
  };
  ReplayOptions o;
  o.record_radii = false;
  o.inject = [&](MeasuredFrame& m) {
    if (m.actor == 0) scripted = std::clamp(scripted + 0.02 * (u(rng) - 0.5), 0.2, 2.0);
    const double p = u(rng);
    if (p < 0.003) m.drop = true;
    else if (p < 0.004) m.q[0] = std::numeric_limits<double>::quiet_NaN();
    else if (p < 0.005) m.time -= kDt;
    else if (p < 0.006) m.time += kDt;
    else if (p < 0.007) m.q[0] = 0.9;  // a jump
    else if (p < 0.008) m.q[0] = 1.5;  // outside the limits
  };
  ReplayEngine engine(sc, std::move(backend), o);
  ASSERT_EQ(engine.frameCount(), frames);

  const std::size_t warm = std::min<std::size_t>(1000, frames / 10);
  for (std::size_t f = 0; f < warm; ++f) engine.step();
  const std::size_t events_warm = engine.result().events[0].size();
  long quiet_frame_allocations = 0;
  std::size_t quiet_frames = 0;
  const long before = g_allocations.load();
  while (!engine.done()) {
    const std::size_t events = engine.result().events[0].size();
    const long a0 = g_allocations.load();
    engine.step();
    if (engine.result().events[0].size() == events) {
      quiet_frame_allocations += g_allocations.load() - a0;
      ++quiet_frames;
    }
  }
  const long allocations = g_allocations.load() - before;
  const ReplayResult& r = engine.result();
  const std::size_t new_events = r.events[0].size() - events_warm;
  std::printf("%zu frames, %zu events after warm-up, %ld allocations (%zu frames without an event: %ld)\n", frames,
              new_events, allocations, quiet_frames, quiet_frame_allocations);
  // Memory: a frame without an event allocates nothing; an event, its link names and the
  // growth of the event list (at most a few allocations each).
  EXPECT_EQ(quiet_frame_allocations, 0);
  EXPECT_GT(quiet_frames, frames / 2);
  EXPECT_LE(allocations, static_cast<long>(4 * new_events + 64));
  EXPECT_GT(new_events, frames / 1000);  // the faults and the distance really change the state

  // frames.csv: one row per frame (and the header).
  LineCounter counter;
  std::ostream csv(&counter);
  io::writeFramesCsv(r, csv);
  EXPECT_EQ(counter.lines, frames + 1);
  ASSERT_EQ(r.frameCount(), frames);

  // Events alternate as the records do: each event is a frame whose state or reason changed,
  // and a RUN event always follows a STOP one.
  const std::vector<MonitorEvent>& ev = r.events[0];
  ASSERT_FALSE(ev.empty());
  EXPECT_EQ(ev.front().state, MonitorState::Stop);
  std::size_t e = 0;
  for (std::size_t f = 0; f < frames; ++f) {
    const MonitorRecord& rec = r.monitor(f, 0);
    const bool changed = f == 0 || rec.state != r.monitor(f - 1, 0).state || rec.reason != r.monitor(f - 1, 0).reason;
    if (!changed) continue;
    ASSERT_LT(e, ev.size());
    ASSERT_DOUBLE_EQ(ev[e].time, r.frames[f].time) << f;
    ASSERT_EQ(ev[e].state, rec.state) << f;
    ASSERT_EQ(ev[e].reason, rec.reason) << f;
    if (ev[e].state == MonitorState::Run && e > 0) {
      ASSERT_EQ(ev[e - 1].state, MonitorState::Stop) << f;
    }
    ++e;
  }
  EXPECT_EQ(e, ev.size());
  std::size_t resumes = 0;
  for (const MonitorEvent& x : ev) resumes += x.state == MonitorState::Run;
  EXPECT_EQ(resumes, stopIntervals(r).size() - (stopIntervals(r).back().open ? 1 : 0));
}

}  // namespace
}  // namespace hriprox::scenario
