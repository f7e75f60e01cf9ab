// Velocity propagation (paper eqs. 6–12) proved against central finite differences of forward
// kinematics: every node origin, every bone end point and every node's angular velocity, on
// smooth motion of every coordinate with a moving base, for the human, the PA-10 and a tree
// with every joint type and Euler order. Also E(φ) of every order against the numerical
// derivative of the rotation matrix, and eq. 7 (ZXY) in the paper's closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "hriprox/error.hpp"
#include "hriprox/forward_kinematics.hpp"
#include "hriprox/velocity_propagation.hpp"
#include "support/test_skeletons.hpp"

namespace {

using namespace hriprox;

const EulerOrder kOrders[] = {EulerOrder::XYZ, EulerOrder::XZY, EulerOrder::YXZ,
                              EulerOrder::YZX, EulerOrder::ZXY, EulerOrder::ZYX};

// ω with Ṙ ≈ [ω]× R from R(t + h) and R(t − h): the rotation vector of R₊R₋ᵀ over 2h.
Eigen::Vector3d angularFromRotations(const Eigen::Matrix3d& plus, const Eigen::Matrix3d& minus, double h) {
  const Eigen::AngleAxisd turn(Eigen::Matrix3d(plus * minus.transpose()));
  return turn.axis() * turn.angle() / (2.0 * h);
}

TEST(EulerRateMatrix, ZxyIsPaperEquation7) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 100; ++k) {
    const double a = u(rng), b = u(rng), c = u(rng);
    Eigen::Matrix3d paper;
    paper << 0, std::cos(a), -std::sin(a) * std::cos(b),  //
        0, std::sin(a), std::cos(a) * std::cos(b),         //
        1, 0, std::sin(b);
    EXPECT_LT((eulerRateMatrix(EulerOrder::ZXY, a, b, c) - paper).norm(), 1e-15);
  }
}

TEST(EulerRateMatrix, EveryOrderMatchesDerivativeOfRotation) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-4.0, 4.0), middle(-1.4, 1.4);
  const double h = 1e-6;
  for (const EulerOrder order : kOrders) {
    double worst = 0.0;
    for (int k = 0; k < 200; ++k) {
      const Eigen::Vector3d q(angle(rng), middle(rng), angle(rng)), qd(rate(rng), rate(rng), rate(rng));
      const Eigen::Vector3d p = q + h * qd, m = q - h * qd;
      const Eigen::Vector3d numeric =
          angularFromRotations(eulerRotation(order, p[0], p[1], p[2]), eulerRotation(order, m[0], m[1], m[2]), h);
      const Eigen::Vector3d analytic = eulerRateMatrix(order, q[0], q[1], q[2]) * qd;
      worst = std::max(worst, (analytic - numeric).norm() / analytic.norm());
    }
    std::printf("E(phi) %s: worst relative error vs d/dt R = %.2e\n", std::string(toString(order)).c_str(), worst);
    EXPECT_LT(worst, 1e-7) << toString(order);
  }
}

// A smooth motion of every coordinate: sinusoids of distinct frequencies around random
// offsets, kept away from gimbal lock; and a moving, turning base.
struct Motion {
  std::vector<double> offset, amplitude, frequency, phase;
  Eigen::Vector3d base_axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();

  Motion(const Skeleton& s, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> c(-0.3, 0.3), ph(0.0, 6.28);
    for (std::size_t i = 0; i < s.coordinateCount(); ++i) {
      const bool angular = s.coordinates()[i].angular;
      offset.push_back(angular ? c(rng) : 0.3 * c(rng));
      amplitude.push_back(angular ? 0.6 : 0.25);
      frequency.push_back(0.7 + 0.37 * static_cast<double>(i));
      phase.push_back(ph(rng));
    }
  }
  void at(double t, std::vector<double>& q, std::vector<double>& qd) const {
    for (std::size_t i = 0; i < offset.size(); ++i) {
      q[i] = offset[i] + amplitude[i] * std::sin(frequency[i] * t + phase[i]);
      qd[i] = amplitude[i] * frequency[i] * std::cos(frequency[i] * t + phase[i]);
    }
  }
  Eigen::Isometry3d base(double t) const {
    Eigen::Isometry3d b = Eigen::Isometry3d::Identity();
    b.translation() = Eigen::Vector3d(0.2 * std::sin(1.3 * t), 0.1 * std::cos(0.9 * t), 0.05 * t);
    b.linear() = Eigen::AngleAxisd(0.4 * std::sin(0.8 * t), base_axis).toRotationMatrix();
    return b;
  }
  NodeVelocity baseVelocity(double t) const {
    NodeVelocity v;
    v.linear = Eigen::Vector3d(0.26 * std::cos(1.3 * t), -0.09 * std::sin(0.9 * t), 0.05);
    v.angular = base_axis * 0.32 * std::cos(0.8 * t);
    return v;
  }
};

