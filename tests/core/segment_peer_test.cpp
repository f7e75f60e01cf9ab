// Segment–segment closest points against the FCL suite (test/test_fcl_capsule_capsule.cpp,
// SegmentSegmentNearestPtTest; cases SS-1..22) with FCL's tolerances, and every case also against the exact rational
// reference at the rounding level of the inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hriprox/segment_distance.hpp"
#include "hriprox/testing/exact_reference.hpp"

namespace hriprox {
namespace {

using Eigen::Vector3d;
using testing::absoluteError;
using testing::exactSegmentDistance;
using testing::exactSquaredGap;
using testing::Rational;

// FCL's tolerances for double: eps^(7/8) and eps^(3/4).
const double kEps78 = std::pow(std::numeric_limits<double>::epsilon(), 7.0 / 8.0);
constexpr double kEps = std::numeric_limits<double>::epsilon();

const Vector3d kDir = Vector3d(1, 2, 3).normalized();
const Vector3d kPerp = Vector3d(2, -1, 0).normalized();

double sceneScale(const Segment& a, const Segment& b) {
  return std::max({a.a.cwiseAbs().maxCoeff(), a.b.cwiseAbs().maxCoeff(), b.a.cwiseAbs().maxCoeff(),
                   b.b.cwiseAbs().maxCoeff(), 1e-300});
}

// The result is the exact distance of the double inputs to a few ulps of the scene, and its
// parameters are a true minimiser: the exact gap at (s, t) equals the exact minimum.
void expectExact(const Segment& a, const Segment& b, const SegmentClosestPoints& cp) {
  const double scale = sceneScale(a, b);
  const auto ex = exactSegmentDistance(a, b);
  EXPECT_LE(absoluteError(cp.distance, ex.squared), 8 * kEps * scale);
  ASSERT_TRUE(cp.s >= 0.0 && cp.s <= 1.0 && cp.t >= 0.0 && cp.t <= 1.0);
  EXPECT_LE(testing::sqrtExcess(exactSquaredGap(a, b, cp.s, cp.t), ex.squared), 8 * kEps * scale);
  EXPECT_LE((cp.p - a.at(cp.s)).norm(), 4 * kEps * scale);
  EXPECT_LE((cp.q - b.at(cp.t)).norm(), 4 * kEps * scale);
  EXPECT_NEAR((cp.q - cp.p).norm(), cp.distance, 8 * kEps * scale);
}

SegmentClosestPoints check(const Segment& a, const Segment& b) {
  const SegmentClosestPoints cp = closestPoints(a, b);
  expectExact(a, b, cp);
  return cp;
}

TEST(SegmentPeer, SS1_BothPoints) {
  const Vector3d p1(0.25, 0.5, 1), p2(0.6, 1, -0.3);
  const auto cp = check({p1, p1}, {p2, p2});
  EXPECT_EQ(cp.p, p1);
  EXPECT_EQ(cp.q, p2);
  EXPECT_NEAR(cp.distance, 1.43614066163451, kEps78);  // sqrt(2.0625)
}

// FCL snaps segments shorter than eps_78 to points and so asserts bit-equality with SS-1;
// hriprox has no absolute threshold and returns the exact answer for the tiny segments,
// which lies within eps_78 of SS-1.
TEST(SegmentPeer, SS2_BothWithinEpsOfPoints) {
  const Vector3d p1(0.25, 0.5, 1), p2(0.6, 1, -0.3), dx(0.99 * kEps78, 0, 0);
  const auto cp = check({p1, p1 + dx}, {p2, p2 + dx});
  EXPECT_LE((cp.p - p1).norm(), kEps78);
  EXPECT_LE((cp.q - p2).norm(), kEps78);
  EXPECT_NEAR(cp.distance, 1.43614066163451, kEps78);
}

TEST(SegmentPeer, SS3_JustAboveThresholdIsASegment) {
  const Vector3d p1(0.25, 0.5, 1), p2(0.6, 1, -0.3);
  const auto points = closestPoints({p1, p1}, {p2, p2});
  const auto cp = check({p1, p1 + Vector3d(1.5 * kEps78, 0, 0)}, {p2, p2 + Vector3d(0, 1.5 * kEps78, 0)});
  EXPECT_NE(cp.p, points.p);  // the end Q1 is nearer to P2 than P1 is
  EXPECT_EQ(cp.s, 1.0);
}

struct PointCase {
  Vector3d point;
  double distance;
  double param;
  Vector3d nearest;
};

class SegmentPointPeer : public ::testing::TestWithParam<PointCase> {};

const Segment kSeg2{{-1, -2, -3}, {1, 2, 3}};

TEST_P(SegmentPointPeer, SS4to6_FirstIsPoint) {
  const PointCase& c = GetParam();
  const auto cp = check({c.point, c.point}, kSeg2);
  EXPECT_EQ(cp.p, c.point);
  EXPECT_NEAR(cp.distance, c.distance, kEps78);
  EXPECT_NEAR(cp.t, c.param, kEps78);
  EXPECT_LE((cp.q - c.nearest).norm(), kEps78);
}

TEST_P(SegmentPointPeer, SS7to9_SecondIsPoint) {
  const PointCase& c = GetParam();
  const auto cp = check(kSeg2, {c.point, c.point});
  EXPECT_EQ(cp.q, c.point);
  EXPECT_NEAR(cp.distance, c.distance, kEps78);
  EXPECT_NEAR(cp.s, c.param, kEps78);
  EXPECT_LE((cp.p - c.nearest).norm(), kEps78);
}

INSTANTIATE_TEST_SUITE_P(
    Fcl, SegmentPointPeer,
    ::testing::Values(PointCase{{-2, -4, -6}, 3.74165738677394, 0.0, {-1, -2, -3}},  // SS-4/7
                      PointCase{{2, 4, 6}, 3.74165738677394, 1.0, {1, 2, 3}},        // SS-5/8
                      PointCase{{4, -2, 0}, 4.47213595499958, 0.5, {0, 0, 0}}));     // SS-6/9

TEST(SegmentPeer, SS10_ColinearOverlapping) {
  const auto cp = check({-kDir, kDir}, {Vector3d::Zero(), 2 * kDir});
  EXPECT_NEAR(cp.distance, 0.0, kEps78);
  // Not unique: any point of the overlap, from the origin to dir, is a valid answer.
  EXPECT_GE(cp.s, 0.5 - kEps78);
  EXPECT_LE(cp.s, 1.0);
  EXPECT_LE((cp.p - cp.q).norm(), kEps78);
}

TEST(SegmentPeer, SS11_ParallelOffsetOverlapping) {
  const auto cp = check({-kDir, kDir}, {0.5 * kPerp, 2 * kDir + 0.5 * kPerp});
  EXPECT_NEAR(cp.distance, 0.5, kEps78);
  EXPECT_GE(cp.s, 0.5 - kEps78);
  EXPECT_LE((cp.q - cp.p - 0.5 * kPerp).norm(), kEps78);
}

TEST(SegmentPeer, SS12_ParallelSharedEndPoint) {
  const auto cp = check({-kDir, kDir}, {kDir, 2 * kDir});
  EXPECT_NEAR(cp.distance, 0.0, kEps78);
  EXPECT_LE((cp.p - kDir).norm(), kEps78);
  EXPECT_LE((cp.q - kDir).norm(), kEps78);
}

struct ParallelCase {
  Vector3d p2, q2;
  double distance;
  bool first_at_q1;  // else at P1
  bool second_at_p2;  // else at Q2
};

class ParallelPeer : public ::testing::TestWithParam<ParallelCase> {};

TEST_P(ParallelPeer, SS13to16_Disjoint) {
  const ParallelCase& c = GetParam();
  const Segment first{-kDir, kDir};
  const auto cp = check(first, {c.p2, c.q2});
  EXPECT_NEAR(cp.distance, c.distance, kEps78);
  EXPECT_LE((cp.p - (c.first_at_q1 ? first.b : first.a)).norm(), kEps78);
  EXPECT_LE((cp.q - (c.second_at_p2 ? c.p2 : c.q2)).norm(), kEps78);
}

INSTANTIATE_TEST_SUITE_P(
    Fcl, ParallelPeer,
    ::testing::Values(ParallelCase{2 * kDir, 3 * kDir, 1.0, true, true},                          // SS-13
                      ParallelCase{2 * kDir + kPerp, 3 * kDir + kPerp, 1.41421356237310, true, true},  // SS-14
                      ParallelCase{-3 * kDir, -2 * kDir, 1.0, false, false},                      // SS-15
                      ParallelCase{-3 * kDir + kPerp, -2 * kDir + kPerp, 1.41421356237310, false,
                                   false}));                                                      // SS-16

// SS-17..22 are built around n0 with the directions the peer suite uses.
const Vector3d kN0(-0.5, 1.25, 0.75);
const Vector3d kDirA = Vector3d(1, 2, 3).normalized();
const Vector3d kDirB = Vector3d(-2, 1, -0.5).normalized();
const Segment kSkew1{kN0 + kDirA, kN0 - 2 * kDirA};

TEST(SegmentPeer, SS17_SkewIntersecting) {
  const auto cp = check(kSkew1, {kN0 + kDirB, kN0 - 2.5 * kDirB});
  EXPECT_NEAR(cp.distance, 0.0, kEps78);
  EXPECT_NEAR(cp.s, 1.0 / 3.0, kEps78);
  EXPECT_NEAR(cp.t, 1.0 / 3.5, kEps78);
  EXPECT_LE((cp.p - kN0).norm(), kEps78);
  EXPECT_LE((cp.q - kN0).norm(), kEps78);
  // The listed end points, given to 12 digits, describe the same segment.
  EXPECT_LE((kSkew1.a - Vector3d(-0.232738758088, 1.78452248382, 1.55178372574)).norm(), 1e-11);
}

TEST(SegmentPeer, SS18_SkewInteriorInterior) {
  const Vector3d shift = 1.25 * kDirA.cross(kDirB).normalized();
  const auto cp = check(kSkew1, {kN0 + kDirB + shift, kN0 - 2.5 * kDirB + shift});
  EXPECT_NEAR(cp.distance, 1.25, kEps78);
  EXPECT_NEAR(cp.s, 1.0 / 3.0, kEps78);
  EXPECT_NEAR(cp.t, 1.0 / 3.5, kEps78);
  EXPECT_LE((cp.p - kN0).norm(), kEps78);
  EXPECT_LE((cp.q - Vector3d(-1.09234887776, 0.435520293081, 1.4904360972)).norm(), 1e-11);
}

// For SS-19..22 only the rounded end points are published (12 significant digits), so the
// peer values hold to the effect of that rounding (~1e-12); the exact reference checks the
// kernel on these very inputs to the ulp level.
const Segment kSkew1Listed{{-0.232738758088, 1.78452248382, 1.55178372574},
                           {-1.03452248382, 0.18095503235, -0.853567451475}};
constexpr double kListedTol = 1e-11;

TEST(SegmentPeer, SS19_EndPointVsInterior) {
  const Segment second{{-1.07888419484, 2.27441051268, 1.41374420808},
                       {1.97616626846, 0.746885281027, 2.1775068239}};
  const auto cp = check(kSkew1Listed, second);
  EXPECT_NEAR(cp.distance, 0.0984574910863588, kListedTol);
  EXPECT_EQ(cp.s, 0.0);
  EXPECT_NEAR(cp.t, 0.280715327055544, kListedTol);
}

TEST(SegmentPeer, SS20_EndPointVsInteriorSwapped) {
  const Segment first{{-1.07888419484, 2.27441051268, 1.41374420808},
                      {1.97616626846, 0.746885281027, 2.1775068239}};
  const auto cp = check(first, kSkew1Listed);
  EXPECT_NEAR(cp.distance, 0.0984574910863588, kListedTol);
  EXPECT_NEAR(cp.s, 0.280715327055544, kListedTol);
  EXPECT_EQ(cp.t, 0.0);
}

TEST(SegmentPeer, SS21_OtherEndPointVsInterior) {
  const Segment second{{-1.96084629315, 0.510486316057, -1.23214208686},
                       {1.09420417015, -1.01703891559, -0.468379471032}};
  const auto cp = check(kSkew1Listed, second);
  EXPECT_NEAR(cp.distance, 0.196914982172717, kListedTol);
  EXPECT_EQ(cp.s, 1.0);
  EXPECT_NEAR(cp.t, 0.295712203031768, kListedTol);
}

TEST(SegmentPeer, SS22_EndPointVsEndPointAllOrders) {
  const Segment second{{0.234968415259, 2.58630620956, 2.55401338291},
                       {1.1078399762, 2.14987042909, 2.77223127314}};
  const auto reversed = [](const Segment& s) { return Segment{s.b, s.a}; };
  struct Order {
    Segment a, b;
    double s, t;
  };
  for (const Order& o : {Order{kSkew1Listed, second, 0, 0}, Order{kSkew1Listed, reversed(second), 0, 1},
                         Order{reversed(kSkew1Listed), second, 1, 0},
                         Order{reversed(kSkew1Listed), reversed(second), 1, 1}}) {
    const auto cp = check(o.a, o.b);
    EXPECT_NEAR(cp.distance, 1.36604224992181, kListedTol);
    EXPECT_EQ(cp.s, o.s);
    EXPECT_EQ(cp.t, o.t);
    EXPECT_EQ(cp.p, o.s == 0 ? o.a.a : o.a.b);  // end points are returned bit-exactly
    EXPECT_EQ(cp.q, o.t == 0 ? o.b.a : o.b.b);
  }
}

TEST(SegmentPeer, ClosestParameterOfPoint) {
  EXPECT_EQ(closestParameter(kSeg2, {4, -2, 0}), 0.5);
  EXPECT_EQ(closestParameter(kSeg2, {-9, -9, -9}), 0.0);
  EXPECT_EQ(closestParameter(kSeg2, {9, 9, 9}), 1.0);
  EXPECT_EQ(closestParameter({{1, 1, 1}, {1, 1, 1}}, {9, 9, 9}), 0.0);  // zero length
}

}  // namespace
}  // namespace hriprox
