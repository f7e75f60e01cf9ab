// Speed scaling (speed and separation monitoring, ISO/TS 15066): the closed-form scale against a
// numerical root of S_p and against CNR ssm_safety's speed limit, the zones, the creep
// fraction, hysteresis on the way out, and every fail-safe reason still stopping (s = 0).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "hriprox/error.hpp"
#include "hriprox/safety_monitor.hpp"
#include "hriprox/separation_distance.hpp"
#include "support/monitor_cycles.hpp"

namespace hriprox {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The largest s in [0, 1] with S_p(s·v) + s·m <= d, by bisection on S_p itself.
double bisectedScale(const SpeedSeparation& p, double d, double v, double m) {
  const auto f = [&](double s) { return protectiveSeparation(p, s * v) + s * m - d; };
  if (f(0.0) > 0.0) return 0.0;
  if (f(1.0) <= 0.0) return 1.0;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200 && hi - lo > 1e-16; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) <= 0.0 ? lo : hi) = mid;
  }
  return lo;
}

TEST(SpeedScale, ClosedFormIsTheNumericalRoot) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  int slowed = 0;
  for (int k = 0; k < 20000; ++k) {
    SpeedSeparation p;
    p.human_speed = 2.0 * u(rng);
    p.reaction_time = 0.3 * u(rng);
    p.stopping_time = 0.6 * u(rng);
    p.intrusion = 0.2 * u(rng);
    p.uncertainty = 0.1 * u(rng);
    p.deceleration = k % 2 ? 0.5 + 5.0 * u(rng) : 0.0;  // both forms of S_p
    const double v = k % 17 == 0 ? 0.0 : 3.0 * u(rng);
    const double m = k % 3 == 0 ? 0.0 : 0.3 * u(rng);
    const double d = 3.0 * u(rng) - 0.2;
    const double s = speedScale(p, d, v, m);
    const double root = bisectedScale(p, d, v, m);
    ASSERT_GE(s, 0.0);
    ASSERT_LE(s, 1.0);
    worst = std::max(worst, std::abs(s - root));
    ASSERT_NEAR(s, root, 1e-12) << k << ": d " << d << " v " << v << " m " << m << " a " << p.deceleration;
    // A robot allowed to move keeps S_p (to rounding).
    if (s > 0.0) {
      EXPECT_LE(protectiveSeparation(p, s * v) + s * m, d + 1e-12) << k;
    }
    if (s > 0.0 && s < 1.0) ++slowed;
  }
  EXPECT_GT(slowed, 5000);
  EXPECT_LE(worst, 3e-15);  // the README's "to 3e-15"
  std::printf("closed form vs bisection: worst |s - root| = %.3g over 20000 cases (%d slowed)\n", worst, slowed);
}

// With a braking deceleration a and margin 0, s·v_r is the speed limit of CNR's ssm_safety:
// v_max(d) = sqrt(v_h² + (a·T_r)² − 2a·C + 2a·d) − (a·T_r + v_h).
TEST(SpeedScale, BrakingFormIsTheSpeedLimitOfSsmSafety) {
  SpeedSeparation p;
  p.human_speed = 1.6;
  p.reaction_time = 0.15;
  p.intrusion = 0.1;
  p.deceleration = 2.5;
  const double v = 5.0;  // fast enough never to be the limit below
  for (const double d : {0.35, 0.5, 0.8, 1.2, 2.0}) {
    const double a = p.deceleration;
    const double limit = std::sqrt(p.human_speed * p.human_speed + a * p.reaction_time * a * p.reaction_time -
                                   2.0 * a * p.intrusion + 2.0 * a * d) -
                         (a * p.reaction_time + p.human_speed);
    ASSERT_GT(limit, 0.0) << d;
    EXPECT_NEAR(speedScale(p, d, v) * v, limit, 1e-12) << d;
  }
}