struct Worst {
  double linear = 0.0, end = 0.0, angular = 0.0;
};

Worst compareWithFiniteDifferences(const Skeleton& s, unsigned seed) {
  const Motion motion(s, seed);
  const std::size_t nodes = s.nodes().size(), bones = s.bones().size(), n = s.coordinateCount();
  std::vector<double> q(n), qd(n), qp(n), qm(n), unused(n);
  std::vector<Eigen::Isometry3d> poses(nodes), plus(nodes), minus(nodes);
  std::vector<Capsule> cap_plus(bones), cap_minus(bones);
  std::vector<NodeVelocity> velocities(nodes);
  std::vector<BoneVelocity> bone_velocities(bones);
  const double h = 1e-5;
  // Relative to the point's speed, with a floor far below any speed in this motion.
  const auto relative = [](const Eigen::Vector3d& analytic, const Eigen::Vector3d& numeric) {
    return (analytic - numeric).norm() / std::max(numeric.norm(), 1e-3);
  };
  Worst worst;
  for (const double t : {0.0, 0.37, 1.1, 2.9}) {
    motion.at(t, q, qd);
    motion.at(t + h, qp, unused);
    motion.at(t - h, qm, unused);
    forwardKinematics(s, q, motion.base(t), poses);
    forwardKinematics(s, qp, motion.base(t + h), plus);
    forwardKinematics(s, qm, motion.base(t - h), minus);
    boneCapsules(s, plus, cap_plus);
    boneCapsules(s, minus, cap_minus);
    propagateVelocities(s, q, qd, motion.base(t), motion.baseVelocity(t), poses, velocities);
    boneVelocities(s, poses, velocities, bone_velocities);
    for (std::size_t i = 0; i < nodes; ++i) {
      const Eigen::Vector3d v = (plus[i].translation() - minus[i].translation()) / (2 * h);
      worst.linear = std::max(worst.linear, relative(velocities[i].linear, v));
      const Eigen::Vector3d w = angularFromRotations(plus[i].linear(), minus[i].linear(), h);
      worst.angular = std::max(worst.angular, relative(velocities[i].angular, w));
    }
    for (std::size_t k = 0; k < bones; ++k) {
      const Eigen::Vector3d va = (cap_plus[k].a - cap_minus[k].a) / (2 * h);
      const Eigen::Vector3d vb = (cap_plus[k].b - cap_minus[k].b) / (2 * h);
      worst.end = std::max({worst.end, relative(bone_velocities[k].start, va), relative(bone_velocities[k].end, vb)});
      EXPECT_DOUBLE_EQ(bone_velocities[k].speed, std::max(bone_velocities[k].start.norm(), bone_velocities[k].end.norm()));
    }
  }
  std::printf("%s: worst relative error vs central differences: node v %.2e, bone ends %.2e, omega %.2e\n",
              s.name.c_str(), worst.linear, worst.end, worst.angular);
  return worst;
}

void expectWithin(const Worst& w) {
  EXPECT_LT(w.linear, 1e-6);
  EXPECT_LT(w.end, 1e-6);
  EXPECT_LT(w.angular, 1e-6);
}

TEST(VelocityPropagation, HumanMatchesFiniteDifferences) {
  const auto human = hriprox::testing::humanModel();
  ASSERT_EQ(human->nodes().size(), 18u);
  ASSERT_EQ(human->bones().size(), 18u);
  expectWithin(compareWithFiniteDifferences(*human, 11));
}

TEST(VelocityPropagation, Pa10MatchesFiniteDifferences) {
  const auto robot = hriprox::testing::pa10Model();
  ASSERT_EQ(robot->nodes().size(), 8u);
  expectWithin(compareWithFiniteDifferences(*robot, 12));
}

TEST(VelocityPropagation, CodeBuiltCopiesMatchFiniteDifferences) {
  expectWithin(compareWithFiniteDifferences(*hriprox::testing::makeHuman18(), 13));
  expectWithin(compareWithFiniteDifferences(*hriprox::testing::makePa10(), 14));
}

TEST(VelocityPropagation, EveryJointTypeAndOrderMatchesFiniteDifferences) {
  const auto s = hriprox::testing::makeAllJointTypes();
  for (unsigned seed = 20; seed < 25; ++seed) expectWithin(compareWithFiniteDifferences(*s, seed));
}

