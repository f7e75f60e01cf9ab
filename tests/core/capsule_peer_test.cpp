// Capsule–capsule, sphere–sphere and sphere–capsule signed distances against the FCL, coal,
// Bullet and Tesseract suites (their numbers, with the test each comes from, are in hriprox/testing/peer_cases.hpp) with their tolerances;
// every result is also checked for consistency and against the exact rational reference.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "core/kernel_checks.hpp"
#include "hriprox/signed_distance.hpp"

namespace hriprox {
namespace {

using Eigen::AngleAxisd;
using Eigen::Isometry3d;
using Eigen::Vector3d;
using testing::expectConsistent;
using testing::poseCapsule;

constexpr double kPi = std::numbers::pi;
const double kEps34 = std::pow(std::numeric_limits<double>::epsilon(), 3.0 / 4.0);  // FCL eps_34

Isometry3d translation(double x, double y, double z) {
  Isometry3d t = Isometry3d::Identity();
  t.translation() = Vector3d(x, y, z);
  return t;
}
Isometry3d rotY90() {
  Isometry3d t = Isometry3d::Identity();
  t.linear() = AngleAxisd(kPi / 2, Vector3d::UnitY()).toRotationMatrix();
  return t;
}
// FCL's test frame X_FT: pi/7 about (1,2,3)/sqrt(14), then translation (10.5, 12.75, -2.5).
Isometry3d xFt() {
  Isometry3d t = Isometry3d::Identity();
  t.linear() = AngleAxisd(kPi / 7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  t.translation() = Vector3d(10.5, 12.75, -2.5);
  return t;
}
Isometry3d randomPose(std::mt19937_64& rng, double extent) {
  std::uniform_real_distribution<double> u(-extent, extent);
  std::normal_distribution<double> g;
  Isometry3d t = Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
  t.translation() = Vector3d(u(rng), u(rng), u(rng));
  return t;
}

SignedDistance check(const Capsule& a, const Capsule& b) {
  const SignedDistance d = signedDistance(a, b);
  expectConsistent(a, b, d);
  return d;
}

// ---- §2 capsule–capsule ----------------------------------------------------------------

TEST(CapsulePeer, CC1_ParallelSideBySide) {
  const auto d = check(poseCapsule(5, 10, Isometry3d::Identity()), poseCapsule(5, 10, translation(20.1, 0, 0)));
  EXPECT_NEAR(d.distance, 10.1, 1e-14);  // coal: 1e-6 %
  EXPECT_TRUE(d.normal_defined);
  EXPECT_TRUE(d.normal.isApprox(Vector3d::UnitX(), 1e-15));
}

TEST(CapsulePeer, CC2_ParallelDiagonal) {
  const auto d = check(poseCapsule(5, 10, Isometry3d::Identity()), poseCapsule(5, 10, translation(20, 20, 0)));
  EXPECT_NEAR(d.distance, std::sqrt(800.0) - 10, 1e-13);
  // Non-unique witnesses: (3.5355339, 3.5355339, z) and (16.4644661, 16.4644661, z), |z| <= 5.
  const double w = 5 / std::sqrt(2.0);
  EXPECT_NEAR(d.point_a.x(), w, 1e-13);
  EXPECT_NEAR(d.point_a.y(), w, 1e-13);
  EXPECT_NEAR(d.point_b.x(), 20 - w, 1e-13);
  EXPECT_NEAR(d.point_b.y(), 20 - w, 1e-13);
  EXPECT_LE(std::abs(d.point_a.z()), 5.0);
  EXPECT_DOUBLE_EQ(d.point_a.z(), d.point_b.z());
}

TEST(CapsulePeer, CC3_CoaxialEndToEnd) {
  const auto d = check(poseCapsule(5, 10, Isometry3d::Identity()), poseCapsule(5, 10, translation(0, 0, 20.1)));
  EXPECT_NEAR(d.distance, 0.1, 1e-14);
  EXPECT_LE((d.point_a - Vector3d(0, 0, 10)).norm(), 1e-14);
  EXPECT_LE((d.point_b - Vector3d(0, 0, 10.1)).norm(), 1e-14);
}

// The pose on which old FCL expected 5.1 (FCL#225); the correct value is 10.1.
TEST(CapsulePeer, CC4_PerpendicularT) {
  const auto d = check(poseCapsule(5, 10, Isometry3d::Identity()),
                       poseCapsule(5, 10, translation(0, 0, 25.1) * rotY90()));
  EXPECT_NEAR(d.distance, 10.1, 1e-14);
  EXPECT_LE((d.point_a - Vector3d(0, 0, 10)).norm(), 1e-13);
  EXPECT_LE((d.point_b - Vector3d(0, 0, 20.1)).norm(), 1e-13);
}

// CC5–CC8: FCL's CapsuleCapsuleSegmentTest, first capsule (1.5, 2.5) at X_FT, second (2, 3)
// at X_FT · [pose]; tolerance eps_34 on distance and witness points.
const Capsule kFirst = poseCapsule(1.5, 2.5, xFt());

TEST(CapsulePeer, CC5_NominalSeparated) {
  const Capsule second = poseCapsule(2, 3, xFt() * translation(0, 0, 5.0) * rotY90());
  // The listed end points of the second core (15 digits) confirm the construction.
  EXPECT_LE((second.b - Vector3d(13.1277716343046, 12.9254503721775, 2.00710920711348)).norm(), 1e-12);
  EXPECT_LE((second.a - Vector3d(10.4036440737193, 11.8393656957619, 2.63920817825231)).norm(), 1e-12);
  const auto d = check(kFirst, second);
  EXPECT_NEAR(d.distance, 0.25, kEps34);
  EXPECT_LE((d.point_a - xFt() * Vector3d(0, 0, 2.75)).norm(), kEps34);
  EXPECT_LE((d.point_b - xFt() * Vector3d(0, 0, 3.0)).norm(), kEps34);
  EXPECT_LE((d.point_a - Vector3d(11.1961393197, 12.5478244187, 0.152737280976)).norm(), 1e-9);
  EXPECT_LE((d.point_b - Vector3d(11.2594247124, 12.5294448204, 0.39389521561)).norm(), 1e-9);
}

TEST(CapsulePeer, CC6_NominalIntersecting) {
  const auto d = check(kFirst, poseCapsule(2, 3, xFt() * translation(0, 0, 4.5) * rotY90()));
  EXPECT_NEAR(d.distance, -0.25, kEps34);
  EXPECT_TRUE(d.normal_defined);
  EXPECT_LE((d.point_a - xFt() * Vector3d(0, 0, 2.75)).norm(), kEps34);
  EXPECT_LE((d.point_b - xFt() * Vector3d(0, 0, 2.5)).norm(), kEps34);
  EXPECT_LE((d.point_b - Vector3d(11.132853927, 12.566204017, -0.0884206536586)).norm(), 1e-9);
}

// Centre lines cross: the distance is −(r1 + r2) and no normal is defined; FCL picks
// C1z × C2z. hriprox flags it and picks a unit vector perpendicular to both cores.
TEST(CapsulePeer, CC7_CrossingCentreLines) {
  const Capsule second = poseCapsule(2, 3, xFt() * translation(0, 0, 0.625) * rotY90());
  const auto d = check(kFirst, second);
  EXPECT_NEAR(d.distance, -3.5, kEps34);
  EXPECT_FALSE(d.normal_defined);
  EXPECT_LE(std::abs(d.normal.dot((kFirst.b - kFirst.a).normalized())), 1e-12);
  EXPECT_LE(std::abs(d.normal.dot((second.b - second.a).normalized())), 1e-12);
  // The witnesses are then those FCL reports up to the sign of the chosen normal.
  const Vector3d w1 = xFt() * Vector3d(0, 1.5, 0.625), w1m = xFt() * Vector3d(0, -1.5, 0.625);
  EXPECT_LE(std::min((d.point_a - w1).norm(), (d.point_a - w1m).norm()), kEps34);
}

TEST(CapsulePeer, CC8_OverlappingCentreLines) {
  const Capsule second = poseCapsule(2, 3, xFt() * translation(0, 0, 1.5));
  EXPECT_LE((second.b - Vector3d(11.2594247124071, 12.5294448203818, 0.393895215609735)).norm(), 1e-12);
  const auto d = check(kFirst, second);
  EXPECT_NEAR(d.distance, -3.5, kEps34);
  EXPECT_FALSE(d.normal_defined);
  EXPECT_LE(std::abs(d.normal.dot((kFirst.b - kFirst.a).normalized())), 1e-12);
}

TEST(CapsulePeer, CC9_CC10_ParallelTouchingAndNear) {
  const Capsule a = poseCapsule(0.5, 1, Isometry3d::Identity());
  EXPECT_EQ(check(a, poseCapsule(0.5, 1, translation(0, 1, 0))).distance, 0.0);
  EXPECT_NEAR(check(a, poseCapsule(0.5, 1, translation(0, 1.01, 0))).distance, 0.01, 1e-15);
  EXPECT_NEAR(check(a, poseCapsule(0.5, 1, translation(0, 0.99, 0))).distance, -0.01, 1e-15);
}

// CC11: tiny co-axial capsules end to end 1 mm apart, under common random rigid motions,
// must never be reported touching.
TEST(CapsulePeer, CC11_TinyCoaxialUnderRandomMotion) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 2000; ++i) {
    const Isometry3d x = randomPose(rng, i < 1000 ? 0.0 : 2.0);
    const auto d = check(poseCapsule(0.01, 0.2, x), poseCapsule(0.01, 0.2, x * translation(0, 0, 0.221)));
    ASSERT_GT(d.distance, 0.0);
    ASSERT_NEAR(d.distance, 0.001, 1e-14);
  }
}

TEST(CapsulePeer, CC12_CoaxialOverlap) {
  const Capsule a = poseCapsule(0.01, 0.2, Isometry3d::Identity());
  for (double z : {0.0099, 0.01}) {
    const auto d = check(a, poseCapsule(0.01, 0.2, translation(0, 0, z)));
    EXPECT_EQ(d.distance, -0.02);  // the cores overlap: exactly −(r1 + r2)
    EXPECT_FALSE(d.normal_defined);
  }
}

// CC13 (coal's trivial property test): zero-length capsules are spheres.
TEST(CapsulePeer, CC13_ZeroLengthIsSphere) {
  std::mt19937_64 rng(13);
  for (int i = 0; i < 2000; ++i) {
    const Isometry3d x1 = randomPose(rng, 2.0), x2 = randomPose(rng, 2.0);
    const auto d = check(poseCapsule(1, 0, x1), poseCapsule(1, 0, x2));
    const double oracle = (x1.translation() - x2.translation()).norm() - 2.0;
    ASSERT_NEAR(d.distance, oracle, 4 * testing::kDoubleEps * 4);
  }
}

// CC14 (coal normal_and_nearest_points): random capsules, consistency and swap symmetry.
TEST(CapsulePeer, CC14_RandomConsistencyAndSwap) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> r(0.05, 1.0), lz(0.15, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const Capsule a = poseCapsule(r(rng), lz(rng), randomPose(rng, 1.0));
    const Capsule b = poseCapsule(r(rng), lz(rng), randomPose(rng, 1.0));
    const auto ab = check(a, b);
    const auto ba = check(b, a);
    ASSERT_NEAR(ab.distance, ba.distance, 1e-15);
    if (ab.normal_defined && ab.distance > 1e-9) {
      ASSERT_LE((ab.point_a - ba.point_b).norm(), 1e-12);
      ASSERT_LE((ab.normal + ba.normal).norm(), 1e-12);
    }
  }
}

