#include "hriprox/scenario/replay.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>

#include <time.h>

#include "hriprox/error.hpp"

namespace hriprox::scenario {

std::string_view toString(InputStatus status) {
  switch (status) {
    case InputStatus::Ok: return "ok";
    case InputStatus::Dropped: return "dropped";
    case InputStatus::NonFinite: return "non_finite";
    case InputStatus::WrongSize: return "wrong_size";
    case InputStatus::BadTimestamp: return "bad_timestamp";
    case InputStatus::OutOfLimits: return "out_of_limits";
    case InputStatus::Implausible: return "implausible";
  }
  return "unknown";
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

StopReason faultOf(InputStatus status) {
  switch (status) {
    case InputStatus::Ok:
    case InputStatus::Dropped: return StopReason::None;  // missing data is judged by its age
    case InputStatus::NonFinite: return StopReason::NonFinite;
    case InputStatus::WrongSize: return StopReason::WrongSize;
    case InputStatus::BadTimestamp: return StopReason::BadTimestamp;
    case InputStatus::OutOfLimits: return StopReason::OutOfLimits;
    case InputStatus::Implausible: return StopReason::Implausible;
  }
  return StopReason::NonFinite;
}

InputStatus statusOf(FrameStatus status) {
  switch (status) {
    case FrameStatus::Accepted: return InputStatus::Ok;
    case FrameStatus::NonFinite: return InputStatus::NonFinite;
    case FrameStatus::WrongSize: return InputStatus::WrongSize;
    case FrameStatus::TimeNotIncreasing: return InputStatus::BadTimestamp;
  }
  return InputStatus::NonFinite;
}

}  // namespace

int ReplayResult::findLink(std::string_view name) const {
  for (std::size_t i = 0; i < link_names.size(); ++i)
    if (link_names[i] == name) return static_cast<int>(i);
  return -1;
}

struct ReplayEngine::Impl {
  struct ActorState {
    explicit ActorState(ActorTracker t) : tracker(std::move(t)) {}
    ActorTracker tracker;
    ActorId id = 0;
    std::vector<double> q;
    std::vector<double> prev_q;  // last accepted measured coordinates
    double prev_time = kNaN;
    double motion_time = 0.0;
    double last_accepted = kNaN;
    std::mt19937_64 rng;
    InputStatus status = InputStatus::Ok;
    bool paused = false;
    std::vector<double> fdm;  // finite-difference rate per coordinate (eq. 2)
  };
  struct TraceRef {
    std::size_t actor;
    std::size_t coordinate;
  };