// The paper's eqs. 8–12 in each node's own frame, read the standard way (Craig): the rotation
// that takes parent-frame coordinates into node i's is the transpose of the joint's rotation
// (eq. 10 names Rz·Rx·Ry, which maps node coordinates into the parent's), and θ̇ = E·φ̇ of
// eq. 8 is expressed in the joint frame before the joint rotates, so it too must be rotated
// into node i's frame before eq. 9 adds it. With that reading the local recursion gives the
// same velocities as the world-frame propagation; the literal reading does not.
struct LocalVelocities {
  std::vector<Eigen::Vector3d> omega, v, v_end;  // node frames
};

LocalVelocities paperRecursion(const Skeleton& s, const std::vector<double>& q, const std::vector<double>& qd,
                               bool literal) {
  LocalVelocities out;
  const std::size_t nodes = s.nodes().size();
  out.omega.resize(nodes);
  out.v.resize(nodes);
  for (std::size_t i = 0; i < nodes; ++i) {
    const Node& n = s.nodes()[i];
    const double* qi = q.data() + n.first_coordinate;
    const double* qdi = qd.data() + n.first_coordinate;
    const Eigen::Isometry3d motion = jointMotion(n.joint, qi);
    const Eigen::Matrix3d rm = motion.linear();
    Eigen::Vector3d theta_dot = Eigen::Vector3d::Zero(), t_dot = Eigen::Vector3d::Zero();
    if (n.joint.type == JointType::Spherical)
      theta_dot = eulerRateMatrix(n.joint.order, qi[0], qi[1], qi[2]) * Eigen::Vector3d(qdi[0], qdi[1], qdi[2]);
    if (n.joint.type == JointType::Free) {
      theta_dot = eulerRateMatrix(n.joint.order, qi[3], qi[4], qi[5]) * Eigen::Vector3d(qdi[3], qdi[4], qdi[5]);
      t_dot = Eigen::Vector3d(qdi[0], qdi[1], qdi[2]);
    }
    if (n.joint.type == JointType::Revolute) theta_dot = n.joint.axis * qdi[0];
    if (n.joint.type == JointType::Prismatic) t_dot = n.joint.axis * qdi[0];
    const Eigen::Matrix3d to_child = literal ? Eigen::Matrix3d(n.rotation * rm) : Eigen::Matrix3d((n.rotation * rm).transpose());
    const Eigen::Vector3d theta_child = literal ? theta_dot : Eigen::Vector3d(rm.transpose() * theta_dot);
    const Eigen::Vector3d w_p = n.parent < 0 ? Eigen::Vector3d::Zero() : out.omega[static_cast<std::size_t>(n.parent)];
    const Eigen::Vector3d v_p = n.parent < 0 ? Eigen::Vector3d::Zero() : out.v[static_cast<std::size_t>(n.parent)];
    const Eigen::Vector3d p_offset = n.offset + n.rotation * motion.translation();  // ^{i-1}P_i
    out.omega[i] = to_child * w_p + theta_child;                                         // eq. 9
    out.v[i] = to_child * (v_p + w_p.cross(p_offset)) + (literal ? t_dot : Eigen::Vector3d(rm.transpose() * t_dot));  // eq. 11
  }
  for (const Bone& b : s.bones())
    out.v_end.push_back(out.v[static_cast<std::size_t>(b.node)] + out.omega[static_cast<std::size_t>(b.node)].cross(b.end));  // eq. 12
  return out;
}

TEST(VelocityPropagation, PaperLocalFrameRecursionAgreesWhenReadTheStandardWay) {
  const auto human = hriprox::testing::humanModel();
  const Motion motion(*human, 41);
  const std::size_t nodes = human->nodes().size(), n = human->coordinateCount();
  std::vector<double> q(n), qd(n);
  std::vector<Eigen::Isometry3d> poses(nodes);
  std::vector<NodeVelocity> v(nodes);
  std::vector<BoneVelocity> bv(human->bones().size());
  double worst_standard = 0.0, worst_literal = 0.0;
  for (const double t : {0.2, 1.7}) {
    motion.at(t, q, qd);
    forwardKinematics(*human, q, Eigen::Isometry3d::Identity(), poses);
    propagateVelocities(*human, q, qd, Eigen::Isometry3d::Identity(), {}, poses, v);
    boneVelocities(*human, poses, v, bv);
    for (const bool literal : {false, true}) {
      const LocalVelocities local = paperRecursion(*human, q, qd, literal);
      double& worst = literal ? worst_literal : worst_standard;
      for (std::size_t i = 0; i < nodes; ++i) {
        const Eigen::Matrix3d r = poses[i].linear();
        worst = std::max(worst, (r * local.omega[i] - v[i].angular).norm() / v[i].angular.norm());
        if (v[i].linear.norm() > 1e-3) worst = std::max(worst, (r * local.v[i] - v[i].linear).norm() / v[i].linear.norm());
      }
      for (std::size_t k = 0; k < bv.size(); ++k) {
        const Eigen::Matrix3d r = poses[static_cast<std::size_t>(human->bones()[k].node)].linear();
        worst = std::max(worst, (r * local.v_end[k] - bv[k].end).norm() / bv[k].end.norm());
      }
    }
  }
  std::printf("paper eqs. 9-12 in node frames: standard reading %.2e, literal reading %.2e (relative)\n",
              worst_standard, worst_literal);
  EXPECT_LT(worst_standard, 1e-12);
  EXPECT_GT(worst_literal, 0.1);
}

