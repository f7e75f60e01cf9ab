// Small skeletons built in code for tests and benchmarks: an 18-node human and an 8-node
// PA-10 shaped like models/human/gypsy18.yaml and models/robots/pa10.yaml (same node names,
// joint types and roughly the same dimensions), a tree with every joint type and Euler order,
// and loaders that prefer the real model files when the model reader is available.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "hriprox/skeleton.hpp"

#if __has_include("hriprox/io/model_file.hpp")
#include "hriprox/io/model_file.hpp"
#define HRIPROX_TEST_HAVE_MODEL_FILE 1
#endif

namespace hriprox::testing {

inline Eigen::Matrix3d rotationAbout(const Eigen::Vector3d& axis, double degrees) {
  return Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, axis.normalized()).toRotationMatrix();
}

// One node owning one bone: to the child added next (`to_child`) or to a free end point.
inline int addNodeWithBone(Skeleton& s, const std::string& name, int parent, const Eigen::Vector3d& offset,
                           const Eigen::Matrix3d& rotation, Joint joint, const Eigen::Vector3d& end,
                           double radius) {
  Node n;
  n.name = name;
  n.parent = parent;
  n.offset = offset;
  n.rotation = rotation;
  n.joint = joint;
  const int index = s.addNode(n);
  Bone b;
  b.name = name;
  b.node = index;
  b.end = end;
  b.surface_radius = radius;
  s.addBone(b);
  return index;
}

// The 18-node human (T-pose, Y along every bone, ZXY joints, free hips).
inline std::shared_ptr<Skeleton> makeHuman18() {
  auto s = std::make_shared<Skeleton>();
  s->name = "human18";
  const Joint free{JointType::Free, Eigen::Vector3d::UnitZ(), EulerOrder::ZXY};
  const Joint ball{JointType::Spherical, Eigen::Vector3d::UnitZ(), EulerOrder::ZXY};
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
  const int hips = addNodeWithBone(*s, "hips", -1, Eigen::Vector3d(0, 0.899, 0), I, free, 0.162 * Y, 0.183);
  const int chest = addNodeWithBone(*s, "chest", hips, 0.162 * Y, I, ball, 0.376 * Y, 0.192);
  const int neck = addNodeWithBone(*s, "neck", chest, 0.376 * Y, I, ball, 0.187 * Y, 0.071);
  addNodeWithBone(*s, "head", neck, 0.187 * Y, I, ball, 0.131 * Y, 0.096);
  for (const double side : {1.0, -1.0}) {
    const std::string p = side > 0 ? "left_" : "right_";
    const int collar = addNodeWithBone(*s, p + "collar", chest, 0.376 * Y, rotationAbout(Z, -90 * side), ball,
                                       0.2075 * Y - 0.002 * side * X, 0.067);
    const int upper = addNodeWithBone(*s, p + "upper_arm", collar, 0.2075 * Y - 0.002 * side * X, I, ball,
                                      0.335 * Y, 0.067);
    const int fore = addNodeWithBone(*s, p + "forearm", upper, 0.335 * Y, I, ball, 0.267 * Y, 0.056);
    addNodeWithBone(*s, p + "hand", fore, 0.267 * Y, I, ball, 0.193 * Y, 0.048);
  }
  for (const double side : {1.0, -1.0}) {
    const std::string p = side > 0 ? "left_" : "right_";
    const int thigh = addNodeWithBone(*s, p + "thigh", hips, 0.086 * side * X, rotationAbout(Z, 180), ball,
                                      0.412 * Y, 0.116);
    const int shin = addNodeWithBone(*s, p + "shin", thigh, 0.412 * Y, I, ball, 0.414 * Y, 0.071);
    addNodeWithBone(*s, p + "foot", shin, 0.414 * Y, rotationAbout(X, 70.2436), ball, 0.216 * Y, 0.056);
  }
  return s;
}

// The 8-node PA-10 (Z up, seven revolute joints S1 … W2 after a fixed base).
inline std::shared_ptr<Skeleton> makePa10() {
  auto s = std::make_shared<Skeleton>();
  s->name = "pa10";
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Z = Eigen::Vector3d::UnitZ();
  const auto rev = [](const Eigen::Vector3d& axis) { return Joint{JointType::Revolute, axis, EulerOrder::ZXY}; };
  const double offsets[] = {0.0, 0.2, 0.115, 0.28, 0.17, 0.25, 0.25, 0.08};
  const double lengths[] = {0.2, 0.115, 0.28, 0.17, 0.25, 0.25, 0.08, 0.12};
  const double radii[] = {0.115, 0.148, 0.098, 0.113, 0.071, 0.09, 0.07, 0.07};
  const char* names[] = {"base", "S1", "S2", "S3", "E1", "E2", "W1", "W2"};
  int parent = -1;
  for (int i = 0; i < 8; ++i) {
    const Joint j = i == 0 ? Joint{} : rev(i % 2 == 1 ? Z : X);
    parent = addNodeWithBone(*s, names[i], parent, offsets[i] * Z, I, j, lengths[i] * Z, radii[i]);
  }
  return s;
}

