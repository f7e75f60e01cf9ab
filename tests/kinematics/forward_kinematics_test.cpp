// Forward kinematics against poses computed by hand, and Euler rotations against matrices
// written out entry by entry (not built with the library's own helpers).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "hriprox/error.hpp"
#include "hriprox/forward_kinematics.hpp"

namespace hriprox {
namespace {

constexpr double kPi = std::numbers::pi;

// Elementary rotations written out from their definition.
Eigen::Matrix3d rx(double a) {
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return r;
}
Eigen::Matrix3d ry(double a) {
  Eigen::Matrix3d r;
  r << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return r;
}
Eigen::Matrix3d rz(double a) {
  Eigen::Matrix3d r;
  r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return r;
}
Eigen::Matrix3d elementary(char axis, double a) { return axis == 'X' ? rx(a) : axis == 'Y' ? ry(a) : rz(a); }

TEST(EulerRotation, AllSixOrdersMatchIndependentProducts) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (const char* name : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}) {
    EulerOrder order{};
    ASSERT_TRUE(parseEulerOrder(name, order));
    EXPECT_EQ(toString(order), name);
    for (int trial = 0; trial < 50; ++trial) {
      const double a = angle(rng), b = angle(rng), c = angle(rng);
      const Eigen::Matrix3d want = elementary(name[0], a) * elementary(name[1], b) * elementary(name[2], c);
      EXPECT_LT((eulerRotation(order, a, b, c) - want).norm(), 1e-14) << name;
    }
  }
}

TEST(EulerRotation, ZxyIsThePaperOrderWithAKnownMatrix) {
  // Rz(90°) Rx(90°): x → y, y → z, z → x (columns are the images of the axes).
  Eigen::Matrix3d want;
  want << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  EXPECT_LT((eulerRotation(EulerOrder::ZXY, kPi / 2, kPi / 2, 0) - want).norm(), 1e-15);
}

TEST(EulerAngles, RoundTripInAllOrdersIncludingGimbalLock) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> middle(-kPi / 2, kPi / 2);
  for (int o = 0; o < 6; ++o) {
    const auto order = static_cast<EulerOrder>(o);
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::Matrix3d r = eulerRotation(order, angle(rng), middle(rng), angle(rng));
      const Eigen::Vector3d q = eulerAngles(order, r);
      EXPECT_LE(std::abs(q[1]), kPi / 2 + 1e-15);
      EXPECT_LT((eulerRotation(order, q[0], q[1], q[2]) - r).norm(), 1e-12) << toString(order);
    }
    for (double b : {kPi / 2, -kPi / 2}) {
      const Eigen::Matrix3d r = eulerRotation(order, 0.3, b, -1.1);
      const Eigen::Vector3d q = eulerAngles(order, r);
      EXPECT_EQ(q[2], 0.0);
      EXPECT_LT((eulerRotation(order, q[0], q[1], q[2]) - r).norm(), 1e-12) << toString(order) << " gimbal";
    }
  }
}

// A branching tree with every joint type:
//   root (free, XYZ) ─ a (revolute about z, offset (1,0,0)) ─ b (prismatic along x, offset (0,1,0))
//                    └ c (spherical ZXY, offset (0,0,2), fixed rotation Rz(90°)) ─ d (fixed, offset (1,0,0))
//   b ─ e (revolute mimicking a: 2·q_a + 0.1)
Skeleton branchingTree() {
  Skeleton s;
  s.name = "tree";
  Node root;
  root.name = "root";
  root.joint.type = JointType::Free;
  root.joint.order = EulerOrder::XYZ;
  s.addNode(root);
  Node a;
  a.name = "a";
  a.parent = 0;
  a.offset = {1, 0, 0};
  a.joint.type = JointType::Revolute;
  a.joint.axis = Eigen::Vector3d::UnitZ();
  s.addNode(a);
  Node b;
  b.name = "b";
  b.parent = 1;
  b.offset = {0, 1, 0};
  b.joint.type = JointType::Prismatic;
  b.joint.axis = Eigen::Vector3d::UnitX();
  s.addNode(b);
  Node c;
  c.name = "c";
  c.parent = 0;
  c.offset = {0, 0, 2};
  c.rotation = rz(kPi / 2);
  c.joint.type = JointType::Spherical;
  c.joint.order = EulerOrder::ZXY;
  s.addNode(c);
  Node d;
  d.name = "d";
  d.parent = 3;
  d.offset = {1, 0, 0};
  s.addNode(d);
  Node e;
  e.name = "e";
  e.parent = 2;
  e.offset = {0, 0, 1};
  e.joint.type = JointType::Revolute;
  e.joint.axis = Eigen::Vector3d::UnitX();
  e.mimic = {s.findCoordinate("a"), 2.0, 0.1};
  s.addNode(e);
  s.addBone({"a", 1, {0, 1, 0}, 2, 0.1, ""});
  s.addBone({"d", 4, {0.5, 0, 0}, -1, 0.2, ""});
  return s;
}