// Bones whose segments are off the joint axes (start away from the node origin, as a fitted
// capsule's): both ends' velocities against central differences of the capsule ends that
// forwardKinematics and boneCapsules place.
TEST(VelocityPropagation, OffsetSegmentsMatchFiniteDifferences) {
  using hriprox::testing::withOffsetSegments;
  expectWithin(compareWithFiniteDifferences(*withOffsetSegments(*hriprox::testing::humanModel()), 31));
  expectWithin(compareWithFiniteDifferences(*withOffsetSegments(*hriprox::testing::pa10Model()), 32));
  const auto every = withOffsetSegments(*hriprox::testing::makeAllJointTypes());
  for (unsigned seed = 33; seed < 36; ++seed) expectWithin(compareWithFiniteDifferences(*every, seed));
}

// boneCapsules places a segment by its node's pose: a = pose · start, b = pose · end.
TEST(VelocityPropagation, OffsetSegmentCapsulesFollowTheNodePose) {
  const auto s = hriprox::testing::withOffsetSegments(*hriprox::testing::makeAllJointTypes());
  const Motion motion(*s, 37);
  std::vector<double> q(s->coordinateCount()), qd(s->coordinateCount());
  motion.at(0.8, q, qd);
  std::vector<Eigen::Isometry3d> poses(s->nodes().size());
  std::vector<Capsule> capsules(s->bones().size());
  forwardKinematics(*s, q, motion.base(0.8), poses);
  boneCapsules(*s, poses, capsules);
  for (std::size_t k = 0; k < capsules.size(); ++k) {
    const Bone& b = s->bones()[k];
    const Eigen::Isometry3d& t = poses[static_cast<std::size_t>(b.node)];
    // By hand: rotate, then translate.
    EXPECT_LT((capsules[k].a - (t.linear() * b.start + t.translation())).norm(), 1e-15);
    EXPECT_LT((capsules[k].b - (t.linear() * b.end + t.translation())).norm(), 1e-15);
    EXPECT_GT((capsules[k].a - t.translation()).norm(), 0.01);  // really off the origin
    EXPECT_EQ(capsules[k].radius, b.surface_radius);
  }
}

// A constant rate about one revolute joint: the tip's speed is exactly ω·distance to the axis.
TEST(VelocityPropagation, RevoluteTipSpeedIsOmegaTimesLever) {
  const auto robot = hriprox::testing::makePa10();
  std::vector<double> q(7, 0.0), qd(7, 0.0);
  qd[1] = 2.0;  // S2, about X, everything above it straight up along Z
  std::vector<Eigen::Isometry3d> poses(8);
  std::vector<NodeVelocity> v(8);
  std::vector<BoneVelocity> bv(8);
  forwardKinematics(*robot, q, Eigen::Isometry3d::Identity(), poses);
  propagateVelocities(*robot, q, qd, Eigen::Isometry3d::Identity(), {}, poses, v);
  boneVelocities(*robot, poses, v, bv);
  const double lever = 0.28 + 0.17 + 0.25 + 0.25 + 0.08 + 0.12;  // S2 origin to the W2 bone end
  EXPECT_NEAR(bv[7].end.norm(), 2.0 * lever, 1e-12);
  EXPECT_NEAR(bv[7].speed, 2.0 * lever, 1e-12);
  EXPECT_NEAR(bv[0].speed, 0.0, 1e-15);  // the base does not move
  EXPECT_NEAR(bv[1].speed, 0.0, 1e-15);  // nor S1, below the moving joint
}

TEST(VelocityPropagation, WrongSizesThrow) {
  const auto robot = hriprox::testing::makePa10();
  std::vector<double> q(7, 0.0), qd(6, 0.0);
  std::vector<Eigen::Isometry3d> poses(8);
  std::vector<NodeVelocity> v(8);
  EXPECT_THROW(propagateVelocities(*robot, q, qd, Eigen::Isometry3d::Identity(), {}, poses, v), InputError);
}

}  // namespace
