#include "hriprox/safety_monitor.hpp"

#include <cmath>

#include "hriprox/error.hpp"

namespace hriprox {

std::string_view toString(MonitorState state) { return state == MonitorState::Run ? "RUN" : "STOP"; }

void validate(const MonitorOptions& o, double period, const std::string& source) {
  auto fail = [&](const char* field, const char* expected) { throw InputError(source, 0, field, expected); };
  if (!(std::isfinite(o.threshold) && o.threshold > 0.0)) fail("monitor.threshold", "a finite distance > 0 (m)");
  if (!(std::isfinite(o.hysteresis) && o.hysteresis >= 0.0)) fail("monitor.hysteresis", "a finite distance >= 0 (m)");
  if (!(std::isfinite(o.min_stop_time) && o.min_stop_time >= 0.0))
    fail("monitor.min_stop_time", "a finite time >= 0 (s)");
  if (o.timeout && !(std::isfinite(*o.timeout) && *o.timeout > 0.0)) fail("monitor.timeout", "a finite time > 0 (s)");
  if (!(std::isfinite(period) && period > 0.0)) fail("period", "a finite sampling period > 0 (s)");
  if (o.separation) {
    try {
      validate(*o.separation, "monitor.separation");
    } catch (const InputError& e) {
      if (source.empty()) throw;
      throw InputError(source, 0, e.field(), e.expected());
    }
  }
}

SafetyMonitor::SafetyMonitor(MonitorOptions options, double period) : options_(std::move(options)) {
  validate(options_, period);
  timeout_ = options_.timeout ? *options_.timeout : 1.5 * period;
  threshold_ = initialThreshold();
  events_.reserve(64);
}

// Before the first cycle the robot stands still.
double SafetyMonitor::initialThreshold() const {
  return options_.separation ? protectiveSeparation(*options_.separation, 0.0) : options_.threshold;
}

void SafetyMonitor::reset() {
  state_ = MonitorState::Stop;
  reason_ = Status::WarmingUp;
  stop_since_ = -std::numeric_limits<double>::infinity();
  last_time_ = -std::numeric_limits<double>::infinity();
  threshold_ = initialThreshold();
  distance_ = std::numeric_limits<double>::quiet_NaN();
  closest_ = -1;
  events_.clear();
  started_ = false;
}

// Rule 4 for one actor.
Status SafetyMonitor::freshness(const ActorInput& actor, double time) const {
  if (std::isnan(actor.data_time)) return Status::Late;
  if (actor.data_time > time) return Status::BadTimestamp;
  if (!(time - actor.data_time <= timeout_)) return Status::Late;
  return Status::Ok;
}

// The rule of the header, line by line; returns the cycle's reason (Ok: RUN).
Status SafetyMonitor::judge(const MonitorInput& in) {
  // The smallest distance over the humans; one human without a distance makes it NaN.
  distance_ = std::numeric_limits<double>::quiet_NaN();
  closest_ = -1;
  if (!in.humans.empty()) {
    double d = std::numeric_limits<double>::infinity();
    int closest = -1;
    for (std::size_t k = 0; k < in.humans.size() && closest != -2; ++k) {
      const double dk = in.humans[k].distance;
      if (!std::isfinite(dk)) closest = -2;
      else if (dk < d) d = dk, closest = static_cast<int>(k);
    }
    if (closest >= 0) distance_ = d, closest_ = closest;
  }

  if (in.fault != Status::Ok) return in.fault;                                         // 1
  if (!(std::isfinite(in.time) && in.time > last_time_)) return Status::BadTimestamp;  // 2
  if (isFault(in.robot.frame)) return in.robot.frame;                                  // 3
  for (const HumanInput& h : in.humans)
    if (isFault(h.data.frame)) return h.data.frame;
  if (const Status s = freshness(in.robot, in.time); s != Status::Ok) return s;  // 4
  for (const HumanInput& h : in.humans)
    if (const Status s = freshness(h.data, in.time); s != Status::Ok) return s;
  if (!in.robot.warmed_up) return Status::WarmingUp;  // 5
  for (const HumanInput& h : in.humans)
    if (!h.data.warmed_up) return Status::WarmingUp;
  if (std::isnan(distance_)) return Status::NoDistance;  // 6
  if (options_.separation) {                             // 7
    if (!(std::isfinite(in.robot_speed) && in.robot_speed >= 0.0)) return Status::NonFinite;
    threshold_ = protectiveSeparation(*options_.separation, in.robot_speed);
  }
  if (!(distance_ >= threshold_)) return Status::TooClose;  // 8
  if (state_ == MonitorState::Stop) {
    if (!(distance_ >= threshold_ + options_.hysteresis)) return Status::TooClose;  // 9
    if (in.time - stop_since_ < options_.min_stop_time) return Status::Holding;     // 10
  }
  return Status::Ok;
}

MonitorState SafetyMonitor::update(const MonitorInput& input) {
  const bool time_trusted = std::isfinite(input.time) && input.time > last_time_;
  // A stop that began at an untrusted time counts from the first trusted one after it.
  if (time_trusted && state_ == MonitorState::Stop && std::isnan(stop_since_)) stop_since_ = input.time;
  const Status reason = judge(input);
  if (time_trusted) last_time_ = input.time;
  setState(input, reason == Status::Ok ? MonitorState::Run : MonitorState::Stop, reason, time_trusted);
  return state_;
}

void SafetyMonitor::setState(const MonitorInput& input, MonitorState state, Status reason, bool time_trusted) {
  if (started_ && state == state_ && reason == reason_) return;
  if (state == MonitorState::Stop && state_ == MonitorState::Run)
    stop_since_ = time_trusted ? input.time : std::numeric_limits<double>::quiet_NaN();
  started_ = true;
  state_ = state;
  reason_ = reason;
  MonitorEvent& e = events_.emplace_back();
  e.time = input.time;
  e.state = state;
  e.reason = reason;
  e.distance = distance_;
  if (closest_ >= 0) {
    e.link_a = input.humans[static_cast<std::size_t>(closest_)].link_a;
    e.link_b = input.humans[static_cast<std::size_t>(closest_)].link_b;
  }
  if (reason == Status::InternalError) e.message = input.message;
}

}  // namespace hriprox