// ---- §3 sphere–sphere --------------------------------------------------------------------

SignedDistance checkSpheres(const Sphere& a, const Sphere& b) {
  const SignedDistance d = signedDistance(a, b);
  expectConsistent(toCapsule(a), toCapsule(b), d);
  return d;
}

TEST(SpherePeer, SP1toSP6) {
  const Sphere s20{{0, 0, 0}, 20};
  EXPECT_NEAR(checkSpheres(s20, {{0, 40, 0}, 10}).distance, 10, 1e-14);   // SP1
  EXPECT_NEAR(checkSpheres({{0, 40, 0}, 10}, s20).distance, 10, 1e-14);   // SP1 swapped
  EXPECT_NEAR(checkSpheres(s20, {{30.1, 0, 0}, 10}).distance, 0.1, 1e-14);  // SP2
  EXPECT_NEAR(checkSpheres(s20, {{29.9, 0, 0}, 10}).distance, -0.1, 1e-14);  // SP3: true value, not −1
  const auto sp4 = checkSpheres(s20, {{40, 0, 0}, 10});
  EXPECT_EQ(sp4.distance, 10);
  EXPECT_EQ(sp4.point_a, Vector3d(20, 0, 0));
  EXPECT_EQ(sp4.point_b, Vector3d(30, 0, 0));
  const auto sp5 = checkSpheres(s20, {{25, 0, 0}, 10});
  EXPECT_EQ(sp5.distance, -5);
  EXPECT_EQ(sp5.point_a, Vector3d(20, 0, 0));
  EXPECT_EQ(sp5.point_b, Vector3d(15, 0, 0));
  const auto sp6 = checkSpheres(s20, {{20, 0, 20}, 10});
  EXPECT_NEAR(sp6.distance, -1.71572875253810, 1e-14);
  EXPECT_LE((sp6.point_a - Vector3d(14.1421356237310, 0, 14.1421356237310)).norm(), 1e-13);
  EXPECT_LE((sp6.point_b - Vector3d(12.9289321881345, 0, 12.9289321881345)).norm(), 1e-13);
}

