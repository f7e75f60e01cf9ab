// First checks of the kernel and the analytic backend against FCL peer cases
// (FCL's test/test_fcl_capsule_capsule.cpp; the numbers are in hriprox/testing/peer_cases.hpp); the thorough suites live beside this file.
#include <gtest/gtest.h>

#include "hriprox/backends.hpp"
#include "hriprox/error.hpp"
#include "hriprox/segment_distance.hpp"
#include "hriprox/signed_distance.hpp"

using namespace hriprox;
using Eigen::Vector3d;

TEST(Smoke, PointToSegmentInterior) {  // SS-6: point (4,-2,0) vs (-1,-2,-3)-(1,2,3)
  const auto cp = closestPoints({{4, -2, 0}, {4, -2, 0}}, {{-1, -2, -3}, {1, 2, 3}});
  EXPECT_NEAR(cp.distance, std::sqrt(20.0), 1e-14);
  EXPECT_NEAR(cp.t, 0.5, 1e-15);
}

TEST(Smoke, PerpendicularCapsules) {  // CC4 (coal transformZ2): 10.1
  const Capsule a{{0, 0, -5}, {0, 0, 5}, 5};
  const Capsule b{{-5, 0, 25.1}, {5, 0, 25.1}, 5};
  const SignedDistance d = signedDistance(a, b);
  EXPECT_NEAR(d.distance, 10.1, 1e-12);
  EXPECT_TRUE(d.point_a.isApprox(Vector3d(0, 0, 10), 1e-12));
  EXPECT_TRUE(d.point_b.isApprox(Vector3d(0, 0, 20.1), 1e-12));
}

TEST(Smoke, AnalyticBackendFindsClosestPair) {
  auto backend = makeBackend("analytic");
  const std::vector<std::string> la{"l0", "l1"}, lb{"m0"};
  const ActorId a = backend->addActor("human", la);
  const ActorId b = backend->addActor("robot", lb);
  const std::vector<Capsule> ca{{{0, 0, 0}, {0, 0, 1}, 0.1}, {{2, 0, 0}, {2, 0, 1}, 0.1}};
  const std::vector<Capsule> cb{{{3, 0, 0}, {3, 0, 1}, 0.2}};
  backend->updateActor(a, ca, std::vector<double>{0.05, 0.05});
  backend->updateActor(b, cb);
  DistanceResult r;
  backend->distance(a, b, {}, r);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.minimum.name_a, "l1");
  EXPECT_NEAR(r.minimum.distance, 0.7, 1e-15);
  EXPECT_NEAR(r.minimum.surface_distance, 0.75, 1e-15);
  // Backends may cull pairs (bounding volumes), but must test at least the closest one.
  EXPECT_GE(r.pair_tests, 1u);
  EXPECT_LE(r.pair_tests, 2u);
  EXPECT_THROW(makeBackend("nope"), InputError);
}
