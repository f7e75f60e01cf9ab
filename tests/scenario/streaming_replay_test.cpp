// A replay that streams (ReplayOptions::keep_frames = false, each frame to on_frame) against
// the same replay keeping every frame: the same STOP/RUN decisions frame by frame, the same
// events and summary, and frames.csv / capsules.csv written frame by frame are the text the
// whole-run writers produce. The summary the engine keeps is checked against stop intervals
// and minimum distances recomputed here from the kept frames.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "hriprox/backends.hpp"
#include "hriprox/io/capsule_trace.hpp"
#include "hriprox/io/scenario.hpp"
#include "hriprox/io/scenario_output.hpp"
#include "hriprox/scenario/replay.hpp"

namespace hriprox::scenario {
namespace {

const std::string kScenarios = std::string(HRIPROX_SOURCE_DIR) + "/models/scenarios/";

struct Decision {
  MonitorState state;
  Status reason;
  Zone zone;
  double speed_scale, distance, threshold;
};

// The stop intervals as they were computed from the kept frames before the engine kept a
// summary: a STOP after RUN (or at the start) opens one, a RUN closes it.
std::vector<StopInterval> stopsFromFrames(const ReplayResult& r, std::size_t m) {
  std::vector<StopInterval> out;
  bool stopped = false;
  for (std::size_t f = 0; f < r.frameCount(); ++f) {
    const MonitorRecord& rec = r.monitor(f, m);
    const double t = r.frames[f].time;
    if (rec.state == MonitorState::Stop && !stopped) {
      out.push_back({t, t, rec.reason, true});
      stopped = true;
    } else if (rec.state == MonitorState::Run && stopped) {
      out.back().end = t;
      out.back().open = false;
      stopped = false;
    }
  }
  if (stopped) out.back().end = r.frames.back().time;
  return out;
}

nlohmann::json summaryWithoutTimes(const ReplayResult& r) {
  std::ostringstream s;
  io::writeSummaryJson(r, s);
  nlohmann::json j = nlohmann::json::parse(s.str());
  for (const char* k : {"frame_time_s", "query_time_s", "frame_cpu_time_s"}) j.erase(k);
  return j;
}

void expectStreamingMatches(const std::shared_ptr<const Scenario>& sc, std::size_t min_stops, bool slows) {
  // Kept: every frame in the result, and frames.csv / capsules.csv streamed beside it.
  std::ostringstream streamed_csv, streamed_capsules;
  std::unique_ptr<io::FramesCsvWriter> csv;
  ReplayEngine kept_engine(sc, makeBackend("analytic"));
  csv = std::make_unique<io::FramesCsvWriter>(kept_engine.result(), streamed_csv);
  io::CapsuleCsvWriter capsules(kept_engine, streamed_capsules);
  io::CapsuleTrace trace = io::beginCapsuleTrace(kept_engine);
  while (!kept_engine.done()) {
    kept_engine.step();
    csv->write(kept_engine.lastFrame());
    capsules.write(kept_engine);
    io::recordCapsules(kept_engine, trace);
  }
  const ReplayResult kept = kept_engine.takeResult();
  ASSERT_EQ(kept.frameCount(), sc->frameCount());
  std::ostringstream batch_csv, batch_capsules;
  io::writeFramesCsv(kept, batch_csv);
  io::writeCapsulesCsv(trace, batch_capsules);
  EXPECT_EQ(streamed_csv.str(), batch_csv.str());
  EXPECT_EQ(streamed_capsules.str(), batch_capsules.str());

  // Streamed: nothing per frame is kept; on_frame sees every frame once, in order.
  std::vector<std::vector<Decision>> seen(kept.monitor_names.size());
  std::size_t next = 0;
  bool in_order = true;
  ReplayOptions o;
  o.keep_frames = false;
  o.on_frame = [&](const ReplayResult& r, const FrameView& v) {
    in_order = in_order && v.index == next++ && r.summary.frames == next;
    for (std::size_t m = 0; m < v.monitors.size(); ++m) {
      const MonitorRecord& rec = v.monitors[m];
      seen[m].push_back({rec.state, rec.reason, rec.zone, rec.speed_scale, rec.distance, rec.threshold});
    }
  };
  const ReplayResult streamed = replayScenario(sc, makeBackend("analytic"), o);
  EXPECT_TRUE(in_order);
  EXPECT_EQ(streamed.frameCount(), 0u);
  EXPECT_TRUE(streamed.monitors.empty() && streamed.inputs.empty() && streamed.radii.empty());
  for (const Trace& t : streamed.traces) EXPECT_TRUE(t.value.empty() && t.rate.empty() && t.fdm_rate.empty());
  EXPECT_EQ(streamed.summary.frames, kept.frameCount());

  std::size_t stops = 0, slowed = 0;
  for (std::size_t m = 0; m < kept.monitor_names.size(); ++m) {
    ASSERT_EQ(seen[m].size(), kept.frameCount());
    for (std::size_t f = 0; f < kept.frameCount(); ++f) {
      const MonitorRecord& a = kept.monitor(f, m);
      const Decision& b = seen[m][f];
      ASSERT_EQ(a.state, b.state) << "monitor " << m << " frame " << f;
      ASSERT_EQ(a.reason, b.reason) << f;
      ASSERT_EQ(a.zone, b.zone) << f;
      ASSERT_EQ(a.speed_scale, b.speed_scale) << f;
      ASSERT_TRUE(a.distance == b.distance || (std::isnan(a.distance) && std::isnan(b.distance))) << f;
      ASSERT_EQ(a.threshold, b.threshold) << f;
      slowed += b.speed_scale > 0.0 && b.speed_scale < 1.0;
    }
    ASSERT_EQ(streamed.events[m].size(), kept.events[m].size());
    for (std::size_t e = 0; e < kept.events[m].size(); ++e) {
      EXPECT_EQ(streamed.events[m][e].time, kept.events[m][e].time);
      EXPECT_EQ(streamed.events[m][e].state, kept.events[m][e].state);
      EXPECT_EQ(streamed.events[m][e].reason, kept.events[m][e].reason);
    }
    // The engine's summary against the frames.
    const std::vector<StopInterval> expected = stopsFromFrames(kept, m);
    for (const ReplayResult* r : {&kept, &streamed}) {
      const std::vector<StopInterval> got = stopIntervals(*r, m);
      ASSERT_EQ(got.size(), expected.size());
      for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].start, expected[i].start);
        EXPECT_EQ(got[i].end, expected[i].end);
        EXPECT_EQ(got[i].reason, expected[i].reason);
        EXPECT_EQ(got[i].open, expected[i].open);
      }
    }
    stops += expected.size();
    double best = std::numeric_limits<double>::infinity(), at = 0.0;
    for (std::size_t f = 0; f < kept.frameCount(); ++f)
      if (const double d = kept.monitor(f, m).distance; std::isfinite(d) && d < best) best = d, at = kept.frames[f].time;
    EXPECT_EQ(minimumDistance(streamed, m), best);
    EXPECT_EQ(streamed.summary.monitors[m].minimum_time, at);
  }
  EXPECT_GE(stops, min_stops);  // the scenario really stops and resumes
  EXPECT_EQ(slowed > 0, slows);  // and, with speed scaling, slows down
  EXPECT_EQ(summaryWithoutTimes(streamed), summaryWithoutTimes(kept));
  std::ostringstream ea, eb;
  io::writeEventsJson(kept, ea);
  io::writeEventsJson(streamed, eb);
  EXPECT_EQ(ea.str(), eb.str());

  // Frame times: the summary's quantiles within 0.5 % of the exact ones, max and mean exact.
  const FrameTimings exact = frameTimings(kept), approx = summaryTimings(kept);
  for (const auto& [e, a] : {std::pair{exact.wall, approx.wall}, {exact.cpu, approx.cpu}, {exact.query, approx.query}}) {
    EXPECT_LE(std::abs(a.p99 - e.p99), LogHistogram::kRelativeError * e.p99);
    EXPECT_EQ(a.max, e.max);
    EXPECT_NEAR(a.mean, e.mean, 1e-9 * e.mean);
  }
}