TEST(SpherePeer, SP7_AllPairsBothOrders) {
  const Sphere s[4] = {{{0, 0, -1}, 0.5}, {{1.2, 0, 0}, 0.6}, {{-0.3, 0, 0}, 0.4}, {{0, 0, 1}, 0.3}};
  const double expected[4][4] = {{0, 0.462049935181331, 0.144030650891055, 1.2},
                                 {0, 0, 0.5, 0.662049935181331},
                                 {0, 0, 0, 0.344030650891055}};
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      for (const auto& [a, b] : {std::pair{s[i], s[j]}, std::pair{s[j], s[i]}}) {
        const auto d = checkSpheres(a, b);
        EXPECT_NEAR(d.distance, expected[i][j], 1e-14);  // FCL INDEP tolerance
        const Vector3d u = (a.center - b.center).normalized();
        EXPECT_LE((d.point_a - (a.center - a.radius * u)).norm(), 1e-14);
        EXPECT_LE((d.point_b - (b.center + b.radius * u)).norm(), 1e-14);
      }
}

TEST(SpherePeer, SP8_SP9_SeparatedAndCollidingSets) {
  const Sphere sep[4] = {{{0, 0, -1.2}, 0.5}, {{1.25, 0, 0}, 0.5}, {{-0.2, 0, 0}, 0.3}, {{-0.2, 0, 1.1}, 0.4}};
  const Sphere col[4] = {{{0, 0, 0}, 0.5}, {{0.75, 0, 0}, 0.5}, {{0.2, 0, 0}, 0.3}, {{0.2, 0, 0.4}, 0.4}};
  for (const auto* set : {sep, col})
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        if (i == j) continue;
        const auto d = checkSpheres(set[i], set[j]);
        EXPECT_NEAR(d.distance, (set[i].center - set[j].center).norm() - set[i].radius - set[j].radius, 1e-15);
      }
}

