// URDF reader on the real Panda (its collision meshes through package://), on the PA-10 chain
// written as a URDF (same poses as pa10.yaml), radii of primitive geometry, and bad files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include "hriprox/error.hpp"
#include "hriprox/forward_kinematics.hpp"
#include "hriprox/io/model_file.hpp"
#include "hriprox/io/model_yaml.hpp"
#include "hriprox/io/urdf.hpp"
#include "support/data_files.hpp"

namespace hriprox::io {
namespace {

// The Panda is in no Debian package: its tests skip when it is absent (support/data_files.hpp).
const std::string kPandaMeshes = hriprox::testing::dataPath("urdf/panda_meshes");
const std::string kPa10Like = std::string(HRIPROX_SOURCE_DIR) + "/tests/data/pa10_like.urdf";
const std::string kPa10 = std::string(HRIPROX_SOURCE_DIR) + "/models/robots/pa10.yaml";

UrdfOptions pandaOptions(std::vector<std::string>* warnings = nullptr) {
  UrdfOptions o;
  o.packages = {{"example-robot-data", kPandaMeshes}};
  o.warn = [warnings](const std::string& m) {
    if (warnings) warnings->push_back(m);
  };
  return o;
}

UrdfOptions quietOptions() {
  UrdfOptions o;
  o.warn = [](const std::string&) {};
  return o;
}

LoadOptions quietLoad() {
  LoadOptions o;
  o.quiet = true;
  return o;
}

TEST(Urdf, PandaJointsAndLimits) {
  HRIPROX_DATA_OR_SKIP(kPanda, "urdf/panda.urdf");
  const Skeleton s = readUrdf(kPanda, pandaOptions());
  EXPECT_EQ(s.name, "panda");
  ASSERT_EQ(s.nodes().size(), 13u);  // links 0–8, hand, hand_tcp, two fingers
  EXPECT_EQ(s.bones().size(), 13u);
  // 7 arm joints and finger_joint1; finger_joint2 mimics finger_joint1.
  ASSERT_EQ(s.coordinateCount(), 8u);
  const double lower[] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  const double upper[] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  for (int k = 0; k < 7; ++k) {
    const Coordinate& c = s.coordinates()[static_cast<std::size_t>(k)];
    EXPECT_EQ(c.name, "panda_joint" + std::to_string(k + 1));
    EXPECT_EQ(c.lower, lower[k]);
    EXPECT_EQ(c.upper, upper[k]);
    EXPECT_TRUE(c.angular);
  }
  EXPECT_EQ(s.coordinates()[7].name, "panda_finger_joint1");
  EXPECT_FALSE(s.coordinates()[7].angular);
  EXPECT_EQ(s.coordinates()[7].upper, 0.04);
  const Node& right = s.nodes()[static_cast<std::size_t>(s.findNode("panda_rightfinger"))];
  EXPECT_EQ(right.mimic.coordinate, 7);
  EXPECT_EQ(s.nodes()[0].name, "panda_link0");
}

TEST(Urdf, PandaHomePoseByHand) {
  HRIPROX_DATA_OR_SKIP(kPanda, "urdf/panda.urdf");
  const Skeleton s = readUrdf(kPanda, pandaOptions());
  std::vector<double> q(s.coordinateCount(), 0.0);
  q[7] = 0.03;  // fingers 3 cm open each
  std::vector<Eigen::Isometry3d> poses(s.nodes().size());
  forwardKinematics(s, q, Eigen::Isometry3d::Identity(), poses);
  const auto at = [&](const char* n) { return poses[static_cast<std::size_t>(s.findNode(n))].translation(); };
  // From the joint origins: link1 z 0.333; link3 = Rx(−90°)·(0, −0.316, 0) up; link4 +0.0825 x;
  // link5 = Rx(90°)·(−0.0825, 0.384, 0); link7 +0.088 x; link8 = Rx(90°)·(0, 0, 0.107) down.
  EXPECT_LT((at("panda_link1") - Eigen::Vector3d(0, 0, 0.333)).norm(), 1e-12);
  EXPECT_LT((at("panda_link3") - Eigen::Vector3d(0, 0, 0.649)).norm(), 1e-12);
  EXPECT_LT((at("panda_link4") - Eigen::Vector3d(0.0825, 0, 0.649)).norm(), 1e-12);
  EXPECT_LT((at("panda_link5") - Eigen::Vector3d(0, 0, 1.033)).norm(), 1e-12);
  EXPECT_LT((at("panda_link7") - Eigen::Vector3d(0.088, 0, 1.033)).norm(), 1e-12);
  EXPECT_LT((at("panda_link8") - Eigen::Vector3d(0.088, 0, 0.926)).norm(), 1e-12);
  // The hand points down; TCP 0.1034 below the flange; the fingers 0.0584 below, 2 × 0.03 apart
  // along the hand's y axis (turned −45° about z).
  EXPECT_LT((at("panda_hand_tcp") - Eigen::Vector3d(0.088, 0, 0.926 - 0.1034)).norm(), 1e-12);
  const Eigen::Vector3d gap = at("panda_leftfinger") - at("panda_rightfinger");
  EXPECT_NEAR(gap.norm(), 0.06, 1e-12);
  EXPECT_NEAR(at("panda_leftfinger").z(), 0.926 - 0.0584, 1e-12);
  EXPECT_NEAR(std::abs(gap.x()), std::abs(gap.y()), 1e-12);
}

TEST(Urdf, PandaRadiiFromTheCollisionMeshes) {
  HRIPROX_DATA_OR_SKIP(kPanda, "urdf/panda.urdf");
  std::vector<std::string> warnings;
  const Skeleton s = readUrdf(kPanda, pandaOptions(&warnings));
  for (const Bone& b : s.bones()) {
    EXPECT_TRUE(std::isfinite(b.surface_radius));
    EXPECT_LT(b.surface_radius, 0.3) << b.name;
  }
  // Arm links carry meshes: their radii are fitted (not the default).
  for (int k = 0; k <= 7; ++k) {
    const Bone& b = s.bones()[static_cast<std::size_t>(s.findBone("panda_link" + std::to_string(k)))];
    EXPECT_GT(b.surface_radius, 0.05) << b.name;
    EXPECT_NE(b.surface_radius, 0.05) << b.name;
  }
  // panda_link8 has no geometry at all: the default, with a warning.
  EXPECT_EQ(s.bones()[static_cast<std::size_t>(s.findBone("panda_link8"))].surface_radius, 0.05);
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings[0].find("panda_link8"), std::string::npos);
  // Without the package mapping the meshes cannot be found: warnings, default radii.
  std::vector<std::string> unresolved;
  UrdfOptions bare;
  bare.warn = [&](const std::string& m) { unresolved.push_back(m); };
  const Skeleton t = readUrdf(kPanda, bare);
  EXPECT_GE(unresolved.size(), 9u);
  EXPECT_NE(unresolved[0].find("package://example-robot-data"), std::string::npos);
  // A search path holding a folder named after the package works as well.
  UrdfOptions searched;
  searched.warn = [](const std::string&) {};
  const std::string parent = std::string(HRIPROX_BINARY_DIR) + "/urdf_test_packages";
  std::filesystem::create_directories(parent);
  std::filesystem::remove(parent + "/example-robot-data");
  std::filesystem::create_directory_symlink(kPandaMeshes, parent + "/example-robot-data");
  searched.package_paths = {parent};
  const Skeleton u = readUrdf(kPanda, searched);
  for (std::size_t k = 0; k < s.bones().size(); ++k) EXPECT_EQ(u.bones()[k].surface_radius, s.bones()[k].surface_radius);
  std::filesystem::remove_all(parent);
}

TEST(Urdf, Pa10FromUrdfAndFromTheModelFileGiveTheSamePoses) {
  const Skeleton u = readUrdf(kPa10Like, quietOptions());
  const Skeleton y = readModelYaml(kPa10);
  ASSERT_EQ(u.coordinateCount(), 7u);
  ASSERT_EQ(u.nodes().size(), y.nodes().size());
  for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(u.coordinates()[k].upper, y.coordinates()[k].upper, 1e-15);
  EXPECT_TRUE(std::isinf(u.coordinates()[6].upper));  // continuous
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-3, 3);
  std::vector<Eigen::Isometry3d> pu(8), py(8);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<double> q(7);
    for (double& v : q) v = angle(rng);
    forwardKinematics(u, q, Eigen::Isometry3d::Identity(), pu);
    forwardKinematics(y, q, Eigen::Isometry3d::Identity(), py);
    for (std::size_t i = 0; i < 8; ++i) EXPECT_LT((pu[i].matrix() - py[i].matrix()).norm(), 1e-14);
  }
}

