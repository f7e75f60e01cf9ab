// BVH reader: a small file with every channel layout and the real Boxing_Toes.bvh, against an
// independent forward kinematics written here (channels applied one by one, in file order, as
// the BVH format defines them), plus the documented errors for malformed files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "hriprox/error.hpp"
#include "hriprox/forward_kinematics.hpp"
#include "hriprox/io/bvh.hpp"
#include "support/data_files.hpp"

namespace hriprox::io {
namespace {

const std::string kBoxing = hriprox::testing::dataPath("bvh-assimp/Boxing_Toes.bvh");
const std::string kChannels = std::string(HRIPROX_SOURCE_DIR) + "/tests/data/channels.bvh";

// Independent reference: parses the hierarchy with a plain token loop and computes world
// positions with 4×4 matrices, one matrix per channel in the file's order.
struct RefJoint {
  std::string name;
  int parent = -1;
  Eigen::Vector3d offset;
  std::vector<std::string> channels;
};

struct Reference {
  std::vector<RefJoint> joints;
  std::vector<std::vector<double>> frames;
};

Reference parseReference(const std::string& path, double scale) {
  std::ifstream in(path);
  std::string tok;
  Reference ref;
  std::vector<int> stack;
  int last = -1;
  while (in >> tok) {
    if (tok == "ROOT" || tok == "JOINT") {
      RefJoint j;
      in >> j.name;
      j.parent = stack.empty() ? -1 : stack.back();
      ref.joints.push_back(j);
      last = static_cast<int>(ref.joints.size()) - 1;
    } else if (tok == "End") {
      in >> tok;  // Site
      RefJoint j;
      j.name = ref.joints[static_cast<std::size_t>(stack.back())].name + "_end";
      j.parent = stack.back();
      ref.joints.push_back(j);
      last = static_cast<int>(ref.joints.size()) - 1;
    } else if (tok == "{") {
      stack.push_back(last);
    } else if (tok == "}") {
      stack.pop_back();
    } else if (tok == "OFFSET") {
      auto& o = ref.joints.back().offset;
      in >> o.x() >> o.y() >> o.z();
      o *= scale;
    } else if (tok == "CHANNELS") {
      int n = 0;
      in >> n;
      for (int i = 0; i < n; ++i) {
        in >> tok;
        ref.joints.back().channels.push_back(tok);
      }
    } else if (tok == "MOTION") {
      break;
    }
  }
  int frames = 0;
  double dt = 0;
  in >> tok >> frames >> tok >> tok >> dt;
  std::size_t width = 0;
  for (const auto& j : ref.joints) width += j.channels.size();
  for (int f = 0; f < frames; ++f) {
    std::vector<double> row(width);
    for (double& v : row) in >> v;
    ref.frames.push_back(row);
  }
  return ref;
}

std::vector<Eigen::Vector3d> referencePositions(const Reference& ref, std::size_t f, double scale) {
  std::vector<Eigen::Matrix4d> world(ref.joints.size());
  std::size_t c = 0;
  const auto& row = ref.frames[f];
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < ref.joints.size(); ++i) {
    const RefJoint& j = ref.joints[i];
    // Position channels translate in the parent frame (wherever they stand in the list, as
    // common readers take them); rotation channels compose in the order listed.
    Eigen::Matrix4d local = Eigen::Matrix4d::Identity();
    local.block<3, 1>(0, 3) = j.offset;
    Eigen::Matrix4d rotation = Eigen::Matrix4d::Identity();
    for (const std::string& ch : j.channels) {
      const double v = row[c++];
      Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
      const int axis = ch[0] - 'X';
      if (ch.substr(1) == "position") {
        local(axis, 3) += v * scale;
      } else {
        const double a = v * std::numbers::pi / 180.0, cs = std::cos(a), sn = std::sin(a);
        const int p = (axis + 1) % 3, q = (axis + 2) % 3;
        m(p, p) = cs;
        m(p, q) = -sn;
        m(q, p) = sn;
        m(q, q) = cs;
        rotation = rotation * m;
      }
    }
    local = local * rotation;
    world[i] = j.parent < 0 ? local : world[static_cast<std::size_t>(j.parent)] * local;
    out.push_back(world[i].block<3, 1>(0, 3));
  }
  return out;
}

double maxPositionError(const std::string& path, double scale) {
  const BvhMotion m = readBvh(path, scale);
  const Reference ref = parseReference(path, scale);
  EXPECT_EQ(ref.joints.size(), m.skeleton.nodes().size());
  std::vector<Eigen::Isometry3d> poses(m.skeleton.nodes().size());
  double worst = 0;
  for (std::size_t f = 0; f < m.frame_count; ++f) {
    forwardKinematics(m.skeleton, m.frame(f), Eigen::Isometry3d::Identity(), poses);
    const auto want = referencePositions(ref, f, scale);
    for (std::size_t i = 0; i < poses.size(); ++i) {
      EXPECT_EQ(m.skeleton.nodes()[i].name, ref.joints[i].name);
      worst = std::max(worst, (poses[i].translation() - want[i]).norm());
    }
  }
  return worst;
}

TEST(Bvh, EveryChannelLayoutMatchesTheIndependentReference) {
  const BvhMotion m = readBvh(kChannels, 0.01);
  EXPECT_EQ(m.frame_count, 3u);
  EXPECT_DOUBLE_EQ(m.frame_time, 0.04);
  const Skeleton& s = m.skeleton;
  ASSERT_EQ(s.nodes().size(), 10u);
  EXPECT_EQ(s.nodes()[s.findNode("pelvis")].joint.type, JointType::Free);
  EXPECT_EQ(toString(s.nodes()[s.findNode("pelvis")].joint.order), "ZYX");
  EXPECT_EQ(toString(s.nodes()[s.findNode("spine")].joint.order), "XYZ");
  EXPECT_EQ(toString(s.nodes()[s.findNode("neck")].joint.order), "YZX");
  EXPECT_EQ(s.nodes()[s.findNode("arm")].joint.type, JointType::Revolute);
  EXPECT_EQ(s.nodes()[s.findNode("leg")].joint.type, JointType::Free);
  EXPECT_EQ(s.nodes()[s.findNode("neck_end")].joint.type, JointType::Fixed);
  EXPECT_EQ(s.coordinateCount(), 6u + 3 + 3 + 1 + 3 + 6 + 3);
  // Offsets scaled to metres; positions reordered into x, y, z.
  EXPECT_LT((s.nodes()[0].offset - Eigen::Vector3d(0.01, 0.02, 0.03)).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(m.frame(0)[0], 0.01);   // Xposition 1 → 0.01 m
  EXPECT_DOUBLE_EQ(m.frame(0)[1], 0.02);
  EXPECT_DOUBLE_EQ(m.frame(0)[2], 0.03);
  EXPECT_DOUBLE_EQ(m.frame(0)[3], 10 * std::numbers::pi / 180);  // Zrotation 10°
  EXPECT_LT(maxPositionError(kChannels, 0.01), 1e-12);
  EXPECT_LT(maxPositionError(kChannels, 1.0), 1e-10);
}

TEST(Bvh, BoxingToesFramesJointsAndBones) {
  const BvhMotion m = readBvh(kBoxing);
  EXPECT_EQ(m.frame_count, 3069u);
  EXPECT_DOUBLE_EQ(m.frame_time, 0.01);
  EXPECT_EQ(m.extra_frame_lines, 1u);  // the file holds one more line than it declares
  const Skeleton& s = m.skeleton;
  EXPECT_EQ(s.nodes().size(), 21u + 5u);  // 21 joints and the End Sites of the 5 leaves
  EXPECT_EQ(s.coordinateCount(), 66u);
  for (const char* end : {"Head_end", "LeftWrist_end", "RightWrist_end", "LeftToes_end", "RightToes_end"})
    EXPECT_GE(s.findNode(end), 0) << end;
  for (const Node& n : s.nodes())
    if (n.joint.type == JointType::Spherical) {
      EXPECT_EQ(toString(n.joint.order), "ZXY") << n.name;
    }
  // LeftShoulder → LeftElbow offset 25.590265 cm.
  EXPECT_NEAR(s.nodes()[s.findNode("LeftElbow")].offset.x(), 0.25590265, 1e-15);

  // Every bone keeps its length in every frame (to 1e-12 m).
  std::vector<Eigen::Isometry3d> poses(s.nodes().size());
  double worst = 0;
  for (std::size_t f = 0; f < m.frame_count; ++f) {
    forwardKinematics(s, m.frame(f), Eigen::Isometry3d::Identity(), poses);
    for (const Bone& b : s.bones()) {
      const double length = (poses[static_cast<std::size_t>(b.child)].translation() -
                             poses[static_cast<std::size_t>(b.node)].translation()).norm();
      worst = std::max(worst, std::abs(length - b.end.norm()));
    }
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(Bvh, BoxingToesMatchesTheIndependentReferenceToANanometre) {
  EXPECT_LT(maxPositionError(kBoxing, 0.01), 1e-9);
}

// The `hriprox poses` output of Boxing_Toes.bvh against the independent reference.
TEST(Bvh, PosesCommandMatchesTheIndependentReference) {
  const std::string binary = std::string(HRIPROX_BINARY_DIR) + "/tools/hriprox";
  if (!std::ifstream(binary)) GTEST_SKIP() << "the hriprox binary is not built";
  const std::string out = std::string(HRIPROX_BINARY_DIR) + "/bvh_test_poses.csv";
  const std::string cmd = "'" + binary + "' poses '" + kBoxing + "' --out '" + out + "' 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const Reference ref = parseReference(kBoxing, 0.01);
  std::ifstream in(out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "frame,time,node,x,y,z");
  std::size_t rows = 0, frame = 0, node = 0;
  double worst = 0;
  std::vector<Eigen::Vector3d> want = referencePositions(ref, 0, 0.01);
  while (std::getline(in, line)) {
    std::size_t f = 0;
    double t = 0, x = 0, y = 0, z = 0;
    char name[64];
    ASSERT_EQ(std::sscanf(line.c_str(), "%zu,%lf,%63[^,],%lf,%lf,%lf", &f, &t, name, &x, &y, &z), 6) << line;
    if (f != frame) {
      ASSERT_EQ(node, ref.joints.size());
      frame = f;
      node = 0;
      want = referencePositions(ref, f, 0.01);
    }
    EXPECT_EQ(name, ref.joints[node].name);
    EXPECT_NEAR(t, 0.01 * static_cast<double>(f), 1e-12);
    worst = std::max(worst, (Eigen::Vector3d(x, y, z) - want[node]).norm());
    ++node;
    ++rows;
  }
  EXPECT_EQ(rows, 3069u * 26u);
  EXPECT_LT(worst, 1e-9);
  std::remove(out.c_str());
}

InputError parseError(const std::string& text) {
  std::istringstream in(text);
  try {
    parseBvh(in, "bad.bvh");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("none");
}

const char* kHeader =
    "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    " JOINT b\n {\n  OFFSET 0 1 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 1 0\n  }\n }\n}\n";

TEST(Bvh, MalformedFilesNameTheLineAndWhatWasExpected) {
  const std::string ok = std::string(kHeader) + "MOTION\nFrames: 2\nFrame Time: 0.1\n0 0 0 0 0 0 1 2 3\n0 0 0 0 0 0 1 2 3\n";
  std::istringstream good(ok);
  EXPECT_EQ(parseBvh(good, "ok.bvh").frame_count, 2u);

  // Truncated: the second frame is missing.
  InputError e = parseError(std::string(kHeader) + "MOTION\nFrames: 2\nFrame Time: 0.1\n0 0 0 0 0 0 1 2 3\n");
  EXPECT_EQ(e.source(), "bad.bvh");
  EXPECT_NE(std::string(e.what()).find("expected 2 frames as declared; the file ends after 1"), std::string::npos) << e.what();
  // A frame with a value missing.
  e = parseError(std::string(kHeader) + "MOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0 0 0 0 1 2\n");
  EXPECT_EQ(e.line(), 19);
  EXPECT_NE(std::string(e.what()).find("expected 9 channel values, got 8"), std::string::npos) << e.what();
  // Wrong channel count: 3 announced, 2 names.
  e = parseError("HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation\n}\n");
  EXPECT_EQ(e.line(), 5);
  EXPECT_NE(std::string(e.what()).find("3 channel names"), std::string::npos) << e.what();
  // Unsupported channel mix.
  e = parseError("HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 2 Zrotation Xrotation\n}\n");
  EXPECT_NE(std::string(e.what()).find("none, 1 or 3 rotations"), std::string::npos) << e.what();
  // A bad channel name, a bad number, a missing brace.
  e = parseError("HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 1 Qrotation\n}\n");
  EXPECT_NE(std::string(e.what()).find("Qrotation"), std::string::npos) << e.what();
  e = parseError("HIERARCHY\nROOT a\n{\n OFFSET 0 zero 0\n}\n");
  EXPECT_EQ(e.line(), 4);
  e = parseError("HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 0\n");
  EXPECT_NE(std::string(e.what()).find("the file ends here"), std::string::npos) << e.what();
  e = parseError(std::string(kHeader) + "MOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0 0 0 0 1 2 x\n");
  EXPECT_NE(std::string(e.what()).find("'x'"), std::string::npos) << e.what();
  e = parseError(std::string(kHeader) + "MOTION\nFrames: 1\nFrame Time: 0\n");
  EXPECT_NE(std::string(e.what()).find("frame time > 0"), std::string::npos) << e.what();
  EXPECT_THROW(readBvh("/nonexistent/file.bvh"), InputError);
}

}  // namespace
}  // namespace hriprox::io