TEST(SpeedScale, EdgeCases) {
  const SpeedSeparation p;  // S_p(0) = 0.64 m, slope 0.25 s
  EXPECT_EQ(speedScale(p, 0.63, 0.0), 0.0);  // too close even at rest
  EXPECT_EQ(speedScale(p, 0.641, 0.0), 1.0);  // at rest and clear
  EXPECT_NEAR(speedScale(p, 0.64, 1.0), 0.0, 1e-12);
  EXPECT_NEAR(speedScale(p, 0.765, 1.0), 0.5, 1e-12);  // 0.64 + 0.25 × 0.5
  EXPECT_EQ(speedScale(p, 0.891, 1.0), 1.0);
  EXPECT_EQ(speedScale(p, 0.7, -1.0), 1.0);  // moving away counts as at rest
  // margin 0.1 m: full speed only at 0.99 m, and s = (d − 0.64) / (0.25 + 0.1) below.
  EXPECT_EQ(speedScale(p, 0.991, 1.0, 0.1), 1.0);
  EXPECT_NEAR(speedScale(p, 0.815, 1.0, 0.1), 0.5, 1e-12);
  for (const double bad : {kNaN, std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(speedScale(p, bad, 1.0), 0.0);
    EXPECT_EQ(speedScale(p, 1.0, bad), 0.0);
  }
  SpeedSeparation braking;
  braking.human_speed = 0.0;
  braking.reaction_time = 0.0;
  braking.deceleration = 1.0;
  EXPECT_EQ(speedScale(braking, 0.0, 1.0), 0.0);  // S_p(s) = s²/2 <= 0 only at rest
  EXPECT_NEAR(speedScale(braking, 0.125, 1.0), 0.5, 1e-12);
}

MonitorOptions scaled(double creep = 0.1, double margin = 0.0, double hysteresis = 0.0) {
  MonitorOptions o;
  o.separation = SpeedSeparation{};  // S_p(v) = 0.64 + 0.25·v
  o.scaling = SpeedScaling{creep, margin};
  o.hysteresis = hysteresis;
  return o;
}

MonitorState at(SafetyMonitor& m, double t, double d, double v, Status status = Status::Ok) {
  return testing::feed(m, {t, d, status, 0.0, v});
}

TEST(SpeedScalingMonitor, ZonesFollowTheScale) {
  SafetyMonitor m(scaled());
  EXPECT_EQ(m.zone(), Zone::Stop);
  EXPECT_EQ(m.speedScale(), 0.0);
  // At 2 m/s toward the human S_p is 1.14 m: beyond it full speed.
  EXPECT_EQ(at(m, 0.0, 1.2, 2.0), MonitorState::Run);
  EXPECT_EQ(m.zone(), Zone::Full);
  EXPECT_EQ(m.speedScale(), 1.0);
  // 0.89 m allows 1 m/s: half speed.
  EXPECT_EQ(at(m, 0.1, 0.89, 2.0), MonitorState::Run);
  EXPECT_EQ(m.zone(), Zone::Slow);
  EXPECT_NEAR(m.speedScale(), 0.5, 1e-12);
  // The threshold is where the scale reaches creep: S_p(0.1 × 2 m/s) = 0.69 m.
  EXPECT_DOUBLE_EQ(m.threshold(), 0.69);
  EXPECT_EQ(at(m, 0.2, 0.70, 2.0), MonitorState::Run);
  EXPECT_NEAR(m.speedScale(), 0.12, 1e-12);
  // Below creep (0.68 m allows 0.16 m/s = 0.08 of 2 m/s) it stops, as the fixed monitor would.
  EXPECT_EQ(at(m, 0.3, 0.68, 2.0), MonitorState::Stop);
  EXPECT_EQ(m.reason(), Status::TooClose);
  EXPECT_EQ(m.zone(), Zone::Stop);
  EXPECT_EQ(m.speedScale(), 0.0);
  // The same distance with the robot's path turned away (directed speed < 0): full speed.
  EXPECT_EQ(at(m, 0.4, 0.68, -2.0), MonitorState::Run);
  EXPECT_EQ(m.zone(), Zone::Full);
  // Each change of zone is an event, with the scale.
  const auto& e = m.events();
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0].zone, Zone::Full);
  EXPECT_EQ(e[1].zone, Zone::Slow);
  EXPECT_NEAR(e[1].speed_scale, 0.5, 1e-12);
  EXPECT_EQ(e[1].state, MonitorState::Run);
  EXPECT_EQ(e[2].zone, Zone::Stop);
  EXPECT_EQ(e[3].zone, Zone::Full);
  EXPECT_EQ(e[3].reason, Status::Ok);
}

