// Model files name each bone's real surface (`mesh:`): read, written back, resolved beside the
// model file or in a --meshes directory, loaded; a missing mesh is an error naming the bone.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "hriprox/error.hpp"
#include "hriprox/io/bone_meshes.hpp"
#include "hriprox/io/mesh.hpp"
#include "hriprox/io/model_yaml.hpp"
#include "hriprox/volume/pa10_links.hpp"
#include "support/data_files.hpp"

namespace hriprox::io {
namespace {

const std::string kModel = "name: t\nnodes:\n  - name: root\n    joint: {type: free}\n"
                           "    bone: {end: [0, 0, 0.3], radius: 0.05, mesh: part.stl}\n"
                           "  - name: a\n    parent: root\n    bone: {end: [0, 0, 0.2], radius: 0.04}\n";

std::filesystem::path tempDir() {
  auto d = std::filesystem::temp_directory_path() / ("hriprox_meshes_" + std::to_string(std::random_device{}()));
  std::filesystem::create_directories(d);
  return d;
}

// A closed tetrahedron as ASCII STL.
void writeTetrahedron(const std::filesystem::path& path) {
  std::ofstream out(path);
  const char* facets[4][3] = {{"0 0 0", "0 1 0", "1 0 0"}, {"0 0 0", "1 0 0", "0 0 1"},
                              {"0 0 0", "0 0 1", "0 1 0"}, {"1 0 0", "0 1 0", "0 0 1"}};
  out << "solid t\n";
  for (const auto& f : facets) {
    out << "facet normal 0 0 0\nouter loop\n";
    for (const char* v : f) out << "vertex " << v << "\n";
    out << "endloop\nendfacet\n";
  }
  out << "endsolid t\n";
}

TEST(BoneMeshes, ReadWrittenBackAndResolved) {
  const Skeleton s = parseModelYaml(kModel, "t.yaml");
  ASSERT_EQ(s.bones().size(), 2u);
  EXPECT_EQ(s.bones()[0].mesh, "part.stl");
  EXPECT_EQ(s.bones()[1].mesh, "");
  const Skeleton back = parseModelYaml(writeModelYaml(s), "written.yaml");
  EXPECT_EQ(back.bones()[0].mesh, "part.stl");
  EXPECT_EQ(back.bones()[1].mesh, "");

  const auto dir = tempDir();
  const std::string model = (dir / "t.yaml").string();
  EXPECT_EQ(boneMeshPath(s.bones()[0], model), (dir / "part.stl").string());
  EXPECT_EQ(boneMeshPath(s.bones()[1], model), "");
  // Not beside the model: looked for in the --meshes directory.
  EXPECT_EQ(boneMeshPath(s.bones()[0], model, "/elsewhere"), "/elsewhere/part.stl");
  // A missing mesh names the file, the bone and the model.
  try {
    loadBoneMeshes(s, model);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("part.stl"), std::string::npos) << what;
    EXPECT_NE(what.find("bone 'root'"), std::string::npos) << what;
    EXPECT_NE(what.find("--meshes"), std::string::npos) << what;
  }
  writeTetrahedron(dir / "part.stl");
  const auto meshes = loadBoneMeshes(s, model, "/elsewhere");  // beside the model wins
  ASSERT_EQ(meshes.size(), 2u);
  ASSERT_TRUE(meshes[0]);
  EXPECT_FALSE(meshes[1]);
  EXPECT_EQ(meshes[0]->triangles.size(), 4u);
  EXPECT_EQ(meshes[0]->vertices.size(), 4u);
  std::filesystem::remove_all(dir);
}

TEST(BoneMeshes, BadMeshKeyNamesTheLine) {
  const std::string head = "name: t\nnodes:\n  - name: root\n    joint: {type: free}\n";
  try {
    parseModelYaml(head + "    bone:\n      end: [0, 0, 1]\n      radius: 0.1\n      mesh: ''\n", "m.yaml");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 8);
    EXPECT_NE(e.field().find("mesh"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseModelYaml(head + "    bone: {end: [0, 0, 1], radius: 0.1, mesh: [a, b]}\n", "m.yaml"),
               InputError);
}

// The shipped PA-10 names the Choreonoid mesh of each of its eight links.
TEST(BoneMeshes, Pa10NamesItsLinkMeshes) {
  HRIPROX_DATA_OR_SKIP(stl, "pa10-derived/choreonoid_stl");
  const std::string model = std::string(HRIPROX_SOURCE_DIR) + "/models/robots/pa10.yaml";
  const Skeleton pa10 = readModelYaml(model);
  const auto meshes = loadBoneMeshes(pa10, model, stl);
  ASSERT_EQ(meshes.size(), volume::kPa10Links.size());
  for (const volume::Pa10Link& l : volume::kPa10Links) {
    const int b = pa10.findBone(l.bone);
    ASSERT_GE(b, 0) << l.bone;
    EXPECT_EQ(pa10.bones()[static_cast<std::size_t>(b)].mesh, l.mesh);
    ASSERT_TRUE(meshes[static_cast<std::size_t>(b)]);
    EXPECT_EQ(meshes[static_cast<std::size_t>(b)]->triangles.size(), readMesh(stl + "/" + std::string(l.mesh)).triangles.size());
  }
}

}  // namespace
}  // namespace hriprox::io