// SP10: coincident centres. coal picks (1,0,0) by convention; hriprox also returns +x for
// two points, and flags that no normal is defined.
TEST(SpherePeer, SP10_CoincidentAndTouching) {
  const Sphere s20{{0, 0, 0}, 20};
  const auto c = checkSpheres(s20, {{0, 0, 0}, 10});
  EXPECT_EQ(c.distance, -30);
  EXPECT_FALSE(c.normal_defined);
  EXPECT_EQ(c.normal, Vector3d::UnitX());
  for (double x : {30.0, -30.0}) EXPECT_EQ(checkSpheres(s20, {{x, 0, 0}, 10}).distance, 0.0);
  EXPECT_GT(checkSpheres(s20, {{30.01, 0, 0}, 10}).distance, 0.0);
  EXPECT_LT(checkSpheres(s20, {{-29.9, 0, 0}, 10}).distance, 0.0);
}

TEST(SpherePeer, SP11_SP12_Tesseract) {
  const auto p = checkSpheres({{0, 0, 0}, 0.25}, {{0.2, 0, 0}, 0.25});
  EXPECT_NEAR(p.distance, -0.3, 1e-15);
  EXPECT_LE((p.point_a - Vector3d(0.25, 0, 0)).norm(), 1e-15);
  EXPECT_LE((p.point_b - Vector3d(-0.05, 0, 0)).norm(), 1e-15);
  EXPECT_EQ(p.normal, Vector3d::UnitX());
  const auto s = checkSpheres({{0, 0, 0}, 0.25}, {{1, 0, 0}, 0.25});
  EXPECT_EQ(s.distance, 0.5);
  EXPECT_EQ(s.point_a, Vector3d(0.25, 0, 0));
  EXPECT_EQ(s.point_b, Vector3d(0.75, 0, 0));
}