TEST(ForwardKinematics, CoordinatesOfABranchingTree) {
  const Skeleton s = branchingTree();
  ASSERT_EQ(s.coordinateCount(), 6u + 1 + 1 + 3);  // the mimic owns none
  EXPECT_EQ(s.coordinates()[0].name, "root.px");
  EXPECT_EQ(s.coordinates()[3].name, "root.x");
  EXPECT_EQ(s.coordinates()[5].name, "root.z");
  EXPECT_EQ(s.coordinates()[6].name, "a");
  EXPECT_EQ(s.coordinates()[7].name, "b");
  EXPECT_FALSE(s.coordinates()[7].angular);
  EXPECT_EQ(s.coordinates()[8].name, "c.z");
  EXPECT_EQ(s.coordinates()[10].name, "c.y");
  EXPECT_EQ(ownCoordinateCount(s.nodes()[5]), 0);
}

// Names are found through the skeleton's index: every node, bone and coordinate by its name,
// absent names and a refused duplicate leave the index as it was, and copies carry it along.
TEST(Skeleton, FindsEveryNameThroughItsIndex) {
  const Skeleton s = branchingTree();
  for (std::size_t i = 0; i < s.nodes().size(); ++i) EXPECT_EQ(s.findNode(s.nodes()[i].name), static_cast<int>(i));
  for (std::size_t i = 0; i < s.bones().size(); ++i) EXPECT_EQ(s.findBone(s.bones()[i].name), static_cast<int>(i));
  for (std::size_t i = 0; i < s.coordinates().size(); ++i)
    EXPECT_EQ(s.findCoordinate(s.coordinates()[i].name), static_cast<int>(i));
  EXPECT_EQ(s.findNode("nope"), -1);
  EXPECT_EQ(s.findBone(""), -1);
  EXPECT_EQ(s.findCoordinate("c.w"), -1);
  Skeleton t = s;
  Node again;
  again.name = "d";
  again.parent = 0;
  EXPECT_THROW(t.addNode(again), InputError);
  EXPECT_EQ(t.findNode("d"), 4);
  Node f;
  f.name = "f";
  f.parent = 4;
  EXPECT_EQ(t.addNode(f), static_cast<int>(s.nodes().size()));
  EXPECT_EQ(t.findNode("f"), static_cast<int>(s.nodes().size()));
  EXPECT_EQ(s.findNode("f"), -1);  // the copy has its own index
}

