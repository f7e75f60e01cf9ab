// A long replay in flat memory: 10⁶ frames (2.8 hours at 100 Hz) of a real replay — the
// analytic backend, two trackers, the monitor, frames.csv written frame by frame — with
// keep_frames = false. Between frame 10⁵ and 10⁶ the process's peak resident set may grow by
// at most 2 MiB (keeping the frames would take some 200 MB), and the engine allocates only
// for what the monitor's events add (events, stop intervals). The cheapest actors (one
// prismatic joint, no plots) and no stopwatch (ReplayOptions::timing: the histograms of the
// frame times are fixed in size either way) keep it to a few seconds.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <ostream>
#include <streambuf>
#include <string>

#include "hriprox/backends.hpp"
#include "hriprox/io/scenario_output.hpp"
#include "hriprox/scenario/replay.hpp"
#include "support/allocation_counter.hpp"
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

// The process's peak resident set (VmHWM, kB) from /proc/self/status; -1 if unreadable.
long peakResidentKb() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

TEST(ReplayMemory, AMillionFramesStreamInFlatMemory) {
  constexpr std::size_t kFrames = 1'000'000, kWarm = 100'000;
  constexpr long kBoundKb = 2048;  // the stated bound on growth between kWarm and kFrames
  const auto sc = hriprox::testing::sliderScenario(1, kFrames, 0.01, MonitorOptions{}, 20.0);
  ASSERT_EQ(sc->frameCount(), kFrames);
  ReplayOptions o;
  o.keep_frames = false;
  o.record_radii = false;
  o.timing = false;  // the stopwatch's system calls would be most of the test's time
  // The human's sensor drops out for 5 frames every 50 000: the monitor stops (late) and
  // resumes 20 times, so the events and the summary's stop intervals grow as they should.
  o.inject = [](MeasuredFrame& m) {
    const std::size_t phase = m.frame % 50000;
    if (m.actor == 1 && phase >= 25000 && phase < 25005) m.drop = true;
  };
  ReplayEngine engine(sc, makeBackend("analytic"), o);
  LineCounter counter;
  std::ostream csv(&counter);
  io::FramesCsvWriter writer(engine.result(), csv);
  for (std::size_t f = 0; f < kWarm; ++f) {
    engine.step();
    writer.write(engine.lastFrame());
  }
  const long peak_warm = peakResidentKb();
  ASSERT_GT(peak_warm, 0) << "no VmHWM in /proc/self/status";
  const std::size_t events_warm = engine.result().events[0].size();
  const long allocations_warm = g_allocations.load();
  while (!engine.done()) {
    engine.step();
    writer.write(engine.lastFrame());
  }
  const long growth = peakResidentKb() - peak_warm;
  const long allocations = g_allocations.load() - allocations_warm;
  const ReplayResult& r = engine.result();
  const std::size_t new_events = r.events[0].size() - events_warm;
  const double kept_mb = static_cast<double>(kFrames) *
                         static_cast<double>(sizeof(FrameRecord) + sizeof(MonitorRecord) + 2 * sizeof(Status)) / 1e6;
  std::printf("frames %zu..%zu: peak resident set %+ld kB (bound %ld kB; keeping the frames: %.0f MB), "
              "%ld allocations for %zu events\n",
              kWarm, kFrames, growth, kBoundKb, kept_mb, allocations, new_events);
  EXPECT_LE(growth, kBoundKb);
  EXPECT_GT(kept_mb * 1000.0, 50.0 * static_cast<double>(kBoundKb));  // the bound would catch kept frames
  // The README's "about 200 bytes per frame and monitor" kept by default.
  EXPECT_NEAR(static_cast<double>(sizeof(FrameRecord) + sizeof(MonitorRecord)), 200.0, 25.0);
  // An event, a stop interval: a few allocations each (and the growth of their lists).
  EXPECT_LE(allocations, static_cast<long>(4 * new_events + 64));

  // It is a replay: every frame has its row, the monitor stopped for each dropout and resumed.
  EXPECT_EQ(counter.lines, kFrames + 1);
  EXPECT_EQ(r.frameCount(), 0u);
  EXPECT_EQ(r.summary.frames, kFrames);
  const std::vector<StopInterval> stops = stopIntervals(r);
  ASSERT_EQ(stops.size(), 1u + 20u);  // warming up, then each dropout
  EXPECT_EQ(stops[0].reason, Status::WarmingUp);
  for (std::size_t i = 1; i < stops.size(); ++i) {
    EXPECT_EQ(stops[i].reason, Status::Late) << i;
    EXPECT_FALSE(stops[i].open) << i;
  }
  EXPECT_EQ(new_events, 2u * 18u);  // STOP and RUN for the 18 dropouts after frame 10⁵
  EXPECT_EQ(r.summary.inputs[1][static_cast<std::size_t>(Status::Dropped)], 5u * 20u);
  EXPECT_NEAR(minimumDistance(r), 2.9, 0.01);
}

}  // namespace
}  // namespace hriprox::scenario