// SP16: Bullet's grid, including the co-centric cases Bullet skips.
TEST(SpherePeer, SP16_BulletGridWithCoCentric) {
  for (int j = 1; j <= 4; ++j)
    for (int rb = 1; rb <= 4; ++rb)
      for (int i = -5; i < 5; ++i)
        for (int z = -5; z < 5; ++z) {
          const auto d = checkSpheres({{0, double(i), 0}, double(j)}, {{0, double(z), 0}, 0.1 * rb});
          EXPECT_NEAR(d.distance, std::abs(i - z) - j - 0.1 * rb, 1e-14);
          EXPECT_EQ(d.normal_defined, i != z);
        }
}

TEST(SpherePeer, SP17_ZeroRadiusPoints) {
  const auto d = checkSpheres({{0, 0, 0}, 0}, {{0, 0, 0}, 0});
  EXPECT_EQ(d.distance, 0.0);
  EXPECT_EQ(d.point_a, Vector3d::Zero());
  EXPECT_EQ(d.point_b, Vector3d::Zero());
}

// ---- §4 sphere–capsule -------------------------------------------------------------------

SignedDistance checkSphereCapsule(const Sphere& s, const Capsule& c) {
  const SignedDistance d = signedDistance(s, c);
  expectConsistent(toCapsule(s), c, d);
  const SignedDistance r = signedDistance(c, s);  // SC8: order symmetry
  expectConsistent(c, toCapsule(s), r);
  EXPECT_EQ(d.distance, r.distance);
  if (d.normal_defined) {
    EXPECT_LE((d.point_a - r.point_b).norm(), 1e-12 * std::max(1.0, s.radius + c.radius));
    EXPECT_LE((d.point_b - r.point_a).norm(), 1e-12 * std::max(1.0, s.radius + c.radius));
  }
  return d;
}

Isometry3d rotX90() {
  Isometry3d t = Isometry3d::Identity();
  t.linear() = AngleAxisd(kPi / 2, Vector3d::UnitX()).toRotationMatrix();
  return t;
}