TEST(Urdf, RadiiOfPrimitiveGeometry) {
  const Skeleton u = readUrdf(kPa10Like, quietOptions());
  const auto radius = [&](const char* n) { return u.bones()[static_cast<std::size_t>(u.findBone(n))].surface_radius; };
  // Cylinder centred on the bone (0…0.2): its radius, within the polygon's 1/cos(π/64).
  EXPECT_GE(radius("base"), 0.115);
  EXPECT_LT(radius("base"), 0.115 / std::cos(std::numbers::pi / 64) + 1e-12);
  // Sphere of 0.1 at the origin of a 0.115 bone: exactly 0.1.
  EXPECT_DOUBLE_EQ(radius("S1"), 0.1);
  // Box 0.1 × 0.2 × 0.28 along a 0.28 bone: the corner distance hypot(0.05, 0.1).
  EXPECT_NEAR(radius("S2"), std::hypot(0.05, 0.1), 1e-15);
  // Capsule radius 0.05, length 0.17 lying on a 0.17 bone: exactly 0.05.
  EXPECT_NEAR(radius("S3"), 0.05, 1e-15);
  // Links without geometry: the default radius.
  EXPECT_EQ(radius("E1"), 0.05);
  // The same through loadSkeleton.
  EXPECT_EQ(loadSkeleton(kPa10Like, quietLoad()).nodes().size(), 8u);
}

