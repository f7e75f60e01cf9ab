// The per-frame pipeline of one actor (paper Fig. 3): joint coordinates → angular rates
// (rate estimators) → forward kinematics → link velocities → dynamic radii → world capsules.
// Contract shared by the replay, the planner service and the benchmarks.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hriprox/dynamic_radius.hpp"
#include "hriprox/geometry.hpp"
#include "hriprox/rate_estimator.hpp"
#include "hriprox/skeleton.hpp"
#include "hriprox/velocity_propagation.hpp"

namespace hriprox {

// Options of one actor's pipeline. Validated by the ActorTracker constructor (InputError
// naming the field).
struct TrackerOptions {
  RateEstimator estimator = RateEstimator::AdaptiveWindow;
  double epsilon = 0.0052;     // adaptive-window error bound (rad or m), paper §4.2
  std::vector<double> epsilon_per_coordinate;  // optional, overrides epsilon
  int max_window = 32;         // adaptive-window history length (samples)
  // Nominal sampling period Δt (s) of eq. 1's radius. The radius does not stretch when a frame
  // comes late: input staleness is the safety monitor's to detect.
  double period = 0.01;
  RadiusModel radius = RadiusModel::Paper;
  double reaction_time = 0.0;  // Conservative: extra horizon added to Δt (s)
  double max_acceleration = 0.0;  // Conservative: bound on |a| (m/s²), adds ½·a·T²
  // Reachable: the limits of every bone (in bone order), or empty for `limits` on all bones.
  MotionLimits limits;
  std::vector<MotionLimits> bone_limits;
  // Angular coordinates are unwrapped before estimation (±π wraps, 2π jumps, and the twin
  // representation of Euler triples: see angle_unwrap.hpp). Off only to study raw input.
  bool unwrap_angles = true;
};

// Why a frame was refused (the tracker keeps its last good state).
enum class FrameStatus { Accepted, NonFinite, WrongSize, TimeNotIncreasing };
std::string_view toString(FrameStatus status);

// One actor's per-frame state. Each accepted frame: unwrap angles → estimate coordinate
// rates → forward kinematics → node and bone velocities (world) → dynamic radii → capsules.
// The base's own velocity is the finite difference of the last two accepted base poses (zero
// for a fixed base). All buffers are sized in the constructor: push() never allocates.
// Before warm-up (first frame) the rates are zero, so the radii are the surface radii: a
// safety monitor should not trust an actor that is not warmed up.
class ActorTracker {
 public:
  // Throws InputError for a null or empty skeleton or invalid options (the field named).
  ActorTracker(std::shared_ptr<const Skeleton> skeleton, TrackerOptions options);

  // One frame: timestamp (s), joint coordinates in skeleton order (rad / m), and the actor's
  // base (root parent) pose in the world. Refused frames change nothing.
  FrameStatus push(double time, std::span<const double> q, const Eigen::Isometry3d& base);
  // Forgets the history (e.g. after a gap in the input); the next frame starts afresh.
  void reset();

  // True once the estimators have enough history to give a rate (at least 2 frames).
  bool warmedUp() const;
  double time() const;  // of the last accepted frame; NaN before the first
  const TrackerOptions& options() const;

  const Skeleton& skeleton() const;
  std::span<const Capsule> capsules() const;       // one per bone, dynamic radii, world frame
  std::span<const double> surfaceRadii() const;    // one per bone
  std::span<const double> linkSpeeds() const;      // |v| per bone (m/s), larger end speed
  std::span<const Eigen::Vector3d> angularVelocities() const;  // ω per bone's node, world
  std::span<const double> rates() const;           // estimated coordinate rates
  std::span<const Eigen::Isometry3d> poses() const;  // node poses, world
  // Extensions for diagnostics and plots (same frame as above).
  std::span<const double> coordinates() const;  // the unwrapped q fed to the estimators
  std::span<const int> windows() const;         // estimator window n per coordinate
  std::span<const NodeVelocity> nodeVelocities() const;  // per node, world
  std::span<const BoneVelocity> boneVelocities() const;  // per bone, world
  const NodeVelocity& baseVelocity() const;               // finite difference of the base

  // Copies are deep and independent (one per thread); the skeleton is shared, immutable.
  ActorTracker(const ActorTracker& other);
  ActorTracker& operator=(const ActorTracker& other);
  ActorTracker(ActorTracker&&) noexcept;
  ActorTracker& operator=(ActorTracker&&) noexcept;
  ~ActorTracker();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hriprox
