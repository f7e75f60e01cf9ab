// The dynamic-volume pipeline on real motion capture (Boxing_Toes.bvh, 100 fps, mapped onto
// the gypsy18 human): velocities from central-difference joint rates against central
// differences of the bone end points, the tracker accepting every frame with plausible
// speeds, and the two estimators compared on the recorded link speeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "hriprox/actor_tracker.hpp"
#include "hriprox/angle_unwrap.hpp"
#include "hriprox/forward_kinematics.hpp"
#include "support/boxing_capture.hpp"

namespace {

using namespace hriprox;

struct Recorded {
  std::shared_ptr<const Skeleton> skeleton;
  double dt = 0.0;
  std::vector<std::vector<double>> frames;  // unwrapped along time
};

const Recorded& recorded() {
  static const Recorded r = [] {
    Recorded out;
    const io::MappedMotion& mapped = hriprox::testing::boxingToesOnGypsy18();
    out.skeleton = std::make_shared<const Skeleton>(mapped.skeleton);
    out.dt = mapped.frame_time;
    for (std::size_t k = 0; k < mapped.frame_count; ++k) {
      const auto f = mapped.frame(k);
      out.frames.emplace_back(f.begin(), f.end());
    }
    const Skeleton& s = *out.skeleton;
    for (std::size_t k = 1; k < out.frames.size(); ++k)
      for (std::size_t i = 0; i < s.coordinateCount(); ++i)
        if (s.coordinates()[i].angular) out.frames[k][i] = unwrapAngle(out.frames[k - 1][i], out.frames[k][i]);
    return out;
  }();
  return r;
}

bool haveData() { return hriprox::testing::haveBoxingToes(); }

TEST(RecordedMotion, PropagatedVelocitiesMatchDifferencesOfBonePositions) {
  if (!haveData()) GTEST_SKIP() << "no " << hriprox::testing::kBoxingToesBvh;
  const Recorded& r = recorded();
  const Skeleton& s = *r.skeleton;
  const std::size_t nodes = s.nodes().size(), bones = s.bones().size(), n = s.coordinateCount();
  std::vector<Eigen::Isometry3d> poses(nodes), prev(nodes), next(nodes);
  std::vector<Capsule> cap_prev(bones), cap_next(bones);
  std::vector<NodeVelocity> nv(nodes);
  std::vector<BoneVelocity> bv(bones);
  std::vector<double> rate(n);
  std::vector<double> errors;
  const Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  for (std::size_t k = 1; k + 1 < r.frames.size(); ++k) {
    for (std::size_t i = 0; i < n; ++i) rate[i] = (r.frames[k + 1][i] - r.frames[k - 1][i]) / (2 * r.dt);
    forwardKinematics(s, r.frames[k], base, poses);
    forwardKinematics(s, r.frames[k - 1], base, prev);
    forwardKinematics(s, r.frames[k + 1], base, next);
    boneCapsules(s, prev, cap_prev);
    boneCapsules(s, next, cap_next);
    propagateVelocities(s, r.frames[k], rate, base, {}, poses, nv);
    boneVelocities(s, poses, nv, bv);
    for (std::size_t b = 0; b < bones; ++b) {
      const Eigen::Vector3d v = (cap_next[b].b - cap_prev[b].b) / (2 * r.dt);
      if (v.norm() > 0.05) errors.push_back((bv[b].end - v).norm() / v.norm());
    }
  }
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2], p95 = errors[errors.size() * 95 / 100];
  std::printf("Boxing_Toes, %zu frames: bone-end velocity vs central difference of positions (|v| > 5 cm/s, %zu "
              "samples): median relative error %.2e, 95th percentile %.2e\n",
              r.frames.size(), errors.size(), median, p95);
  // Both sides are second-order approximations of the same derivative at 100 fps; they part
  // where the capture is jerky (measured: median 0.46 %, 95th percentile 5.8 %). The exact
  // proof is velocity_propagation_test; this checks the pipeline on real data end to end.
  EXPECT_LT(median, 1e-2);
  EXPECT_LT(p95, 0.1);
}

TEST(RecordedMotion, TrackerAcceptsEveryFrameWithPlausibleSpeeds) {
  if (!haveData()) GTEST_SKIP() << "no " << hriprox::testing::kBoxingToesBvh;
  const Recorded& r = recorded();
  std::printf("%-26s %12s %12s %12s\n", "estimator", "mean speed", "max speed", "max radius+");
  std::vector<double> mean_speed;
  double fastest = 0.0;
  for (const RateEstimator e : {RateEstimator::FiniteDifference, RateEstimator::AdaptiveWindow,
                                RateEstimator::AdaptiveWindowBestFit}) {
    TrackerOptions o;
    o.estimator = e;
    o.radius.period = r.dt;
    ActorTracker tracker(r.skeleton, o);
    double max_speed = 0.0, sum = 0.0, max_growth = 0.0;
    std::size_t count = 0;
    for (std::size_t k = 0; k < r.frames.size(); ++k) {
      ASSERT_EQ(tracker.push(static_cast<double>(k) * r.dt, r.frames[k], Eigen::Isometry3d::Identity()),
                Status::Ok);
      if (k < 2) continue;
      for (std::size_t b = 0; b < tracker.capsules().size(); ++b) {
        const double speed = tracker.linkSpeeds()[b];
        ASSERT_TRUE(std::isfinite(speed));
        ASSERT_GE(tracker.capsules()[b].radius, tracker.surfaceRadii()[b]);
        max_speed = std::max(max_speed, speed);
        max_growth = std::max(max_growth, tracker.capsules()[b].radius - tracker.surfaceRadii()[b]);
        sum += speed;
        ++count;
      }
    }
    mean_speed.push_back(sum / static_cast<double>(count));
    std::printf("%-26s %10.3f m/s %10.3f m/s %10.4f m\n", std::string(toString(e)).c_str(), mean_speed.back(),
                max_speed, max_growth);
    // A boxer's fist peaks near 10 m/s; anything far beyond means a wrap got through. The
    // default jump bound (actor_tracker.hpp) keeps a margin of 2.2 over the fastest bone
    // (measured 8.5, 8.6 and 8.9 m/s with the three estimators).
    EXPECT_LT(max_speed, 9.0) << toString(e);
    EXPECT_GT(max_speed, 8.0) << toString(e);
    EXPECT_GE(kDefaultMaxLinkSpeed, 2.2 * max_speed) << toString(e);
    EXPECT_GT(max_speed, 1.0) << toString(e);
    fastest = std::max(fastest, max_speed);
  }
  EXPECT_NEAR(fastest, 8.9, 0.05);  // the README's "the fastest bone of the shipped capture, 8.9 m/s"
  // The estimators see the same motion: mean link speeds agree within 10 %.
  EXPECT_NEAR(mean_speed[1], mean_speed[0], 0.1 * mean_speed[0]);
  EXPECT_NEAR(mean_speed[2], mean_speed[0], 0.1 * mean_speed[0]);
}

}  // namespace
