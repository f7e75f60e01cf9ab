// The rule of safety_monitor.hpp, written a second time as a small reference model, against the
// replay engine on 10⁵ random fault sequences: NaN and infinite values and times, drops,
// duplicated, reordered and future times, wrong sizes, joints outside their limits, jumps,
// overflowing poses, a backend whose update or query throws, one that finds nothing or answers
// NaN, one to three humans per check, random monitor options and invalid ones, with the fixed
// threshold, with speed and separation, and with speed scaling. The engine and the model must
// agree on RUN/STOP, the reason and the speed scale in every frame.
//
// Kept cheap: every actor is one prismatic joint with one bone (finite-difference rates, so the
// model can compute a link's speed exactly: |Δq| / Δt), the distances come from the script,
// and each sequence is 8 frames of a fresh engine. The robot has no trajectory, so its commanded
// speed is 0 and S_p is the person's own term (the scale's closed form in v_r is
// speed_scaling_test's).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "hriprox/error.hpp"
#include "hriprox/scenario/replay.hpp"
#include "support/scripted_backend.hpp"
#include "support/slider_scenario.hpp"

namespace hriprox::scenario {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDt = 0.01;
constexpr double kSpeedBound = 20.0;  // m/s (tracker.max_link_speed)
constexpr std::size_t kFrames = 8;

// What happens to one actor's frame.
enum class Kind {
  Normal, Drop, NanValue, InfValue, NanTime, InfTime, FutureTime, DuplicateTime, OlderTime, WrongSize,
  OutOfLimits, Jump, OverflowBase, UpdateThrows, Count
};
// What the backend answers for one robot–human query.
enum class Answer { Distance, NotFound, NanDistance, Throws, Count };

struct Script {
  std::size_t humans = 1;
  MonitorOptions options;
  std::string invalid_field;                 // non-empty: the options are invalid there
  std::vector<std::vector<Kind>> frames;     // [frame][actor], actor 0 the robot
  std::vector<std::vector<Answer>> answers;  // [frame][human]
  std::vector<std::vector<double>> distance; // [frame][human], m
};

// ---------------------------------------------------------------- the reference model

struct ModelActor {
  bool has = false;  // an accepted frame since the start or the last reset
  double time = kNaN, q = 0.0, base_x = 0.0;
  int samples = 0;
};

struct Outcome {
  MonitorState state;
  Status reason;
  double scale = 0.0;
};

bool untrusted(Status s) {
  switch (s) {
    case Status::NonFinite: case Status::WrongSize: case Status::BadTimestamp: case Status::OutOfLimits:
    case Status::Implausible: case Status::InternalError: return true;
    default: return false;
  }
}

std::vector<Outcome> model(const Script& sc) {
  const std::size_t n = sc.humans + 1;
  std::vector<ModelActor> actors(n);
  const double timeout = sc.options.timeout ? *sc.options.timeout : 1.5 * kDt;
  bool stopped = true;
  double stop_start = -kInf;
  double last_scale = 0.0;
  std::vector<Outcome> out;
  for (std::size_t f = 0; f < kFrames; ++f) {
    const double t = static_cast<double>(f) * kDt;
    bool error = false;
    std::vector<Status> status(n);
    for (std::size_t a = 0; a < n; ++a) {
      ModelActor& m = actors[a];
      const Kind k = sc.frames[f][a];
      double time = t, q = 0.0, base_x = 0.0;
      bool empty = false;
      switch (k) {
        case Kind::NanValue: q = kNaN; break;
        case Kind::InfValue: q = kInf; break;
        case Kind::NanTime: time = kNaN; break;
        case Kind::InfTime: time = kInf; break;
        case Kind::FutureTime: time = t + 0.5 * kDt; break;
        case Kind::DuplicateTime: time = m.has ? m.time : t; break;
        case Kind::OlderTime: time = t - 3 * kDt; break;
        case Kind::WrongSize: empty = true; break;
        case Kind::OutOfLimits: q = 1.5; break;
        case Kind::Jump: q = 0.9; break;
        case Kind::OverflowBase: base_x = 1e308; break;
        default: break;
      }
      Status s;
      bool accepted = false;
      if (k == Kind::Drop) s = Status::Dropped;
      else if (time > t) s = Status::BadTimestamp;
      else if (empty) s = Status::WrongSize;
      else if (!std::isfinite(time) || !std::isfinite(q)) s = Status::NonFinite;
      else if (!(q >= -1.0 && q <= 1.0)) s = Status::OutOfLimits;
      else if (m.has && !(time > m.time)) s = Status::BadTimestamp;
      else {
        const double dt = m.has ? time - m.time : 1.0;
        const double joint = m.has ? (q - m.q) / dt : 0.0;
        const double base = m.has ? (base_x - m.base_x) / dt : 0.0;
        const double speed = std::sqrt(base * base + joint * joint);
        if (!std::isfinite(speed)) {
          m = ModelActor{};  // the tracker forgets its history
          s = Status::NonFinite;
        } else {
          m.has = true;
          m.time = time;
          m.q = q;
          m.base_x = base_x;
          ++m.samples;
          accepted = true;
          s = speed > kSpeedBound ? Status::Implausible : Status::Ok;
        }
      }
      // The backend hears of the actor when it has capsules to send (the new ones, or the last
      // ones aged); it refuses capsules 1e308 m away (beyond its 1e50 m domain), and the script
      // may make it throw.
      if ((accepted || m.has) && (k == Kind::UpdateThrows || m.base_x == 1e308)) {
        s = Status::InternalError;
        error = true;
      }
      status[a] = s;
    }
    std::vector<double> d(sc.humans, kNaN);
    for (std::size_t h = 0; h < sc.humans; ++h) {
      switch (sc.answers[f][h]) {
        case Answer::Distance: d[h] = sc.distance[f][h]; break;
        case Answer::Throws: error = true; break;
        default: break;
      }
    }
    // The rule.
    Status reason = Status::Ok;
    auto fail = [&](Status s) {
      if (reason == Status::Ok) reason = s;
    };
    if (error) fail(Status::InternalError);
    for (std::size_t a = 0; a < n; ++a)
      if (untrusted(status[a])) fail(status[a]);
    for (std::size_t a = 0; a < n; ++a) {
      if (!actors[a].has) fail(Status::Late);
      else if (actors[a].time > t) fail(Status::BadTimestamp);
      else if (t - actors[a].time > timeout) fail(Status::Late);
    }
    for (std::size_t a = 0; a < n; ++a)
      if (actors[a].samples < 2) fail(Status::WarmingUp);
    double nearest = kInf;
    for (const double v : d) {
      if (std::isnan(v)) fail(Status::NoDistance);
      nearest = std::min(nearest, v);
    }
    double scale = 1.0;
    if (reason == Status::Ok && !sc.options.separation) {
      const double threshold = sc.options.threshold;
      if (nearest < threshold) fail(Status::TooClose);
      else if (stopped && nearest < threshold + sc.options.hysteresis) fail(Status::TooClose);
      else if (stopped && t - stop_start < sc.options.min_stop_time) fail(Status::Holding);
    } else if (reason == Status::Ok) {
      // The robot stands still (v_r = 0): S_p is what the person covers while the robot reacts
      // and brakes, plus C and Z; with a deceleration the braking takes no time from rest.
      const SpeedSeparation& p = *sc.options.separation;
      const double at_rest = p.human_speed * (p.reaction_time + (p.deceleration > 0.0 ? 0.0 : p.stopping_time)) +
                             p.intrusion + p.uncertainty;
      const double creep = sc.options.scaling ? sc.options.scaling->creep : 1.0;
      const double margin = sc.options.scaling ? sc.options.scaling->margin : 0.0;
      const double h = sc.options.hysteresis;
      // s(d): S_p(0) + s·margin <= d.
      const auto s_of = [&](double dist) {
        if (dist < at_rest) return 0.0;
        return margin > 0.0 ? std::min(1.0, (dist - at_rest) / margin) : 1.0;
      };
      double now = 1.0, out_of = 1.0;
      for (const double v : d) {
        if (v < at_rest + creep * margin || (stopped && v < at_rest + creep * margin + h)) fail(Status::TooClose);
        now = std::min(now, s_of(v));
        out_of = std::min(out_of, s_of(v - h));
      }
      if (reason == Status::Ok && stopped && t - stop_start < sc.options.min_stop_time) fail(Status::Holding);
      if (sc.options.scaling) scale = std::max(creep, std::min(now, std::max(last_scale, out_of)));
    }
    const bool stop = reason != Status::Ok;
    if (stop && !stopped) stop_start = t;
    stopped = stop;
    last_scale = stop ? 0.0 : scale;
    out.push_back({stop ? MonitorState::Stop : MonitorState::Run, reason, last_scale});
  }
  return out;
}

// ---------------------------------------------------------------- the engine

struct EngineRun {
  std::string invalid_field;  // the field of the InputError, when construction was refused
  std::vector<Outcome> frames;
};

EngineRun engine(const Script& script) {
  auto backend = std::make_unique<hriprox::testing::ScriptedBackend>(std::unique_ptr<ProximityBackend>());  // the script answers
  std::size_t frame = 0;
  backend->on_update = [&](ActorId a) {
    if (script.frames[frame][a.index()] == Kind::UpdateThrows) throw std::runtime_error("update refused");
  };
  backend->on_distance = [&](ActorId, ActorId b, DistanceResult& r) {
    const std::size_t h = b.index() - 1;
    switch (script.answers[frame][h]) {
      case Answer::Distance: r.found = true; r.minimum.distance = script.distance[frame][h]; break;
      case Answer::NotFound: r.found = false; break;
      case Answer::NanDistance: r.found = true; r.minimum.distance = kNaN; break;
      case Answer::Throws: throw std::runtime_error("query refused");
      default: break;
    }
  };
  ReplayEngine* running = nullptr;
  ReplayOptions o;
  o.record_radii = false;
  o.inject = [&](MeasuredFrame& m) {
    frame = m.frame;
    switch (script.frames[m.frame][m.actor]) {
      case Kind::Drop: m.drop = true; break;
      case Kind::NanValue: m.q[0] = kNaN; break;
      case Kind::InfValue: m.q[0] = kInf; break;
      case Kind::NanTime: m.time = kNaN; break;
      case Kind::InfTime: m.time = kInf; break;
      case Kind::FutureTime: m.time += 0.5 * kDt; break;
      case Kind::DuplicateTime: {
        // The engine's own tracker says when its last accepted frame was (the model keeps its own).
        const double last = running->tracker(m.actor).time();
        if (!std::isnan(last)) m.time = last;
        break;
      }
      case Kind::OlderTime: m.time -= 3 * kDt; break;
      case Kind::WrongSize: m.q = {}; break;
      case Kind::OutOfLimits: m.q[0] = 1.5; break;
      case Kind::Jump: m.q[0] = 0.9; break;
      case Kind::OverflowBase: m.base.translation().x() = 1e308; break;
      default: break;
    }
  };
  EngineRun out;
  try {
    ReplayEngine e(hriprox::testing::sliderScenario(script.humans, kFrames, kDt, script.options, kSpeedBound),
                   std::move(backend), o);
    running = &e;
    for (std::size_t f = 0; f < kFrames; ++f) {
      e.step();
      const ReplayResult& r = e.result();
      out.frames.push_back({r.monitor(f, 0).state, r.monitor(f, 0).reason, r.monitor(f, 0).speed_scale});
    }
  } catch (const InputError& err) {
    out.invalid_field = err.field();
  }
  return out;
}

// ---------------------------------------------------------------- random scripts

Script randomScript(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Script s;
  s.humans = 1 + rng() % 3;
  s.options.threshold = 0.2 + 0.6 * u(rng);
  s.options.hysteresis = u(rng) < 0.5 ? 0.0 : 0.3 * u(rng);
  s.options.min_stop_time = u(rng) < 0.5 ? 0.0 : 2.5 * kDt;
  if (u(rng) < 0.5) s.options.timeout = u(rng) < 0.5 ? 2.5 * kDt : 0.5 * kDt;
  // Speed and separation in 40 % of the sequences (half of them with speed scaling).
  if (const double mode = u(rng); mode < 0.4) {
    SpeedSeparation p;
    p.human_speed = 1.6 * u(rng);
    p.reaction_time = 0.1 + 0.2 * u(rng);
    p.stopping_time = 0.4 * u(rng);
    p.intrusion = u(rng) < 0.5 ? 0.0 : 0.1 * u(rng);
    p.uncertainty = u(rng) < 0.5 ? 0.0 : 0.05 * u(rng);
    p.deceleration = u(rng) < 0.3 ? 1.0 + 3.0 * u(rng) : 0.0;
    s.options.separation = p;
    if (mode < 0.2) s.options.scaling = SpeedScaling{0.05 + 0.95 * u(rng), u(rng) < 0.3 ? 0.0 : 0.4 * u(rng)};
  }
  if (u(rng) < 0.02) {
    const double bad[] = {kNaN, kInf, -0.1, 0.0};
    const double v = bad[rng() % 4];
    switch (rng() % 4) {
      case 0: s.options.threshold = v; s.invalid_field = "monitor.threshold"; break;
      case 1:
        s.options.hysteresis = v == 0.0 ? -1.0 : v;
        s.invalid_field = "monitor.hysteresis";
        break;
      case 2:
        s.options.min_stop_time = v == 0.0 ? -1.0 : v;
        s.invalid_field = "monitor.min_stop_time";
        break;
      default: s.options.timeout = v; s.invalid_field = "monitor.timeout"; break;
    }
  } else if (u(rng) < 0.01) {
    const double bad[] = {kNaN, kInf, -0.1, 0.0, 1.5};
    const double v = bad[rng() % 5];
    if (!s.options.separation) {
      s.options.scaling = SpeedScaling{};
      s.invalid_field = "monitor.scaling";
    } else if (rng() % 2) {
      s.options.separation->deceleration = v == 0.0 || v == 1.5 ? -1.0 : v;
      s.invalid_field = "monitor.separation.deceleration";
    } else {
      if (!s.options.scaling) s.options.scaling = SpeedScaling{};
      s.options.scaling->creep = v;
      s.invalid_field = "monitor.scaling.creep";
    }
  }
  const double p_fault = u(rng) < 0.3 ? 0.02 : 0.15;
  for (std::size_t f = 0; f < kFrames; ++f) {
    std::vector<Kind> kinds(s.humans + 1, Kind::Normal);
    for (Kind& k : kinds)
      if (u(rng) < p_fault) k = static_cast<Kind>(1 + rng() % (static_cast<int>(Kind::Count) - 1));
    s.frames.push_back(kinds);
    std::vector<Answer> answers(s.humans, Answer::Distance);
    std::vector<double> d(s.humans);
    for (std::size_t h = 0; h < s.humans; ++h) {
      if (u(rng) < p_fault) answers[h] = static_cast<Answer>(1 + rng() % (static_cast<int>(Answer::Count) - 1));
      // Near the threshold often, so the hysteresis band and the hold are exercised.
      d[h] = u(rng) < 0.3 ? -0.1 + 1.2 * u(rng) : 0.8 + u(rng);
    }
    s.answers.push_back(answers);
    s.distance.push_back(d);
  }
  return s;
}

TEST(ReferenceModel, AgreesWithTheEngineOnRandomFaultSequences) {
  std::mt19937_64 rng(20261217);
  std::size_t sequences = 0, frames = 0, stops = 0, runs = 0, invalid = 0, slowed = 0;
  std::vector<std::size_t> by_reason(static_cast<std::size_t>(Status::InternalError) + 1, 0);
  for (; sequences < 100000; ++sequences) {
    const Script s = randomScript(rng);
    const EngineRun e = engine(s);
    ASSERT_EQ(e.invalid_field, s.invalid_field) << "sequence " << sequences;
    if (!s.invalid_field.empty()) {
      ++invalid;
      continue;
    }
    const std::vector<Outcome> m = model(s);
    ASSERT_EQ(e.frames.size(), m.size());
    for (std::size_t f = 0; f < m.size(); ++f) {
      ASSERT_EQ(e.frames[f].reason, m[f].reason)
          << "sequence " << sequences << " frame " << f << ": engine " << toString(e.frames[f].reason) << ", model "
          << toString(m[f].reason);
      ASSERT_EQ(e.frames[f].state, m[f].state) << "sequence " << sequences << " frame " << f;
      ASSERT_NEAR(e.frames[f].scale, m[f].scale, 1e-12) << "sequence " << sequences << " frame " << f;
      if (m[f].scale > 0.0 && m[f].scale < 1.0) ++slowed;
      ++by_reason[static_cast<std::size_t>(m[f].reason)];
      (m[f].state == MonitorState::Run ? runs : stops) += 1;
      ++frames;
    }
  }
  std::printf("%zu sequences (%zu with invalid options), %zu frames: %zu RUN (%zu slowed), %zu STOP\n", sequences,
              invalid, frames, runs, slowed, stops);
  for (std::size_t k = 0; k < by_reason.size(); ++k)
    std::printf("  %-15s %zu\n", std::string(toString(static_cast<Status>(k))).c_str(), by_reason[k]);
  // Every reason the rule can give on this path was reached, and RUN too.
  for (const Status st : {Status::Ok, Status::TooClose, Status::Holding, Status::WarmingUp, Status::NonFinite,
                          Status::WrongSize, Status::BadTimestamp, Status::OutOfLimits, Status::Implausible,
                          Status::Late, Status::NoDistance, Status::InternalError})
    EXPECT_GT(by_reason[static_cast<std::size_t>(st)], 100u) << toString(st);
  EXPECT_GT(invalid, 1000u);
  EXPECT_GT(slowed, 1000u);  // the scale between creep and 1, hysteresis on the way out
}

}  // namespace
}  // namespace hriprox::scenario
