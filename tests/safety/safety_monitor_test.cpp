// The safety monitor's state machine: threshold, hysteresis, minimum stop time, every
// fail-safe reason and the conditions under which it resumes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "hriprox/safety_monitor.hpp"
#include "hriprox/error.hpp"
#include "support/monitor_cycles.hpp"

namespace hriprox {
namespace {

using testing::at;
using testing::Cycle;
using testing::feed;

TEST(SafetyMonitor, StartsStoppedUntilTheFirstTrustedFrame) {
  SafetyMonitor m;
  EXPECT_EQ(m.state(), MonitorState::Stop);
  EXPECT_EQ(m.reason(), Status::WarmingUp);
  EXPECT_EQ(at(m, 0.0, 2.0, Status::WarmingUp), MonitorState::Stop);
  EXPECT_EQ(at(m, 0.01, 2.0), MonitorState::Run);
  ASSERT_EQ(m.events().size(), 2u);  // the initial state is recorded, then the change
  EXPECT_EQ(m.events()[0].reason, Status::WarmingUp);
  EXPECT_EQ(m.events()[1].state, MonitorState::Run);
  EXPECT_EQ(m.events()[1].reason, Status::Ok);
}

TEST(SafetyMonitor, StopsBelowThresholdAndResumesAbove) {
  SafetyMonitor m;  // 0.5 m, no hysteresis, no minimum stop time
  at(m, 0.0, 1.0);
  EXPECT_EQ(m.state(), MonitorState::Run);
  EXPECT_EQ(at(m, 0.1, 0.5), MonitorState::Run);  // not below: keeps running
  EXPECT_EQ(at(m, 0.2, 0.4999), MonitorState::Stop);
  EXPECT_EQ(m.reason(), Status::TooClose);
  EXPECT_EQ(at(m, 0.3, 0.4999), MonitorState::Stop);
  EXPECT_EQ(at(m, 0.4, 0.5), MonitorState::Run);  // at the threshold is clear (rule 8, 9)
  EXPECT_EQ(m.reason(), Status::Ok);
  const auto& e = m.events();
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[1].state, MonitorState::Stop);
  EXPECT_DOUBLE_EQ(e[1].time, 0.2);
  EXPECT_DOUBLE_EQ(e[1].distance, 0.4999);
  EXPECT_EQ(e[1].link_a, "robot/W2");
  EXPECT_EQ(e[1].link_b, "human/right_hand");
  EXPECT_DOUBLE_EQ(e[2].time, 0.4);
  EXPECT_EQ(e[2].reason, Status::Ok);
}

TEST(SafetyMonitor, NegativeDistancesStop) {
  SafetyMonitor m;
  at(m, 0.0, 1.0);
  EXPECT_EQ(at(m, 0.1, -0.2), MonitorState::Stop);
  EXPECT_EQ(m.reason(), Status::TooClose);
}

TEST(SafetyMonitor, HysteresisDelaysTheResume) {
  MonitorOptions o;
  o.hysteresis = 0.1;
  SafetyMonitor m(o);
  at(m, 0.0, 1.0);
  at(m, 0.1, 0.45);
  ASSERT_EQ(m.state(), MonitorState::Stop);
  EXPECT_EQ(at(m, 0.2, 0.55), MonitorState::Stop);
  EXPECT_EQ(m.reason(), Status::TooClose);
  EXPECT_EQ(at(m, 0.3, 0.5999), MonitorState::Stop);
  EXPECT_EQ(at(m, 0.4, 0.61), MonitorState::Run);
  // Inside the band while running: keeps running.
  EXPECT_EQ(at(m, 0.5, 0.55), MonitorState::Run);
}

TEST(SafetyMonitor, MinimumStopTimeHoldsThenResumes) {
  MonitorOptions o;
  o.min_stop_time = 1.0;
  SafetyMonitor m(o);
  at(m, 0.0, 1.0);
  at(m, 1.0, 0.3);  // stop at t = 1
  EXPECT_EQ(at(m, 1.2, 0.9), MonitorState::Stop);
  EXPECT_EQ(m.reason(), Status::Holding);
  EXPECT_EQ(at(m, 1.9, 0.9), MonitorState::Stop);
  EXPECT_EQ(at(m, 2.0, 0.9), MonitorState::Run);
  // Falling below again during a hold goes back to TooClose and the hold restarts only on a
  // new stop, not on every close frame.
  at(m, 3.0, 0.2);
  at(m, 3.5, 0.9);
  EXPECT_EQ(m.reason(), Status::Holding);
  at(m, 3.7, 0.2);
  EXPECT_EQ(m.reason(), Status::TooClose);
  EXPECT_EQ(at(m, 4.0, 0.9), MonitorState::Run);
}

TEST(SafetyMonitor, EveryUpstreamFaultStopsWithItsReason) {
  for (Status fault : {Status::NonFinite, Status::OutOfLimits, Status::BadTimestamp,
                           Status::WrongSize, Status::Implausible, Status::WarmingUp}) {
    SafetyMonitor m;
    at(m, 0.0, 2.0);
    ASSERT_EQ(m.state(), MonitorState::Run);
    EXPECT_EQ(at(m, 0.1, 2.0, fault), MonitorState::Stop) << toString(fault);
    EXPECT_EQ(m.reason(), fault);
    EXPECT_TRUE(isFault(m.reason()));
    EXPECT_EQ(m.events().back().reason, fault);
    // Valid, fresh and far: resumes.
    EXPECT_EQ(at(m, 0.2, 2.0), MonitorState::Run) << toString(fault);
  }
}

TEST(SafetyMonitor, LateDataStops) {
  MonitorOptions o;
  o.timeout = 0.05;
  SafetyMonitor m(o);
  at(m, 0.0, 2.0);
  EXPECT_EQ(feed(m, {0.04, 2.0, Status::Dropped, 0.04}), MonitorState::Run);  // 40 ms old: still fresh
  EXPECT_EQ(feed(m, {0.06, 2.0, Status::Dropped, 0.06}), MonitorState::Stop);
  EXPECT_EQ(m.reason(), Status::Late);
  EXPECT_EQ(feed(m, {0.07, 2.0, Status::Dropped, std::numeric_limits<double>::quiet_NaN()}), MonitorState::Stop);
  EXPECT_EQ(m.reason(), Status::Late);  // never delivered
  EXPECT_EQ(at(m, 0.08, 2.0), MonitorState::Run);
}

TEST(SafetyMonitor, DefaultTimeoutIsOneAndAHalfPeriods) {
  SafetyMonitor m(MonitorOptions{}, 0.02);
  EXPECT_DOUBLE_EQ(m.timeout(), 0.03);
  at(m, 0.0, 2.0);
  EXPECT_EQ(feed(m, {0.02, 2.0, Status::Dropped, 0.02}), MonitorState::Run);  // one frame lost
  EXPECT_EQ(feed(m, {0.04, 2.0, Status::Dropped, 0.04}), MonitorState::Stop);  // two
  EXPECT_EQ(m.reason(), Status::Late);
  EXPECT_DOUBLE_EQ(SafetyMonitor().timeout(), 1.5 * kDefaultPeriod);
}

TEST(SafetyMonitor, FutureDatedDataIsABadTimestamp) {
  SafetyMonitor m;
  at(m, 0.0, 2.0);
  EXPECT_EQ(feed(m, {0.01, 2.0, Status::Ok, -0.005}), MonitorState::Stop);
  EXPECT_EQ(m.reason(), Status::BadTimestamp);
  EXPECT_EQ(at(m, 0.02, 2.0), MonitorState::Run);
}

TEST(SafetyMonitor, TimeMustIncrease) {
  SafetyMonitor m;
  at(m, 0.1, 2.0);
  for (const double t : {0.1, 0.05, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(at(m, t, 2.0), MonitorState::Stop) << t;
    EXPECT_EQ(m.reason(), Status::BadTimestamp) << t;
  }
  EXPECT_EQ(at(m, 0.11, 2.0), MonitorState::Run);
}

TEST(SafetyMonitor, AStopAtAnUntrustedTimeHoldsFromTheNextTrustedOne) {
  MonitorOptions o;
  o.min_stop_time = 1.0;
  SafetyMonitor m(o);
  at(m, 0.0, 2.0);
  at(m, 10.0, 2.0);
  ASSERT_EQ(m.state(), MonitorState::Run);
  at(m, std::numeric_limits<double>::quiet_NaN(), 2.0);  // stops; its time is unknown
  ASSERT_EQ(m.reason(), Status::BadTimestamp);
  EXPECT_EQ(at(m, 10.1, 2.0), MonitorState::Stop);  // the hold starts now, at 10.1
  EXPECT_EQ(m.reason(), Status::Holding);
  EXPECT_EQ(at(m, 11.0, 2.0), MonitorState::Stop);
  EXPECT_EQ(at(m, 11.1, 2.0), MonitorState::Run);
}

TEST(SafetyMonitor, InternalErrorStopsWithItsMessage) {
  SafetyMonitor m;
  at(m, 0.0, 2.0);
  EXPECT_EQ(at(m, 0.01, 2.0, Status::InternalError), MonitorState::Stop);
  EXPECT_EQ(m.reason(), Status::InternalError);
  EXPECT_EQ(m.events().back().message, "raised");
  EXPECT_EQ(at(m, 0.02, 2.0), MonitorState::Run);
  EXPECT_TRUE(m.events().back().message.empty());
}

TEST(SafetyMonitor, EveryHumanNeedsADistanceAndNoneIsMasked) {
  // Two humans: one far, one without a distance (NaN, infinity, or listed after a finite one).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [d0, d1] : std::vector<std::pair<double, double>>{
           {3.0, nan}, {nan, 3.0}, {3.0, std::numeric_limits<double>::infinity()}}) {
    SafetyMonitor m;
    HumanInput h[2];
    h[0].data = h[1].data = {Status::Ok, 0.0, true};
    h[0].distance = d0;
    h[1].distance = d1;
    MonitorInput in;
    in.robot = {Status::Ok, 0.0, true};
    in.humans = h;
    EXPECT_EQ(m.update(in), MonitorState::Stop);
    EXPECT_EQ(m.reason(), Status::NoDistance);
    EXPECT_TRUE(std::isnan(m.distance()));
    EXPECT_EQ(m.closestHuman(), -1);
  }
  // The nearer of two valid humans decides, and is named.
  SafetyMonitor m;
  HumanInput h[2];
  h[0].data = h[1].data = {Status::Ok, 0.0, true};
  h[0].distance = 3.0;
  h[1].distance = 0.2;
  h[1].link_b = "human2/hand";
  MonitorInput in;
  in.robot = {Status::Ok, 0.0, true};
  in.humans = h;
  EXPECT_EQ(m.update(in), MonitorState::Stop);
  EXPECT_EQ(m.reason(), Status::TooClose);
  EXPECT_EQ(m.closestHuman(), 1);
  EXPECT_DOUBLE_EQ(m.distance(), 0.2);
  EXPECT_EQ(m.events().back().link_b, "human2/hand");
  // No human at all: nothing is known to be far.
  SafetyMonitor alone;
  MonitorInput none;
  none.robot = {Status::Ok, 0.0, true};
  EXPECT_EQ(alone.update(none), MonitorState::Stop);
  EXPECT_EQ(alone.reason(), Status::NoDistance);
}

