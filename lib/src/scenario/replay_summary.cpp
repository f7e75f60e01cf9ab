// Summaries of a replay's records: stop intervals, timing statistics, minimum distance.
#include <algorithm>
#include <cmath>
#include <limits>

#include "hriprox/scenario/replay.hpp"

namespace hriprox::scenario {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

std::vector<StopInterval> stopIntervals(const ReplayResult& result, std::size_t monitor) {
  std::vector<StopInterval> out;
  if (monitor >= result.monitor_names.size()) return out;
  bool stopped = false;
  for (std::size_t f = 0; f < result.frameCount(); ++f) {
    const MonitorRecord& rec = result.monitor(f, monitor);
    const double t = result.frames[f].time;
    if (rec.state == MonitorState::Stop && !stopped) {
      out.push_back({t, t, rec.reason, true});
      stopped = true;
    } else if (rec.state == MonitorState::Run && stopped) {
      out.back().end = t;
      out.back().open = false;
      stopped = false;
    }
  }
  if (stopped && !result.frames.empty()) out.back().end = result.frames.back().time;
  return out;
}

TimingStats timingStats(std::vector<double> s) {
  TimingStats st;
  if (s.empty()) return st;
  std::sort(s.begin(), s.end());
  auto at = [&](double p) {
    const std::size_t i = static_cast<std::size_t>(std::ceil(p * static_cast<double>(s.size()))) - 1;
    return s[std::min(i, s.size() - 1)];
  };
  st.median = s.size() % 2 ? s[s.size() / 2] : 0.5 * (s[s.size() / 2 - 1] + s[s.size() / 2]);
  st.p99 = at(0.99);
  st.max = s.back();
  double sum = 0.0;
  for (double v : s) sum += v;
  st.mean = sum / static_cast<double>(s.size());
  return st;
}

FrameTimings frameTimings(const ReplayResult& result) {
  std::vector<double> wall, cpu, query;
  wall.reserve(result.frames.size());
  cpu.reserve(result.frames.size());
  query.reserve(result.frames.size());
  for (const FrameRecord& f : result.frames) {
    wall.push_back(f.frame_seconds);
    cpu.push_back(f.frame_cpu_seconds);
    query.push_back(f.query_seconds);
  }
  return {timingStats(std::move(wall)), timingStats(std::move(cpu)), timingStats(std::move(query))};
}

double minimumDistance(const ReplayResult& result, std::size_t monitor) {
  double best = kNaN;
  if (monitor >= result.monitor_names.size()) return best;
  for (std::size_t f = 0; f < result.frameCount(); ++f) {
    const double d = result.monitor(f, monitor).distance;
    if (std::isfinite(d) && !(d >= best)) best = d;
  }
  return best;
}

double meanPairTests(const ReplayResult& result) {
  if (result.frames.empty()) return 0.0;
  double sum = 0.0;
  for (const FrameRecord& f : result.frames) sum += static_cast<double>(f.pair_tests);
  return sum / static_cast<double>(result.frames.size());
}

}  // namespace hriprox::scenario