// A tree with every joint type, every Euler order, tilted axes and rotated node frames: a
// free root (XYZ), a chain of the six spherical orders, and a branch with a revolute, a
// prismatic and a fixed joint.
inline std::shared_ptr<Skeleton> makeAllJointTypes() {
  auto s = std::make_shared<Skeleton>();
  s->name = "all_joint_types";
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
  int parent = addNodeWithBone(*s, "root", -1, Eigen::Vector3d(0.1, -0.2, 0.3), rotationAbout(X + Z, 30),
                               Joint{JointType::Free, Z, EulerOrder::XYZ}, Eigen::Vector3d(0.05, 0.2, 0.0), 0.1);
  const int root = parent;
  const EulerOrder orders[] = {EulerOrder::XYZ, EulerOrder::XZY, EulerOrder::YXZ,
                               EulerOrder::YZX, EulerOrder::ZXY, EulerOrder::ZYX};
  for (int k = 0; k < 6; ++k) {
    const std::string name = "ball_" + std::string(toString(orders[k]));
    parent = addNodeWithBone(*s, name, parent, Eigen::Vector3d(0.03 * k, 0.2, -0.01 * k),
                             rotationAbout(Eigen::Vector3d(1, 2, 3 - k), 20.0 * k),
                             Joint{JointType::Spherical, Z, orders[k]}, Eigen::Vector3d(0.02, 0.2, 0.05), 0.05);
  }
  const int hinge = addNodeWithBone(*s, "hinge", root, Eigen::Vector3d(0.2, 0.0, 0.1), rotationAbout(Y, 45),
                                    Joint{JointType::Revolute, Eigen::Vector3d(1, 1, 0).normalized(), EulerOrder::ZXY},
                                    Eigen::Vector3d(0.0, 0.3, 0.0), 0.04);
  const int slider = addNodeWithBone(*s, "slider", hinge, Eigen::Vector3d(0.0, 0.3, 0.0), rotationAbout(Z, 10),
                                     Joint{JointType::Prismatic, Eigen::Vector3d(0, 0.6, 0.8), EulerOrder::ZXY},
                                     Eigen::Vector3d(0.1, 0.1, 0.0), 0.03);
  addNodeWithBone(*s, "fixed_tip", slider, Eigen::Vector3d(0.1, 0.1, 0.0), rotationAbout(X, -60), Joint{},
                  Eigen::Vector3d(0.0, 0.15, 0.0), 0.02);
  return s;
}

// A copy of `s` whose bones are moved off their joint axes: bone k's segment runs from
// start_k = the node origin + a sideways step to end_k + another, the steps different per
// bone and not parallel to the segment, as a fitted capsule's segment lies (lengths in m).
inline std::shared_ptr<Skeleton> withOffsetSegments(const Skeleton& s) {
  auto out = std::make_shared<Skeleton>();
  out->name = s.name + "_offset";
  for (const Node& n : s.nodes()) out->addNode(n);
  out->coordinates() = s.coordinates();
  for (std::size_t k = 0; k < s.bones().size(); ++k) {
    Bone b = s.bones()[k];
    const double f = static_cast<double>(k) + 1.0;
    b.start = Eigen::Vector3d(0.03 * std::cos(f), -0.05 * std::sin(1.7 * f), 0.02 + 0.01 * f);
    b.end += Eigen::Vector3d(-0.04 * std::sin(f), 0.06 * std::cos(0.9 * f), -0.015);
    b.child = -1;  // the end is no longer the child's origin
    out->addBone(b);
  }
  return out;
}

// The real model file when the model reader and the file are there, else the code-built copy.
inline std::shared_ptr<const Skeleton> loadOrBuild(const std::string& relative_path,
                                                   std::shared_ptr<Skeleton> (*build)()) {
#ifdef HRIPROX_TEST_HAVE_MODEL_FILE
  const std::string path = std::string(HRIPROX_SOURCE_DIR) + "/" + relative_path;
  if (std::filesystem::exists(path)) return std::make_shared<const Skeleton>(io::loadSkeleton(path));
#else
  static_cast<void>(relative_path);
#endif
  return build();
}

inline std::shared_ptr<const Skeleton> humanModel() { return loadOrBuild("models/human/gypsy18.yaml", makeHuman18); }
inline std::shared_ptr<const Skeleton> pa10Model() { return loadOrBuild("models/robots/pa10.yaml", makePa10); }

}  // namespace hriprox::testing