TEST(SafetyMonitor, InvalidOptionsAreRefusedNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto expectRefused = [](const MonitorOptions& o, double period, const std::string& field) {
    try {
      SafetyMonitor m(o, period);
      ADD_FAILURE() << "accepted, expected a refusal of " << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
  };
  for (const double v : {nan, inf, 0.0, -0.5}) {
    MonitorOptions o;
    o.threshold = v;
    expectRefused(o, 0.01, "monitor.threshold");
  }
  for (const double v : {nan, inf, -0.1}) {
    MonitorOptions o;
    o.hysteresis = v;
    expectRefused(o, 0.01, "monitor.hysteresis");
    o = MonitorOptions{};
    o.min_stop_time = v;
    expectRefused(o, 0.01, "monitor.min_stop_time");
  }
  for (const double v : {nan, inf, 0.0, -1.0}) {
    MonitorOptions o;
    o.timeout = v;
    expectRefused(o, 0.01, "monitor.timeout");
    expectRefused(MonitorOptions{}, v, "period");
  }
  MonitorOptions o;
  o.separation = SpeedSeparation{};
  o.separation->human_speed = nan;
  expectRefused(o, 0.01, "monitor.separation.human_speed");
  EXPECT_NO_THROW(SafetyMonitor(MonitorOptions{}, 0.01));
}

TEST(SafetyMonitor, MissingOrNonFiniteDistanceStops) {
  SafetyMonitor m;
  at(m, 0.0, 2.0);
  EXPECT_EQ(at(m, 0.1, std::numeric_limits<double>::quiet_NaN()), MonitorState::Stop);
  EXPECT_EQ(m.reason(), Status::NoDistance);
  at(m, 0.2, 2.0);
  EXPECT_EQ(at(m, 0.3, std::numeric_limits<double>::infinity()), MonitorState::Stop);
  EXPECT_EQ(m.reason(), Status::NoDistance);
  EXPECT_EQ(at(m, std::numeric_limits<double>::quiet_NaN(), 2.0), MonitorState::Stop);
  EXPECT_EQ(m.reason(), Status::BadTimestamp);
}

TEST(SafetyMonitor, AFaultWhileCloseResumesOnlyWhenFarEnough) {
  MonitorOptions o;
  o.hysteresis = 0.05;
  SafetyMonitor m(o);
  at(m, 0.0, 0.3);
  ASSERT_EQ(m.reason(), Status::TooClose);
  at(m, 0.1, 0.3, Status::NonFinite);
  EXPECT_EQ(m.reason(), Status::NonFinite);
  // Valid again but inside the hysteresis band: still stopped, now for the distance.
  EXPECT_EQ(at(m, 0.2, 0.52), MonitorState::Stop);
  EXPECT_EQ(m.reason(), Status::TooClose);
  EXPECT_EQ(at(m, 0.3, 0.56), MonitorState::Run);
}

TEST(SafetyMonitor, EventsOnlyOnChangesAndResetForgets) {
  SafetyMonitor m;
  for (int i = 0; i < 10; ++i) at(m, 0.01 * i, 2.0);
  EXPECT_EQ(m.events().size(), 1u);
  for (int i = 10; i < 20; ++i) at(m, 0.01 * i, 0.1);
  EXPECT_EQ(m.events().size(), 2u);
  m.reset();
  EXPECT_TRUE(m.events().empty());
  EXPECT_EQ(m.state(), MonitorState::Stop);
  EXPECT_EQ(m.reason(), Status::WarmingUp);
}

TEST(SafetyMonitor, NamesAreStable) {
  EXPECT_EQ(toString(MonitorState::Run), "RUN");
  EXPECT_EQ(toString(MonitorState::Stop), "STOP");
  EXPECT_EQ(toString(Status::TooClose), "too_close");
  EXPECT_EQ(toString(Status::Late), "late");
  EXPECT_EQ(toString(Status::Ok), "ok");
  EXPECT_EQ(toString(Status::InternalError), "internal_error");
  EXPECT_FALSE(isFault(Status::TooClose));
  EXPECT_FALSE(isFault(Status::Holding));
  EXPECT_FALSE(isFault(Status::Dropped));
  EXPECT_TRUE(isFault(Status::Late));
  // One spelling each, and it reads back.
  std::set<std::string> names;
  for (int k = 0; k <= static_cast<int>(Status::InternalError); ++k) {
    const Status st = static_cast<Status>(k);
    Status back = Status::Ok;
    ASSERT_TRUE(parseStatus(toString(st), back)) << k;
    EXPECT_EQ(back, st);
    names.insert(std::string(toString(st)));
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(Status::InternalError) + 1);
  Status dummy;
  EXPECT_FALSE(parseStatus("none", dummy));
}

}  // namespace
}  // namespace hriprox