TEST(SpeedScalingMonitor, MarginAsksForRoomAtFullSpeed) {
  SafetyMonitor m(scaled(0.1, 0.2));
  EXPECT_EQ(at(m, 0.0, 0.9, 1.0), MonitorState::Run);  // S_p(1) = 0.89 m, not 0.89 + 0.2
  EXPECT_EQ(m.zone(), Zone::Slow);
  EXPECT_NEAR(m.speedScale(), 0.26 / 0.45, 1e-12);
  EXPECT_EQ(at(m, 0.1, 1.1, 1.0), MonitorState::Run);
  EXPECT_EQ(m.zone(), Zone::Full);
}

TEST(SpeedScalingMonitor, HysteresisOnTheWayOut) {
  SafetyMonitor m(scaled(0.1, 0.0, 0.05));
  at(m, 0.0, 2.0, 1.0);
  ASSERT_EQ(m.zone(), Zone::Full);
  // Down at once: 0.765 m allows half speed.
  at(m, 0.1, 0.765, 1.0);
  EXPECT_NEAR(m.speedScale(), 0.5, 1e-12);
  // Up only as far as d − 0.05 allows: at 0.84 m, s(0.79) = 0.6, not s(0.84) = 0.8.
  at(m, 0.2, 0.84, 1.0);
  EXPECT_NEAR(m.speedScale(), 0.6, 1e-12);
  // Back a little (0.83 m): s(0.78) = 0.56 is below the last 0.6, which s(0.83) = 0.76 allows: 0.6 holds.
  at(m, 0.3, 0.83, 1.0);
  EXPECT_NEAR(m.speedScale(), 0.6, 1e-12);
  // At 0.9 m the robot may run at full speed, but the way out needs 0.94 m.
  at(m, 0.4, 0.9, 1.0);
  EXPECT_EQ(m.zone(), Zone::Slow);
  EXPECT_NEAR(m.speedScale(), 0.84, 1e-12);
  at(m, 0.5, 0.95, 1.0);
  EXPECT_EQ(m.zone(), Zone::Full);
  // A stop resumes only where s(d − 0.05) reaches creep: 0.665 + 0.05 = 0.715 m.
  at(m, 0.6, 0.66, 1.0);
  ASSERT_EQ(m.state(), MonitorState::Stop);
  EXPECT_EQ(at(m, 0.7, 0.70, 1.0), MonitorState::Stop);
  EXPECT_EQ(m.reason(), Status::TooClose);
  EXPECT_EQ(at(m, 0.8, 0.72, 1.0), MonitorState::Run);
  EXPECT_NEAR(m.speedScale(), 0.12, 1e-12);  // s(0.67), the way out
  EXPECT_EQ(m.zone(), Zone::Slow);
}

TEST(SpeedScalingMonitor, EveryFaultStops) {
  for (const Status fault : {Status::NonFinite, Status::WrongSize, Status::BadTimestamp, Status::OutOfLimits,
                             Status::Implausible, Status::InternalError, Status::WarmingUp}) {
    SafetyMonitor m(scaled());
    at(m, 0.0, 3.0, 1.0);
    ASSERT_EQ(m.zone(), Zone::Full);
    EXPECT_EQ(at(m, 0.1, 3.0, 1.0, fault), MonitorState::Stop) << toString(fault);
    EXPECT_EQ(m.reason(), fault == Status::WarmingUp ? Status::WarmingUp : fault);
    EXPECT_EQ(m.speedScale(), 0.0) << toString(fault);
    EXPECT_EQ(m.zone(), Zone::Stop) << toString(fault);
  }
  SafetyMonitor m(scaled());
  at(m, 0.0, 3.0, 1.0);
  // Late data, no distance, an untrusted speed.
  EXPECT_EQ(testing::feed(m, {0.1, 3.0, Status::Ok, 1.0, 1.0}), MonitorState::Stop);
  EXPECT_EQ(m.reason(), Status::Late);
  EXPECT_EQ(m.speedScale(), 0.0);
  EXPECT_EQ(at(m, 0.2, kNaN, 1.0), MonitorState::Stop);
  EXPECT_EQ(m.reason(), Status::NoDistance);
  EXPECT_EQ(at(m, 0.3, 3.0, kNaN), MonitorState::Stop);
  EXPECT_EQ(m.reason(), Status::NonFinite);
  EXPECT_EQ(m.speedScale(), 0.0);
}