TEST(SphereCapsulePeer, SC1toSC5_Fcl) {
  const Sphere s{{0, 0, -50}, 50};
  EXPECT_EQ(checkSphereCapsule(s, poseCapsule(50, 200, translation(0, 0, 175))).distance, 25);  // SC1
  EXPECT_EQ(checkSphereCapsule(s, poseCapsule(50, 200, translation(0, 0, 100))).distance, -50);  // SC2
  const auto sc3 = checkSphereCapsule(s, poseCapsule(50, 200, translation(0, 0, 125)));
  EXPECT_EQ(sc3.distance, -25);
  EXPECT_EQ(sc3.normal, Vector3d::UnitZ());
  EXPECT_EQ(sc3.point_a, Vector3d::Zero());
  const auto sc4 = checkSphereCapsule({{0, 0, 0}, 50}, poseCapsule(50, 200, translation(0, 50, 75) * rotX90()));
  EXPECT_NEAR(sc4.distance, -25, 1e-6);  // FCL collision_tolerance
  EXPECT_LE((sc4.normal - Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_NEAR(checkSphereCapsule(s, poseCapsule(50, 200, translation(0, 0, 200))).distance, 50, 1e-13);
  EXPECT_NEAR(checkSphereCapsule({{0, 0, 50}, 50}, poseCapsule(50, 200, translation(0, 0, -200))).distance, 50,
              1e-13);
  EXPECT_NEAR(checkSphereCapsule(s, poseCapsule(50, 200, translation(150, 0, 0))).distance, 50, 1e-13);
  EXPECT_NEAR(checkSphereCapsule(s, poseCapsule(50, 200, translation(150, 0, 0) * rotX90())).distance,
              std::sqrt(150.0 * 150 + 50 * 50) - 100, 1e-12);  // 58.1138830
}

TEST(SphereCapsulePeer, SC6_SC7_SignedFcl) {
  const Sphere s{{0, 0, 0}, 20};
  const auto sc6 = checkSphereCapsule(s, poseCapsule(10, 20, translation(40, 0, 0)));
  EXPECT_EQ(sc6.distance, 10);
  EXPECT_EQ(sc6.point_a, Vector3d(20, 0, 0));
  EXPECT_EQ(sc6.point_b, Vector3d(30, 0, 0));
  const auto sc7 = checkSphereCapsule(s, poseCapsule(10, 20, translation(25, 0, 0)));
  EXPECT_EQ(sc7.distance, -5);
  EXPECT_EQ(sc7.point_a, Vector3d(20, 0, 0));
  EXPECT_EQ(sc7.point_b, Vector3d(15, 0, 0));
}

TEST(SphereCapsulePeer, SC8_Reversible) {
  EXPECT_EQ(checkSphereCapsule({{-7.5, 0, 0}, 5}, poseCapsule(5, 10, translation(7.5, 0, 0))).distance, 5);
}

TEST(SphereCapsulePeer, SC9_TouchingBoundaryUnderRandomMotion) {
  std::mt19937_64 rng(9);
  for (int i = 0; i < 200; ++i) {
    const Isometry3d x = i == 0 ? Isometry3d::Identity() : randomPose(rng, 10.0);
    const auto at = [&](double px) {
      return checkSphereCapsule({x.translation(), 20}, poseCapsule(5, 10, x * translation(px, 0, 0)));
    };
    const auto centre = at(0);
    EXPECT_NEAR(centre.distance, -25, 1e-13);
    EXPECT_FALSE(centre.normal_defined);
    const auto pen = at(24.9);
    EXPECT_NEAR(pen.distance, -0.1, 1e-13);
    EXPECT_LE((pen.normal - x.linear() * Vector3d::UnitX()).norm(), 1e-14);
    EXPECT_NEAR(at(25).distance, 0.0, 1e-13);
    EXPECT_LT(at(24.999999).distance, 0.0);
    EXPECT_NEAR(at(25.1).distance, 0.1, 1e-13);
  }
}

}  // namespace
}  // namespace hriprox