TEST(StreamingReplay, AssemblyDecidesAsWhenEveryFrameIsKept) {
  expectStreamingMatches(io::readScenario(kScenarios + "assembly.yaml"), 2, false);
}

TEST(StreamingReplay, SpeedScalingDecidesAsWhenEveryFrameIsKept) {
  auto sc = std::make_shared<Scenario>(*io::readScenario(kScenarios + "approach.yaml"));
  sc->monitor.scaling = SpeedScaling{};
  expectStreamingMatches(sc, 1, true);
}

TEST(StreamingReplay, LastFrameBeforeAnyStepIsEmpty) {
  ReplayEngine engine(io::readScenario(kScenarios + "crossing.yaml"), makeBackend("analytic"));
  EXPECT_TRUE(engine.lastFrame().monitors.empty());
  engine.step();
  EXPECT_EQ(engine.lastFrame().index, 0u);
  EXPECT_EQ(engine.lastFrame().monitors.size(), engine.result().monitor_names.size());
  EXPECT_EQ(engine.lastFrame().inputs.size(), engine.result().actor_names.size());
  EXPECT_EQ(engine.lastFrame().radii.size(), engine.result().link_names.size());
}

TEST(StreamingReplay, WithoutTheStopwatchFramesCsvIsTheSameEveryRun) {
  const auto sc = io::readScenario(kScenarios + "crossing.yaml");
  ReplayOptions o;
  o.timing = false;
  std::string text[2];
  for (std::string& t : text) {
    const ReplayResult r = replayScenario(sc, makeBackend("analytic"), o);
    for (const FrameRecord& f : r.frames) ASSERT_TRUE(f.frame_seconds == 0.0 && f.query_seconds == 0.0 && f.frame_cpu_seconds == 0.0);
    EXPECT_EQ(summaryTimings(r).wall.max, 0.0);
    std::ostringstream csv;
    io::writeFramesCsv(r, csv);
    t = csv.str();
  }
  EXPECT_EQ(text[0], text[1]);
  EXPECT_GT(text[0].size(), 1000u);
}

}  // namespace
}  // namespace hriprox::scenario