TEST(ForwardKinematics, HandComputedPosesOfABranchingTree) {
  const Skeleton s = branchingTree();
  // root at (1, 2, 3) turned 90° about z; a turned 90° about z; b slides 0.5; c: Rz(0) Rx(90°) Ry(0).
  const std::vector<double> q = {1, 2, 3, 0, 0, kPi / 2, kPi / 2, 0.5, 0, kPi / 2, 0};
  std::vector<Eigen::Isometry3d> poses(s.nodes().size());
  forwardKinematics(s, q, Eigen::Isometry3d::Identity(), poses);
  const auto at = [&](int i) { return poses[static_cast<std::size_t>(i)].translation(); };
  // Root frame: x → y, y → −x. a at root + R(1,0,0) = (1, 3, 3).
  EXPECT_LT((at(0) - Eigen::Vector3d(1, 2, 3)).norm(), 1e-15);
  EXPECT_LT((at(1) - Eigen::Vector3d(1, 3, 3)).norm(), 1e-15);
  // a's frame is the root's turned 90° more: x → −x, y → −y. b = a + (0,−1,0) then slides along
  // its x (= world −x) by 0.5: (0.5, 2, 3).
  EXPECT_LT((at(2) - Eigen::Vector3d(0.5, 2, 3)).norm(), 1e-15);
  // c = root + (0,0,2); its frame: root·Rz(90°)·Rx(90°): x → −x, y → z, z → y. d = c + (−1,0,0).
  EXPECT_LT((at(3) - Eigen::Vector3d(1, 2, 5)).norm(), 1e-15);
  EXPECT_LT((at(4) - Eigen::Vector3d(0, 2, 5)).norm(), 1e-15);
  Eigen::Matrix3d c_frame;
  c_frame << -1, 0, 0, 0, 0, 1, 0, 1, 0;
  EXPECT_LT((poses[3].linear() - c_frame).norm(), 1e-15);
  // e = b + (0,0,1); its rotation about b's x by 2·(π/2) + 0.1 (mimic of a).
  EXPECT_LT((at(5) - Eigen::Vector3d(0.5, 2, 4)).norm(), 1e-15);
  const Eigen::Matrix3d e_want = rz(kPi) * rx(kPi + 0.1);
  EXPECT_LT((poses[5].linear() - e_want).norm(), 1e-14);

  // Bones: a from a's origin to (0,1,0) of a's frame = b's rest origin; d ends 0.5 along d's x.
  std::vector<Capsule> caps(s.bones().size());
  boneCapsules(s, poses, caps);
  EXPECT_LT((caps[0].a - Eigen::Vector3d(1, 3, 3)).norm(), 1e-15);
  EXPECT_LT((caps[0].b - Eigen::Vector3d(1, 2, 3)).norm(), 1e-15);
  EXPECT_EQ(caps[0].radius, 0.1);
  EXPECT_LT((caps[1].b - Eigen::Vector3d(-0.5, 2, 5)).norm(), 1e-15);
}

TEST(ForwardKinematics, BasePoseMovesEverything) {
  const Skeleton s = branchingTree();
  std::vector<double> q(s.coordinateCount(), 0.0);
  std::vector<Eigen::Isometry3d> at_origin(s.nodes().size()), moved(s.nodes().size());
  forwardKinematics(s, q, Eigen::Isometry3d::Identity(), at_origin);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = rx(0.7) * rz(-0.2);
  base.translation() = Eigen::Vector3d(3, -1, 0.5);
  forwardKinematics(s, q, base, moved);
  for (std::size_t i = 0; i < moved.size(); ++i)
    EXPECT_LT((moved[i].matrix() - (base * at_origin[i]).matrix()).norm(), 1e-14);
}

TEST(ForwardKinematics, JointMotionOfEachType) {
  Joint j;
  double v[6] = {0.3, -0.2, 0.5, 0.1, 0.2, 0.3};
  j.type = JointType::Fixed;
  EXPECT_TRUE(jointMotion(j, v).isApprox(Eigen::Isometry3d::Identity()));
  j.type = JointType::Revolute;
  j.axis = Eigen::Vector3d(0, 1, 0);
  EXPECT_LT((jointMotion(j, v).linear() - ry(0.3)).norm(), 1e-15);
  j.type = JointType::Prismatic;
  EXPECT_LT((jointMotion(j, v).translation() - Eigen::Vector3d(0, 0.3, 0)).norm(), 1e-15);
  j.type = JointType::Free;
  j.order = EulerOrder::YZX;
  const Eigen::Isometry3d m = jointMotion(j, v);
  EXPECT_LT((m.translation() - Eigen::Vector3d(0.3, -0.2, 0.5)).norm(), 1e-15);
  EXPECT_LT((m.linear() - ry(0.1) * rz(0.2) * rx(0.3)).norm(), 1e-15);
}

TEST(ForwardKinematics, WrongSizesAndBadNodesAreInputErrors) {
  const Skeleton s = branchingTree();
  std::vector<double> q(3, 0.0);
  std::vector<Eigen::Isometry3d> poses(s.nodes().size());
  EXPECT_THROW(forwardKinematics(s, q, Eigen::Isometry3d::Identity(), poses), InputError);
  Skeleton t;
  Node n;
  n.name = "x";
  t.addNode(n);
  EXPECT_THROW(t.addNode(n), InputError);  // duplicate name
  Node bad;
  bad.name = "y";
  bad.parent = 5;
  EXPECT_THROW(t.addNode(bad), InputError);
  Node mimic;
  mimic.name = "z";
  mimic.parent = 0;
  mimic.joint.type = JointType::Revolute;
  mimic.mimic.coordinate = 0;  // no coordinate exists yet
  EXPECT_THROW(t.addNode(mimic), InputError);
}

}  // namespace
}  // namespace hriprox
