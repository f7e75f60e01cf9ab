// The FCL capsule backend: every link is an fcl::Capsuled (an fcl::Sphered while its segment
// has zero length) and distances come from FCL 0.7's narrow phase, pair by pair or through
// one dynamic AABB tree per actor. FCL itself stays behind this header (pimpl).
#pragma once

#include <memory>

#include "hriprox/proximity_backend.hpp"

namespace hriprox {

enum class FclMode {
  Pairwise,    // fcl::distance for every enabled human-link × robot-link pair
  BroadPhase,  // one fcl::DynamicAABBTreeCollisionManagerd per actor, manager vs manager
};

// How the FCL results are used, and why (FCL 0.7.0 as Debian ships it; the issue numbers are
// those of github.com/flexible-collision-library/fcl):
// - enable_signed_distance stays off: on, the libccd solver replaces the exact capsule routine
//   by an iterative GJK/EPA one (FCL #294, #337), and the independent solver aborts on
//   overlapping capsules (FCL #541, #584).
//   Off, FCL's capsule–capsule routine returns the true negative distance when they overlap.
// - FCL's sphere–sphere and sphere–capsule routines return exactly −1 (and no witness points)
//   whenever the shapes touch or overlap (the comment in FCL's narrowphase/detail/
//   primitive_shape_algorithm/sphere_capsule-inl.h says so). For those pairs the backend computes the signed
//   distance itself with the exact formula |core_a − core_b| − r_a − r_b (hriprox's closed-form
//   kernel); separated sphere pairs keep FCL's answer.
// - A fresh fcl::DistanceResultd per pair: a reused one keeps its old minimum.
// - Link AABBs are set tight (min/max of the end points ± radius) after every pose change,
//   instead of FCL's rotation-invariant cube, so the broad phase prunes more; the managers are
//   then refitted with update().
// s and t are recovered by projecting FCL's witness points on the capsule axes (exact: the
// witness point of a capsule projects onto its core's closest point); the normal is the unit
// vector between those core points.
//
// Minimum queries use FCL as well as we found it can be used (the fair peer of the analytic
// backend), each part switchable to measure what it brings:
// - two_pass: FCL distances only (no post-processing into s, t and normal) for every pair,
//   then the full answer for the winning pair alone;
// - coherence_seed: last frame's winning pair of this actor pair is evaluated first and its
//   distance is the broad phase's first pruning bound (the analytic backend's temporal
//   coherence). Answers are the same either way.
struct FclTuning {
  bool two_pass = true;
  bool coherence_seed = true;
};

class FclBackend final : public ProximityBackend {
 public:
  explicit FclBackend(FclMode mode = FclMode::Pairwise, FclTuning tuning = {});
  FclBackend(const FclBackend& other);
  FclBackend& operator=(const FclBackend&) = delete;
  ~FclBackend() override;

  std::string_view name() const override;
  std::unique_ptr<ProximityBackend> clone() const override;
  // Exact within 5e-8 of the scene scale plus 5e-7 m: FCL's segment routine compares squared
  // lengths and determinants with absolute epsilons, so nearly parallel, crossing and
  // shared-end segments lose accuracy (measured in hriprox/backends.hpp's table).
  Accuracy accuracy() const override { return Accuracy::exact(5e-8, 5e-7); }
  FclMode mode() const { return mode_; }
  const FclTuning& tuning() const { return tuning_; }

 protected:
  void onActorAdded(ActorId id) override;
  void onActorRemoved(ActorId id) override;
  void onActorUpdated(ActorId id) override;
  void computeDistance(ActorId a, ActorId b, const DistanceRequest& request,
                       DistanceResult& result) override;

 private:
  struct Impl;
  FclMode mode_;
  FclTuning tuning_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hriprox