TEST(SpeedScalingMonitor, DirectedAndMagnitudeSpeeds) {
  // One human, the robot's fastest link at 2 m/s but only 0.4 m/s toward the human.
  HumanInput h;
  h.data = {Status::Ok, 0.0, true};
  h.distance = 0.85;
  h.robot_speed = 0.4;
  MonitorInput in;
  in.robot = {Status::Ok, 0.0, true};
  in.humans = {&h, 1};
  in.robot_speed = 2.0;
  MonitorOptions o = scaled();
  SafetyMonitor directed(o);
  directed.update(in);
  EXPECT_EQ(directed.speedScale(), 1.0);  // S_p(0.4) = 0.74 m
  EXPECT_DOUBLE_EQ(directed.robotSpeed(), 0.4);
  o.robot_speed = RobotSpeed::Magnitude;
  SafetyMonitor magnitude(o);
  magnitude.update(in);
  EXPECT_NEAR(magnitude.speedScale(), 0.42, 1e-12);  // (0.85 − 0.64) / (0.25 × 2)
  EXPECT_DOUBLE_EQ(magnitude.robotSpeed(), 2.0);
}

TEST(SpeedScalingMonitor, MostRestrictiveHumanWins) {
  HumanInput h[2];
  for (HumanInput& x : h) x.data = {Status::Ok, 0.0, true};
  h[0].distance = 0.80;  // closer, but the robot moves away from it
  h[0].robot_speed = -1.0;
  h[1].distance = 0.90;  // further, approached at 1.5 m/s: S_p 1.015 m
  h[1].robot_speed = 1.5;
  MonitorInput in;
  in.robot = {Status::Ok, 0.0, true};
  in.humans = {h, 2};
  SafetyMonitor m(scaled());
  m.update(in);
  EXPECT_NEAR(m.speedScale(), 0.26 / 0.375, 1e-12);
  // The record's speed and threshold are those of the human that sets the scale.
  EXPECT_DOUBLE_EQ(m.robotSpeed(), 1.5);
  EXPECT_DOUBLE_EQ(m.threshold(), 0.64 + 0.25 * 0.15);
  EXPECT_DOUBLE_EQ(m.distance(), 0.80);  // the smallest distance, as always
}

TEST(SpeedScalingMonitor, WithoutScalingTheScaleIsAllOrNothing) {
  SafetyMonitor fixed;
  at(fixed, 0.0, 0.6, 1.0);
  EXPECT_EQ(fixed.speedScale(), 1.0);
  EXPECT_EQ(fixed.zone(), Zone::Full);
  at(fixed, 0.1, 0.4, 1.0);
  EXPECT_EQ(fixed.speedScale(), 0.0);
  EXPECT_EQ(fixed.zone(), Zone::Stop);
  MonitorOptions o;
  o.separation = SpeedSeparation{};
  SafetyMonitor stop_only(o);
  at(stop_only, 0.0, 0.88, 1.0);  // below S_p(1) = 0.89 m: stop, no slowing
  EXPECT_EQ(stop_only.state(), MonitorState::Stop);
  at(stop_only, 0.1, 0.9, 1.0);
  EXPECT_EQ(stop_only.speedScale(), 1.0);
}

TEST(SpeedScalingMonitor, OptionsAreChecked) {
  const auto field = [](const MonitorOptions& o) {
    try {
      SafetyMonitor m(o);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("accepted");
  };
  MonitorOptions o;
  o.scaling = SpeedScaling{};
  EXPECT_EQ(field(o), "monitor.scaling");  // without separation
  for (const double creep : {0.0, -0.1, 1.5, kNaN})
    EXPECT_EQ(field(scaled(creep)), "monitor.scaling.creep") << creep;
  for (const double margin : {-0.1, kNaN, std::numeric_limits<double>::infinity()})
    EXPECT_EQ(field(scaled(0.1, margin)), "monitor.scaling.margin") << margin;
  o = scaled();
  o.separation->deceleration = -1.0;
  EXPECT_EQ(field(o), "monitor.separation.deceleration");
  EXPECT_EQ(field(scaled(1.0)), "accepted");
}

TEST(SpeedScalingMonitor, ZoneNamesRoundTrip) {
  for (const Zone z : {Zone::Stop, Zone::Slow, Zone::Full}) {
    Zone back = Zone::Stop;
    ASSERT_TRUE(parseZone(toString(z), back));
    EXPECT_EQ(back, z);
  }
  Zone z;
  EXPECT_FALSE(parseZone("SLOW", z));
}

}  // namespace
}  // namespace hriprox