// Origins with rpy (URDF: fixed-axis roll about x, then pitch about y, then yaw about z, i.e.
// R = Rz(yaw)·Ry(pitch)·Rx(roll)), as UR and iiwa files use them, and a visual-only link.
TEST(Urdf, RpyOriginsAndVisualGeometryByHand) {
  const std::string xml =
      "<robot name=\"rpy\">\n"
      "<link name=\"base\"><visual><geometry><sphere radius=\"0.07\"/></geometry></visual></link>\n"
      "<link name=\"upper\"/><link name=\"tool\"/>\n"
      "<joint name=\"shoulder\" type=\"continuous\"><parent link=\"base\"/><child link=\"upper\"/>"
      "<origin xyz=\"0 0 0.1\" rpy=\"1.5707963267948966 0 1.5707963267948966\"/><axis xyz=\"0 0 1\"/></joint>\n"
      "<joint name=\"flange\" type=\"fixed\"><parent link=\"upper\"/><child link=\"tool\"/>"
      "<origin xyz=\"0.4 0 0\"/></joint>\n</robot>\n";
  std::vector<std::string> warnings;
  UrdfOptions o;
  o.warn = [&](const std::string& m) { warnings.push_back(m); };
  const Skeleton s = parseUrdf(xml, "rpy.urdf", o);
  ASSERT_EQ(s.coordinateCount(), 1u);
  EXPECT_TRUE(std::isinf(s.coordinates()[0].upper));
  // rpy (90°, 0, 90°): Rz(90°)·Rx(90°) maps x → y, y → z, z → x.
  Eigen::Matrix3d want;
  want << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  EXPECT_LT((s.nodes()[1].rotation - want).norm(), 1e-15);
  // The joint turns about the upper link's z (= world x). At 90° the tool, 0.4 along the
  // upper link's x (= world y), moves to world z: (0, 0, 0.1 + 0.4).
  std::vector<Eigen::Isometry3d> poses(3);
  const std::vector<double> q = {std::numbers::pi / 2};
  forwardKinematics(s, q, Eigen::Isometry3d::Identity(), poses);
  EXPECT_LT((poses[2].translation() - Eigen::Vector3d(0, 0, 0.5)).norm(), 1e-15);
  // Visual geometry stands in for missing collision geometry: base bone (0.1 long) holds the
  // sphere at its start, radius 0.07.
  EXPECT_DOUBLE_EQ(s.bones()[0].surface_radius, 0.07);
  // `upper` has no geometry: the default and a warning; `tool` is a bare end frame: radius 0.
  EXPECT_EQ(s.bones()[1].surface_radius, 0.05);
  EXPECT_EQ(s.bones()[2].surface_radius, 0.0);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("'upper'"), std::string::npos);
}

