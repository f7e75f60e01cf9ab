// `hriprox fit` end to end on every plain URDF of ../shared/data (the Panda with its package)
// and on the PA-10 model with its Choreonoid meshes: exit codes, the model file and JSON it
// writes, links without geometry listed on standard error, exact containment of every vertex
// of every fitted link (re-read from the mesh files), and the errors for a missing package or
// mesh.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hriprox/io/mesh.hpp"
#include "hriprox/io/model_yaml.hpp"
#include "hriprox/volume/capsule_fit.hpp"

namespace {

namespace fs = std::filesystem;
using namespace hriprox;

const std::string kBinary = std::string(HRIPROX_BINARY_DIR) + "/tools/hriprox";
const std::string kPanda = std::string(HRIPROX_SHARED_DATA) + "/urdf/panda.urdf";
const std::string kPandaPackage = std::string(HRIPROX_SHARED_DATA) + "/urdf/panda_meshes";
const std::string kPa10 = std::string(HRIPROX_SOURCE_DIR) + "/models/robots/pa10.yaml";
const std::string kPa10Meshes = std::string(HRIPROX_SHARED_DATA) + "/pa10-derived/choreonoid_stl";

struct CommandRun {
  int status = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class FitCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kBinary)) GTEST_SKIP() << "hriprox not built at " << kBinary;
    dir_ = fs::temp_directory_path() / ("hriprox_fit_" + std::to_string(getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  CommandRun run(const std::string& args) const {
    CommandRun r;
    const std::string err = (dir_ / "stderr.txt").string();
    const std::string command = "'" + kBinary + "' " + args + " 2>'" + err + "'";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return r;
    char buf[4096];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
    const int status = pclose(pipe);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.err = slurp(err);
    return r;
  }
  fs::path dir_;
};

// Every vertex of every mesh a link was fitted to lies in its capsule (exactly: the distance
// of each vertex, as assimp reads it, to the segment is at most the radius).
void expectHoldsEveryVertex(const nlohmann::json& link) {
  const auto& c = link["capsule"];
  const auto point = [](const nlohmann::json& p) {
    return Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  };
  const Capsule capsule{point(c["a"]), point(c["b"]), c["r"].get<double>()};
  for (const auto& g : link["geometry"]) {
    const std::string text = g;
    const std::string path = text.substr(0, text.find(' '));
    if (!fs::exists(path)) continue;  // a primitive
    const auto vertices = volumes::uniqueVertices(io::readMesh(path));
    EXPECT_LE(volumes::farthestFromSegment(vertices, capsule), capsule.radius) << link["link"] << " " << path;
  }
}

TEST_F(FitCli, PandaEveryLinkWithGeometryGetsAFittedCapsule) {
  const CommandRun r = run("fit '" + kPanda + "' --package example-robot-data='" + kPandaPackage + "' --out '" +
                           (dir_ / "panda.yaml").string() + "' --json '" + (dir_ / "panda.json").string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  // panda_link8 and panda_hand_tcp are frames without geometry: no bone, named on stderr.
  EXPECT_NE(r.err.find("panda_link8"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("panda_hand_tcp"), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(dir_ / "panda.json"));
  ASSERT_EQ(j["links"].size(), 11u);
  for (const auto& l : j["links"]) {
    EXPECT_GT(l["capsule_m3"].get<double>(), 0.0) << l["link"];
    EXPECT_GE(l["capsule_m3"].get<double>(), l["hull_m3"].get<double>()) << l["link"];
    if (!l["geometry_m3"].is_null()) {
      EXPECT_GE(l["hull_m3"].get<double>(), 0.999 * l["geometry_m3"].get<double>()) << l["link"];
    }
    expectHoldsEveryVertex(l);
  }
  // The model file reads back with one bone per link with geometry, each commented.
  const Skeleton s = io::readModelYaml((dir_ / "panda.yaml").string());
  EXPECT_EQ(s.nodes().size(), 13u);
  EXPECT_EQ(s.bones().size(), 11u);
  EXPECT_LT(s.findBone("panda_link8"), 0);
  const std::string yaml = slurp(dir_ / "panda.yaml");
  EXPECT_NE(yaml.find("# fitted to link1.stl"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("# Bones fitted by `hriprox fit"), std::string::npos);
}

TEST_F(FitCli, MissingPackageOrMeshIsAnErrorNamingIt) {
  CommandRun r = run("fit '" + kPanda + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("package://example-robot-data/robots/panda_description/meshes/collision/link0.stl"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--package"), std::string::npos) << r.err;
  // A package directory without the mesh: the file it looked for is named.
  r = run("fit '" + kPanda + "' --package example-robot-data='" + dir_.string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find((dir_ / "robots/panda_description/meshes/collision/link0.stl").string()), std::string::npos) << r.err;
  // An unreadable mesh.
  const fs::path pkg = dir_ / "pkg" / "robots/panda_description/meshes/collision";
  fs::create_directories(pkg);
  std::ofstream(pkg / "link0.stl") << "not a mesh\n";
  r = run("fit '" + kPanda + "' --package example-robot-data='" + (dir_ / "pkg").string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("link0.stl"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("panda_link0"), std::string::npos) << r.err;
  // A model file needs --meshes; --help works.
  EXPECT_EQ(run("fit '" + kPa10 + "'").status, 2);
  EXPECT_EQ(run("fit --help").status, 0);
}

// The PA-10 model with the Choreonoid meshes: every bone fitted to its part (W2 with the
// fingers at both ends of their travel), the kinematics kept.
TEST_F(FitCli, Pa10ModelWithItsMeshes) {
  const CommandRun r = run("fit '" + kPa10 + "' --meshes '" + kPa10Meshes + "' --out '" + (dir_ / "pa10.yaml").string() +
                           "' --json '" + (dir_ / "pa10.json").string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(dir_ / "pa10.json"));
  ASSERT_EQ(j["links"].size(), 8u);
  for (const auto& l : j["links"]) expectHoldsEveryVertex(l);
  EXPECT_EQ(j["links"][7]["geometry"].size(), 3u);  // J7 and the two fingers
  const Skeleton fitted = io::readModelYaml((dir_ / "pa10.yaml").string());
  const Skeleton shipped = io::readModelYaml(kPa10);
  ASSERT_EQ(fitted.nodes().size(), shipped.nodes().size());
  for (std::size_t i = 0; i < shipped.nodes().size(); ++i)
    EXPECT_LT((fitted.nodes()[i].offset - shipped.nodes()[i].offset).norm(), 1e-15);
  ASSERT_EQ(fitted.bones().size(), 8u);
}

}  // namespace
