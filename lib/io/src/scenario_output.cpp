#include "hriprox/io/scenario_output.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "hriprox/error.hpp"

namespace hriprox::io {
namespace {

using scenario::ReplayResult;

// The columns of one monitor (writeFramesCsv writes them in this order).
constexpr const char* kMonitorColumns[] = {"min_distance", "link_a", "link_b", "state",     "reason",
                                           "threshold",    "robot_speed", "point_a_x", "point_a_y", "point_a_z",
                                           "point_b_x",    "point_b_y",   "point_b_z", "speed_scale", "zone"};

std::vector<std::string> framesHeader(const ReplayResult& r) {
  std::vector<std::string> h{"time"};
  // Without monitors the columns stay, empty, so the layout does not depend on the scenario.
  const std::size_t monitors = std::max<std::size_t>(r.monitor_names.size(), 1);
  for (std::size_t m = 0; m < monitors; ++m) {
    const std::string p = m == 0 ? "" : r.monitor_names[m] + ":";
    for (const char* c : kMonitorColumns) h.push_back(p + c);
  }
  for (const char* c : {"pair_tests", "frame_us", "query_us", "frame_cpu_us"}) h.emplace_back(c);
  for (const std::string& a : r.actor_names) h.push_back("input:" + a);
  if (!r.radii.empty())
    for (const std::string& l : r.link_names) h.push_back(l);
  for (const scenario::Trace& t : r.traces)
    for (const char* c : {":value", ":rate", ":fdm_rate"}) h.push_back(t.name + c);
  return h;
}

// 9 significant digits (nanometres on metres, 0.1 ns on seconds); empty for NaN and infinity.
void number(std::ostream& out, double v) {
  if (!std::isfinite(v)) return;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  out << buf;
}

nlohmann::json jnumber(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json timing(const scenario::TimingStats& st) {
  return {{"median", st.median}, {"p99", st.p99}, {"max", st.max}, {"mean", st.mean}};
}

}  // namespace

int framesCsvColumn(const ReplayResult& result, const std::string& name) {
  const std::vector<std::string> h = framesHeader(result);
  for (std::size_t i = 0; i < h.size(); ++i)
    if (h[i] == name) return static_cast<int>(i + 1);
  return 0;
}

void writeFramesCsv(const ReplayResult& r, std::ostream& out) {
  const std::vector<std::string> h = framesHeader(r);
  for (std::size_t i = 0; i < h.size(); ++i) out << (i ? "," : "") << h[i];
  out << '\n';
  const std::size_t nm = r.monitor_names.size();
  for (std::size_t f = 0; f < r.frameCount(); ++f) {
    const scenario::FrameRecord& fr = r.frames[f];
    number(out, fr.time);
    for (std::size_t m = 0; m < nm; ++m) {
      const scenario::MonitorRecord& mr = r.monitor(f, m);
      out << ',';
      number(out, mr.distance);
      out << ',' << (mr.link_a >= 0 ? r.link_names[static_cast<std::size_t>(mr.link_a)] : "") << ','
          << (mr.link_b >= 0 ? r.link_names[static_cast<std::size_t>(mr.link_b)] : "") << ',' << toString(mr.state)
          << ',' << toString(mr.reason) << ',';
      number(out, mr.threshold);
      out << ',';
      number(out, mr.robot_speed);
      for (const Eigen::Vector3d* p : {&mr.point_a, &mr.point_b})
        for (int i = 0; i < 3; ++i) {
          out << ',';
          number(out, (*p)[i]);
        }
      out << ',';
      number(out, mr.speed_scale);
      out << ',' << toString(mr.zone);
    }
    if (nm == 0) out << std::string(std::size(kMonitorColumns), ',');
    out << ',' << fr.pair_tests << ',';
    number(out, fr.frame_seconds * 1e6);
    out << ',';
    number(out, fr.query_seconds * 1e6);
    out << ',';
    number(out, fr.frame_cpu_seconds * 1e6);
    for (std::size_t a = 0; a < r.actor_names.size(); ++a) out << ',' << toString(r.input(f, a));
    if (!r.radii.empty())
      for (std::size_t l = 0; l < r.link_names.size(); ++l) {
        out << ',';
        number(out, r.radius(f, l));
      }
    for (const scenario::Trace& t : r.traces) {
      out << ',';
      number(out, t.value[f]);
      out << ',';
      number(out, t.rate[f]);
      out << ',';
      number(out, t.fdm_rate[f]);
    }
    out << '\n';
  }
}

void writeEventsJson(const ReplayResult& r, std::ostream& out) {
  nlohmann::json events = nlohmann::json::array();
  for (std::size_t m = 0; m < r.events.size(); ++m) {
    for (const MonitorEvent& e : r.events[m]) {
      nlohmann::json j{{"robot", r.monitor_names[m]},
                       {"time", e.time},
                       {"state", std::string(toString(e.state))},
                       {"reason", std::string(toString(e.reason))},
                       {"zone", std::string(toString(e.zone))},
                       {"speed_scale", e.speed_scale},
                       {"distance", jnumber(e.distance)},
                       {"link_a", e.link_a},
                       {"link_b", e.link_b}};
      if (!e.message.empty()) j["message"] = e.message;  // internal_error: what was raised
      events.push_back(std::move(j));
    }
  }
  out << nlohmann::json{{"scenario", r.scenario}, {"backend", r.backend}, {"events", events}}.dump(2) << '\n';
}

void writeSummaryJson(const ReplayResult& r, std::ostream& out) {
  nlohmann::json j;
  j["scenario"] = r.scenario;
  j["backend"] = r.backend;
  j["frames"] = r.frameCount();
  j["period"] = r.period;
  j["duration"] = r.frames.empty() ? 0.0 : r.frames.back().time;
  nlohmann::json monitors = nlohmann::json::array();
  for (std::size_t m = 0; m < r.monitor_names.size(); ++m) {
    nlohmann::json intervals = nlohmann::json::array();
    double stopped = 0.0;
    for (const scenario::StopInterval& s : scenario::stopIntervals(r, m)) {
      intervals.push_back({{"start", s.start}, {"end", s.end}, {"reason", std::string(toString(s.reason))}, {"open", s.open}});
      stopped += s.end - s.start;
    }
    double best = std::numeric_limits<double>::infinity();
    std::int32_t la = -1, lb = -1;
    double at = 0.0;
    for (std::size_t f = 0; f < r.frameCount(); ++f) {
      const scenario::MonitorRecord& mr = r.monitor(f, m);
      if (std::isfinite(mr.distance) && mr.distance < best) {
        best = mr.distance;
        la = mr.link_a;
        lb = mr.link_b;
        at = r.frames[f].time;
      }
    }
    monitors.push_back({{"robot", r.monitor_names[m]},
                        {"stop_intervals", intervals},
                        {"stopped_seconds", stopped},
                        {"minimum_distance", jnumber(best)},
                        {"minimum_time", at},
                        {"minimum_links", {la >= 0 ? r.link_names[static_cast<std::size_t>(la)] : "",
                                           lb >= 0 ? r.link_names[static_cast<std::size_t>(lb)] : ""}}});
  }
  j["monitors"] = monitors;
  const scenario::FrameTimings t = scenario::frameTimings(r);
  j["pair_tests_per_frame"] = scenario::meanPairTests(r);
  j["frame_time_s"] = timing(t.wall);
  j["query_time_s"] = timing(t.query);
  j["frame_cpu_time_s"] = timing(t.cpu);
  nlohmann::json inputs = nlohmann::json::object();
  for (std::size_t a = 0; a < r.actor_names.size(); ++a) {
    std::map<std::string, std::size_t> counts;
    for (std::size_t f = 0; f < r.frameCount(); ++f) ++counts[std::string(toString(r.input(f, a)))];
    inputs[r.actor_names[a]] = counts;
  }
  j["inputs"] = inputs;
  out << j.dump(2) << '\n';
}

void writeReplayFiles(const ReplayResult& r, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, 0, "--out", "a directory that can be created (" + ec.message() + ")");
  auto open = [&](const char* name) {
    const std::string path = (std::filesystem::path(dir) / name).string();
    std::ofstream f(path);
    if (!f) throw InputError(path, 0, "--out", "a writable file");
    return f;
  };
  {
    std::ofstream f = open("frames.csv");
    writeFramesCsv(r, f);
  }
  {
    std::ofstream f = open("events.json");
    writeEventsJson(r, f);
  }
  {
    std::ofstream f = open("summary.json");
    writeSummaryJson(r, f);
  }
}

}  // namespace hriprox::io