InputError urdfError(const std::string& xml, UrdfOptions options = {}) {
  options.warn = [](const std::string&) {};
  try {
    parseUrdf(xml, "bad.urdf", options);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << xml;
  return InputError("none");
}

TEST(Urdf, BadFilesGiveTheDocumentedErrors) {
  InputError e = urdfError("<robot name=\"r\">\n  <link name=\"only\"/>\n</robot>\n");
  EXPECT_NE(std::string(e.what()).find("at least one joint"), std::string::npos) << e.what();
  EXPECT_EQ(e.line(), 1);
  e = urdfError("<robot name=\"r\"><link name=\"a\"/>");
  EXPECT_NE(std::string(e.what()).find("valid URDF"), std::string::npos) << e.what();
  e = urdfError(
      "<robot name=\"r\">\n<link name=\"a\"/><link name=\"b\"/>\n"
      "<joint name=\"j\" type=\"floating\"><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(std::string(e.what()).find("floating and planar joints are not supported"), std::string::npos) << e.what();
  const std::string mimic =
      "<robot name=\"r\">\n<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\n"
      "<joint name=\"j1\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/></joint>\n"
      "<joint name=\"j2\" type=\"continuous\"><parent link=\"b\"/><child link=\"c\"/><axis xyz=\"0 0 1\"/>"
      "<mimic joint=\"j1\" multiplier=\"-2\" offset=\"0.5\"/></joint>\n</robot>\n";
  UrdfOptions refuse;
  refuse.mimic = MimicPolicy::Refuse;
  e = urdfError(mimic, refuse);
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(std::string(e.what()).find("mimics 'j1'"), std::string::npos) << e.what();
  // Followed: j2 = −2 · j1 + 0.5, no coordinate of its own; independent: a coordinate.
  const Skeleton followed = parseUrdf(mimic, "m.urdf", quietOptions());
  EXPECT_EQ(followed.coordinateCount(), 1u);
  std::vector<Eigen::Isometry3d> poses(3);
  const std::vector<double> q = {1.0};
  forwardKinematics(followed, q, Eigen::Isometry3d::Identity(), poses);
  // c turns by j1 + j2 = 1 − 2 + 0.5 = −0.5 about z.
  EXPECT_LT((poses[2].linear() - Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix()).norm(), 1e-15);
  UrdfOptions independent;
  independent.mimic = MimicPolicy::Independent;
  independent.warn = [](const std::string&) {};
  EXPECT_EQ(parseUrdf(mimic, "m.urdf", independent).coordinateCount(), 2u);
  EXPECT_THROW(readUrdf("/nonexistent/robot.urdf"), InputError);
}

// Joint graphs that are not trees (urdfdom leaks the model it half built on them: found by
// fuzz_urdf) are refused before urdfdom, with the joint's line; a commented-out joint counts
// for nothing.
TEST(Urdf, JointsThatDoNotFormATreeAreRefused) {
  const std::string links = "<robot name=\"r\">\n<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\n";
  const auto joint = [](const char* name, const char* parent, const char* child) {
    return std::string("<joint name=\"") + name + "\" type=\"fixed\"><parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/></joint>\n";
  };
  InputError e = urdfError(links + joint("ab", "a", "b") + joint("self", "b", "b") + "</robot>\n");
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(std::string(e.what()).find("joint 'self'"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("other than its child"), std::string::npos) << e.what();
  e = urdfError(links + joint("ab", "a", "b") + joint("bc", "b", "c") + joint("ac", "a", "c") + "</robot>\n");
  EXPECT_EQ(e.line(), 5);
  EXPECT_NE(std::string(e.what()).find("already the child of joint 'bc' (line 4)"), std::string::npos) << e.what();
  e = urdfError(links + joint("ab", "a", "b") + joint("bc", "b", "c") + joint("ca", "c", "a") + "</robot>\n");
  EXPECT_NE(std::string(e.what()).find("its own ancestor"), std::string::npos) << e.what();
  // A loop only in a comment is no loop.
  const Skeleton ok = parseUrdf(links + joint("ab", "a", "b") + joint("bc", "b", "c") + "<!-- " +
                                    joint("ca", "c", "a") + " -->\n</robot>\n",
                                "ok.urdf", quietOptions());
  EXPECT_EQ(ok.nodes().size(), 3u);
}

}  // namespace
}  // namespace hriprox::io
