// Checks shared by the kernel tests: a signed-distance result is consistent (unit normal from
// a to b, witnesses on the surfaces, |p_b − p_a| = |d|) and equals the exact reference.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "hriprox/signed_distance.hpp"
#include "hriprox/testing/exact_reference.hpp"

namespace hriprox::testing {

constexpr double kDoubleEps = std::numeric_limits<double>::epsilon();

// The magnitude that sets the rounding level of a scene: its largest coordinate or radius.
inline double sceneScale(const Capsule& a, const Capsule& b) {
  return std::max({a.a.cwiseAbs().maxCoeff(), a.b.cwiseAbs().maxCoeff(), b.a.cwiseAbs().maxCoeff(),
                   b.b.cwiseAbs().maxCoeff(), a.radius, b.radius, 1e-300});
}

// A capsule in the peers' convention (FCL, coal, Drake): centred on its frame, axis +z,
// lz = segment length.
inline Capsule poseCapsule(double radius, double lz, const Eigen::Isometry3d& pose) {
  return {pose * Eigen::Vector3d(0, 0, -0.5 * lz), pose * Eigen::Vector3d(0, 0, 0.5 * lz), radius};
}

// Distance from a witness to its capsule's surface: | dist(point, core) − radius |, exactly.
inline double surfaceOffset(const Eigen::Vector3d& point, const Capsule& c) {
  return absoluteError(c.radius, exactPointSegmentSquared(point, c.segment()));
}

// Asserts every documented property of `d = signedDistance(a, b)` to `ulps` rounding units of
// the scene, and returns its error against the exact signed distance (in metres).
inline double expectConsistent(const Capsule& a, const Capsule& b, const SignedDistance& d,
                               double ulps, const Rational& exact_squared) {
  const double tol = ulps * kDoubleEps * sceneScale(a, b);
  EXPECT_TRUE(std::isfinite(d.distance));
  EXPECT_NEAR(d.normal.norm(), 1.0, 4 * kDoubleEps);
  // Where the cores meet (gap under the kernel's noise level, 64 eps·scale) the normal is a
  // chosen perpendicular, so these two hold to √2 × that level.
  const double gap_tol = std::max(tol, 128 * kDoubleEps * sceneScale(a, b));
  EXPECT_LE((d.point_b - d.point_a - d.distance * d.normal).norm(), gap_tol);
  EXPECT_NEAR((d.point_b - d.point_a).norm(), std::abs(d.distance), gap_tol);
  EXPECT_LE(surfaceOffset(d.point_a, a), tol);
  EXPECT_LE(surfaceOffset(d.point_b, b), tol);
  EXPECT_TRUE(d.s >= 0.0 && d.s <= 1.0 && d.t >= 0.0 && d.t <= 1.0);
  const double error = absoluteError(d.distance, exact_squared, a.radius, b.radius);
  EXPECT_LE(error, tol);
  return error;
}

inline double expectConsistent(const Capsule& a, const Capsule& b, const SignedDistance& d,
                               double ulps = 16) {
  return expectConsistent(a, b, d, ulps, exactSegmentDistance(a.segment(), b.segment()).squared);
}

}  // namespace hriprox::testing
