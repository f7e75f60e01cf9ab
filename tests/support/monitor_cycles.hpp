// One monitor cycle with one human, for the monitor's unit tests: the robot's and the human's
// data fresh and warmed up unless the cycle says otherwise.
#pragma once

#include "hriprox/safety_monitor.hpp"

namespace hriprox::testing {

struct Cycle {
  double time = 0.0;      // s
  double distance = 2.0;  // m
  // The human's frame status. WarmingUp: the human is not warmed up; InternalError: a step of
  // the cycle raised (MonitorInput::fault).
  Status status = Status::Ok;
  double data_age = 0.0;  // s, of the human's data (NaN: never delivered)
  double robot_speed = 0.0;  // m/s, commanded: the fastest link's and toward the human
};

inline MonitorState feed(SafetyMonitor& m, const Cycle& c) {
  HumanInput h;
  h.data.frame = c.status == Status::WarmingUp || c.status == Status::InternalError ? Status::Ok : c.status;
  h.data.data_time = c.time - c.data_age;
  h.data.warmed_up = c.status != Status::WarmingUp;
  h.distance = c.distance;
  h.link_a = "robot/W2";
  h.link_b = "human/right_hand";
  h.robot_speed = c.robot_speed;  // toward the human (RobotSpeed::Directed) as well as the fastest link
  MonitorInput in;
  in.time = c.time;
  if (c.status == Status::InternalError) {
    in.fault = Status::InternalError;
    in.message = "raised";
  }
  in.robot = {Status::Ok, c.time, true};
  in.humans = {&h, 1};
  in.robot_speed = c.robot_speed;
  return m.update(in);
}

inline MonitorState at(SafetyMonitor& m, double t, double d, Status status = Status::Ok) {
  return feed(m, {t, d, status});
}

}  // namespace hriprox::testing