  std::shared_ptr<const Scenario> scenario;
  std::unique_ptr<ProximityBackend> backend;
  ReplayOptions options;
  std::vector<ActorState> actors;
  std::vector<SafetyMonitor> monitors;
  std::vector<TraceRef> trace_refs;
  ReplayResult result;
  std::size_t frame = 0;
  std::size_t frame_count = 0;
  DistanceResult query;
  std::normal_distribution<double> normal{0.0, 1.0};
  bool taken = false;
};

ReplayEngine::ReplayEngine(std::shared_ptr<const Scenario> scenario, std::unique_ptr<ProximityBackend> backend,
                           ReplayOptions options)
    : impl_(std::make_unique<Impl>()) {
  if (!scenario) throw InputError("", 0, "scenario", "a scenario");
  if (!backend) throw InputError("", 0, "backend", "a proximity backend");
  scenario->validate();
  Impl& m = *impl_;
  m.scenario = std::move(scenario);
  m.backend = std::move(backend);
  m.options = std::move(options);
  const Scenario& sc = *m.scenario;
  m.frame_count = sc.frameCount();
  ReplayResult& r = m.result;
  r.scenario = sc.name;
  r.backend = std::string(m.backend->name());
  r.period = sc.period;

  for (std::size_t i = 0; i < sc.actors.size(); ++i) {
    const ActorSpec& spec = sc.actors[i];
    TrackerOptions topt = spec.tracker;
    topt.period = sc.period;
    Impl::ActorState st(ActorTracker(spec.skeleton, topt));
    std::vector<std::string> links;
    for (const Bone& b : spec.skeleton->bones()) links.push_back(b.name);
    st.id = m.backend->addActor(spec.name, links);
    const std::size_t n = spec.skeleton->coordinateCount();
    st.q.assign(n, 0.0);
    st.prev_q.assign(n, 0.0);
    st.fdm.assign(n, kNaN);
    st.rng.seed(spec.noise_seed + 0x9e3779b97f4a7c15ULL * i);
    r.actor_names.push_back(spec.name);
    r.actor_first_link.push_back(r.link_names.size());
    for (const std::string& l : links) r.link_names.push_back(spec.name + "/" + l);
    m.actors.push_back(std::move(st));
  }
  for (const Check& c : sc.checks) {
    m.monitors.emplace_back(sc.monitor);
    r.monitor_names.push_back(sc.actors[c.robot].name);
  }
  r.events.resize(m.monitors.size());

  std::vector<std::string> traces = m.options.traces;
  if (traces.empty() && !sc.plots.rate_coordinate.empty()) traces.push_back(sc.plots.rate_coordinate);
  for (const std::string& name : traces) {
    const auto slash = name.find('/');
    const int a = slash == std::string::npos ? -1 : sc.findActor(std::string_view(name).substr(0, slash));
    const int c = a < 0 ? -1 : sc.actors[static_cast<std::size_t>(a)].skeleton->findCoordinate(name.substr(slash + 1));
    if (c < 0) throw InputError(sc.source, 0, "traces", "\"<actor>/<coordinate>\" of the scenario, got \"" + name + "\"");
    m.trace_refs.push_back({static_cast<std::size_t>(a), static_cast<std::size_t>(c)});
    Trace t;
    t.name = name;
    t.value.reserve(m.frame_count);
    t.rate.reserve(m.frame_count);
    t.fdm_rate.reserve(m.frame_count);
    r.traces.push_back(std::move(t));
  }

  r.frames.reserve(m.frame_count);
  r.monitors.reserve(m.frame_count * m.monitors.size());
  r.inputs.reserve(m.frame_count * m.actors.size());
  if (m.options.record_radii) r.radii.reserve(m.frame_count * r.link_names.size());
  m.query.pairs.reserve(64);
}

ReplayEngine::~ReplayEngine() = default;

std::size_t ReplayEngine::frameCount() const { return impl_->frame_count; }
std::size_t ReplayEngine::framesDone() const { return impl_->frame; }
const ReplayResult& ReplayEngine::result() const { return impl_->result; }
const Scenario& ReplayEngine::scenario() const { return *impl_->scenario; }
ProximityBackend& ReplayEngine::backend() { return *impl_->backend; }
const ActorTracker& ReplayEngine::tracker(std::size_t actor) const { return impl_->actors.at(actor).tracker; }
ActorId ReplayEngine::backendActor(std::size_t actor) const { return impl_->actors.at(actor).id; }
const SafetyMonitor& ReplayEngine::monitor(std::size_t m) const { return impl_->monitors.at(m); }
double ReplayEngine::motionTime(std::size_t actor) const { return impl_->actors.at(actor).motion_time; }

void ReplayEngine::step() {
  Impl& m = *impl_;
  if (m.taken || m.frame >= m.frame_count) return;
  const Scenario& sc = *m.scenario;
  ReplayResult& r = m.result;
  const auto frame_start = Clock::now();
  const double cpu_start = threadCpuSeconds();
  Clock::duration in_backend{};
  const double t = static_cast<double>(m.frame) * sc.period;

  // 1. Every actor's measured frame → checks → tracker → backend.
  for (std::size_t i = 0; i < m.actors.size(); ++i) {
    Impl::ActorState& st = m.actors[i];
    const ActorSpec& spec = sc.actors[i];
    const Skeleton& sk = *spec.skeleton;
    if (spec.motion)
      spec.motion->sample(st.motion_time, st.q);
    else
      std::fill(st.q.begin(), st.q.end(), 0.0);
    if (spec.noise_angular > 0.0 || spec.noise_linear > 0.0) {
      for (std::size_t c = 0; c < st.q.size(); ++c) {
        const double sd = sk.coordinates()[c].angular ? spec.noise_angular : spec.noise_linear;
        if (sd > 0.0) st.q[c] += sd * m.normal(st.rng);
      }
    }
    MeasuredFrame mf;
    mf.frame = m.frame;
    mf.actor = i;
    mf.time = t;
    mf.q = st.q;
    mf.base = spec.root_path.empty() ? spec.base : Eigen::Isometry3d(spec.root_path.pose(t) * spec.base);
    if (m.options.inject) m.options.inject(mf);
    if (mf.drop) {
      st.status = InputStatus::Dropped;
      continue;
    }
    st.status = InputStatus::Ok;
    if (mf.q.size() != sk.coordinateCount()) st.status = InputStatus::WrongSize;
    if (st.status == InputStatus::Ok) {
      // The tracker refuses non-finite values itself; limits are a property of the model.
      constexpr double kLimitTolerance = 1e-9;
      for (std::size_t c = 0; c < mf.q.size(); ++c) {
        const Coordinate& co = sk.coordinates()[c];
        if (mf.q[c] < co.lower - kLimitTolerance || mf.q[c] > co.upper + kLimitTolerance) {
          st.status = InputStatus::OutOfLimits;
          break;
        }
      }
    }
    if (st.status == InputStatus::Ok) st.status = statusOf(st.tracker.push(mf.time, mf.q, mf.base));
    if (st.status != InputStatus::Ok) continue;
    for (double v : st.tracker.linkSpeeds()) {
      if (!(v <= spec.max_link_speed)) {
        st.status = InputStatus::Implausible;
        break;
      }
    }
    if (std::isfinite(st.prev_time) && mf.time > st.prev_time) {
      for (std::size_t c = 0; c < mf.q.size(); ++c) st.fdm[c] = (mf.q[c] - st.prev_q[c]) / (mf.time - st.prev_time);
    }
    std::copy(mf.q.begin(), mf.q.end(), st.prev_q.begin());
    st.prev_time = mf.time;
    st.last_accepted = mf.time;
    const auto b0 = Clock::now();
    m.backend->updateActor(st.id, st.tracker.capsules(), st.tracker.surfaceRadii());
    in_backend += Clock::now() - b0;
  }

  // 2. Every monitored robot: distance to its humans, trust, decision.
  std::size_t pair_tests = 0;
  const DistanceRequest request;
  for (std::size_t k = 0; k < m.monitors.size(); ++k) {
    const Check& check = sc.checks[k];
    MonitorInput in;
    in.time = t;
    double data_time = std::numeric_limits<double>::infinity();
    StopReason fault = StopReason::None;
    auto involve = [&](std::size_t a) {
      const Impl::ActorState& st = m.actors[a];
      if (!std::isnan(st.last_accepted)) data_time = std::min(data_time, st.last_accepted);
      if (fault == StopReason::None) fault = faultOf(st.status);
      if (fault == StopReason::None && !std::isnan(st.last_accepted) && !st.tracker.warmedUp())
        fault = StopReason::WarmingUp;
    };
    involve(check.robot);
    bool never = std::isnan(m.actors[check.robot].last_accepted);
    for (std::size_t h : check.humans) {
      involve(h);
      never = never || std::isnan(m.actors[h].last_accepted);
    }
    in.data_time = never ? kNaN : data_time;
    in.fault = fault;
    MonitorRecord rec;
    rec.distance = kNaN;
    const Impl::ActorState& robot = m.actors[check.robot];
    for (std::size_t h : check.humans) {
      const auto b0 = Clock::now();
      m.backend->distance(robot.id, m.actors[h].id, request, m.query);
      in_backend += Clock::now() - b0;
      pair_tests += m.query.pair_tests;
      if (m.query.found && !(m.query.minimum.distance >= rec.distance)) {
        rec.distance = m.query.minimum.distance;
        rec.link_a = static_cast<std::int32_t>(r.actor_first_link[check.robot] + m.query.minimum.a.link);
        rec.link_b = static_cast<std::int32_t>(r.actor_first_link[h] + m.query.minimum.b.link);
        rec.point_a = m.query.minimum.point_a;
        rec.point_b = m.query.minimum.point_b;
      }
    }
    in.distance = rec.distance;
    rec.robot_speed = 0.0;
    for (const double v : robot.tracker.linkSpeeds()) rec.robot_speed = std::max(rec.robot_speed, v);
    in.robot_speed = rec.robot_speed;
    if (rec.link_a >= 0) {
      in.link_a = r.link_names[static_cast<std::size_t>(rec.link_a)];
      in.link_b = r.link_names[static_cast<std::size_t>(rec.link_b)];
    }
    SafetyMonitor& mon = m.monitors[k];
    const std::size_t before = mon.events().size();
    rec.state = mon.update(in);
    rec.reason = mon.reason();
    rec.threshold = mon.threshold();
    if (mon.events().size() != before) r.events[k].push_back(mon.events().back());
    r.monitors.push_back(rec);
    m.actors[check.robot].paused =
        m.options.closed_loop && check.pause_when_stopped && rec.state == MonitorState::Stop;
  }

  // 3. Records, then advance the motion clocks (a stopped robot holds where it is).
  for (std::size_t i = 0; i < m.actors.size(); ++i) {
    Impl::ActorState& st = m.actors[i];
    r.inputs.push_back(st.status);
    if (m.options.record_radii)
      for (const Capsule& c : st.tracker.capsules()) r.radii.push_back(c.radius);
    if (!st.paused) st.motion_time += sc.period;
  }
  for (std::size_t k = 0; k < m.trace_refs.size(); ++k) {
    const Impl::ActorState& st = m.actors[m.trace_refs[k].actor];
    const std::size_t c = m.trace_refs[k].coordinate;
    const bool ok = st.status == InputStatus::Ok || st.status == InputStatus::Implausible;
    r.traces[k].value.push_back(ok ? st.prev_q[c] : kNaN);
    r.traces[k].rate.push_back(st.tracker.warmedUp() ? st.tracker.rates()[c] : kNaN);
    r.traces[k].fdm_rate.push_back(ok ? st.fdm[c] : kNaN);
  }
  FrameRecord fr;
  fr.time = t;
  fr.pair_tests = pair_tests;
  fr.query_seconds = seconds(in_backend);
  fr.frame_seconds = seconds(Clock::now() - frame_start);
  fr.frame_cpu_seconds = threadCpuSeconds() - cpu_start;
  r.frames.push_back(fr);
  ++m.frame;
  if (m.options.progress) m.options.progress(m.frame, m.frame_count);
}

const ReplayResult& ReplayEngine::run() {
  while (!done() && !impl_->taken) step();
  return impl_->result;
}

ReplayResult ReplayEngine::takeResult() {
  impl_->taken = true;
  return std::move(impl_->result);
}

ReplayResult replayScenario(std::shared_ptr<const Scenario> scenario, std::unique_ptr<ProximityBackend> backend,
                            ReplayOptions options) {
  ReplayEngine engine(std::move(scenario), std::move(backend), std::move(options));
  engine.run();
  return engine.takeResult();
}

// ---------------------------------------------------------------- summaries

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
