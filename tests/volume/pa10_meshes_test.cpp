// The real PA-10 link meshes: readable, closed, union volumes as tabulated in
// pa10_link_volumes.csv, and every fitted bounding volume holds every vertex.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <Eigen/Geometry>

#include "hriprox/error.hpp"
#include "hriprox/io/mesh.hpp"
#include "hriprox/io/model_yaml.hpp"
#include "hriprox/volume/enclosing_sphere.hpp"
#include "hriprox/volume/capsule_fit.hpp"
#include "hriprox/volume/link_volumes.hpp"
#include "hriprox/volume/pa10_links.hpp"
#include "support/data_files.hpp"

namespace hriprox {
namespace {

// The PA-10 meshes are in no Debian package: the tests skip when they are absent.

struct Tabulated {
  double sum_cm3 = 0, union_cm3 = 0, sphere_r = 0;
};

// The Choreonoid rows of the table, by mesh file stem (J1, …).
std::map<std::string, Tabulated> readTable(const std::string& data) {
  std::ifstream in(data + "/pa10-derived/pa10_link_volumes.csv");
  std::map<std::string, Tabulated> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("choreonoid,", 0) != 0) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    const std::string file = f[1].substr(f[1].rfind('/') + 1);
    out[file.substr(0, file.find('.'))] = {std::stod(f[3]), std::stod(f[4]), std::stod(f[10])};
  }
  return out;
}

TEST(Pa10Meshes, UnionVolumesMatchTheTableAndShapesHoldEveryVertex) {
  HRIPROX_DATA_OR_SKIP(derived, "pa10-derived");
  const std::string data = derived + "/..";
  const auto table = readTable(data);
  ASSERT_EQ(table.size(), 8u);
  // Bone ends of models/robots/pa10_bone_bound.yaml (PA10.body translations), in each link's frame.
  const std::map<std::string, Eigen::Vector3d> bone_end = {
      {"base", {0, 0, 0.2}}, {"S1", {0, 0, 0.115}}, {"S2", {0, 0, 0.28}}, {"S3", {0, 0, 0.17}},
      {"E1", {0, 0, 0.25}},  {"E2", {-0.0025, 0, 0.25}}, {"W1", {0, 0, 0.08}}, {"W2", {0, 0, 0.16}}};
  volume::LinkVolumeOptions options;
  options.sphere_counts = {3};
  options.sphere_union_columns = 128;
  for (const auto& link : volume::kPa10Links) {
    SCOPED_TRACE(std::string(link.table_name));
    const auto mesh = io::readMesh(data + "/pa10-derived/choreonoid_stl/" + std::string(link.mesh));
    EXPECT_EQ(volume::badEdgeCount(mesh), 0u);
    const std::string stem(link.mesh.substr(0, link.mesh.find('.')));
    const Tabulated& t = table.at(stem);
    const auto fit = volume::analyseLink(mesh, Segment{Eigen::Vector3d::Zero(), bone_end.at(std::string(link.bone))}, options);
    EXPECT_NEAR(fit.real.signed_sum * 1e6, t.sum_cm3, 0.1);
    // The table's union came from a 120×120 rasterisation (≈ 0.3 %).
    EXPECT_NEAR(fit.real.volume * 1e6, t.union_cm3, 0.005 * t.union_cm3);
    EXPECT_LE(fit.real.error_estimate * 1e6, 1.0);
    EXPECT_LE(fit.real.volume, fit.real.signed_sum + 1e-12);
    EXPECT_EQ(fit.real.unbalanced_columns, 0u);
    EXPECT_NEAR(fit.sphere.radius, t.sphere_r, 1e-4);
    const auto points = volume::uniqueVertices(mesh);
    for (const Capsule& c : {fit.ssl, fit.ssl_free}) EXPECT_LE(volume::farthestFromSegment(points, c), c.radius);
    EXPECT_LE(volumeOf(fit.ssl_free), volumeOf(fit.ssl) * (1 + 1e-12));
    // The on-axis SSL's segment lies on the bone line (x = y = 0 except E2's slanted bone).
    const Eigen::Vector3d d = bone_end.at(std::string(link.bone)).normalized();
    EXPECT_LT((fit.ssl.a - fit.ssl.a.dot(d) * d).norm(), 1e-12);
    EXPECT_LT((fit.ssl.b - fit.ssl.b.dot(d) * d).norm(), 1e-12);
    for (const auto& v : points) {
      EXPECT_LE((v - fit.sphere.center).norm(), fit.sphere.radius);
      bool covered = false;
      for (const Sphere& s : fit.coverings.at(0).spheres) covered = covered || (v - s.center).norm() <= s.radius * (1 + 1e-12);
      EXPECT_TRUE(covered);
    }
    // Each representation holds the mesh, so none is smaller than the real volume.
    EXPECT_GT(volumeOf(fit.ssl), fit.real.volume);
    EXPECT_GT(fit.coverings.at(0).volume.upper, fit.real.volume);
  }
}

// The bones of models/robots/pa10.yaml are fitted to these meshes (`hriprox fit`): each
// holds every vertex of its link (W2 also the fingers at both ends and the middle of their
// travel), is within 1 % of the smallest capsule a dense search of 2000 directions finds (in
// practice below it: the search polishes only the axis point), and is smaller than the link's
// enclosing sphere (the bone-bound S1 was not: 16 415 against 15 733 cm³).
TEST(Pa10Meshes, ShippedBonesAreFittedCapsulesHoldingEveryVertex) {
  HRIPROX_DATA_OR_SKIP(derived, "pa10-derived");
  const Skeleton robot = io::readModelYaml(std::string(HRIPROX_SOURCE_DIR) + "/models/robots/pa10.yaml");
  const std::string dir = derived + "/choreonoid_stl/";
  double total = 0;
  for (const auto& link : volume::kPa10Links) {
    SCOPED_TRACE(std::string(link.table_name));
    const int k = robot.findBone(link.bone);
    ASSERT_GE(k, 0);
    const Bone& b = robot.bones()[static_cast<std::size_t>(k)];
    const Capsule c{b.start, b.end, b.surface_radius};
    std::vector<Eigen::Vector3d> points = volume::uniqueVertices(io::readMesh(dir + std::string(link.mesh)));
    const std::size_t own = points.size();
    for (const auto& part : volume::kPa10MovingParts) {
      if (part.bone != link.bone) continue;
      const Eigen::Vector3d axis(part.axis[0], part.axis[1], part.axis[2]);
      for (const Eigen::Vector3d& v : volume::uniqueVertices(io::readMesh(dir + std::string(part.mesh))))
        for (const double q : {part.lower, 0.0, part.upper}) points.push_back(v + q * axis);
    }
    EXPECT_LE(volume::farthestFromSegment(points, c), c.radius);
    const std::vector<Sphere> balls = volume::asBalls(points);
    const Capsule dense = volume::denseDirectionSearch(balls, 2000, 8);
    const double sphere = volumeOf(volume::minimalEnclosingSphere(points));
    std::printf("%-4s %zu+%zu vertices: fitted %8.1f cm^3, dense search %8.1f cm^3 (%+.2f %%), enclosing sphere %8.1f cm^3\n",
                std::string(link.table_name).c_str(), own, points.size() - own, volumeOf(c) * 1e6, volumeOf(dense) * 1e6,
                100.0 * (volumeOf(c) / volumeOf(dense) - 1.0), sphere * 1e6);
    EXPECT_LE(volumeOf(c), 1.01 * volumeOf(dense));
    EXPECT_LT(volumeOf(c), sphere);
    if (link.paper) total += volumeOf(c);
  }
  // Base…W1 as shipped (rounded ends, radius rounded up): the figure the README states.
  std::printf("Base..W1: fitted %.0f cm^3\n", total * 1e6);
  EXPECT_NEAR(total * 1e6, 59941, 1);
}

// The README explains the links one capsule fits badly by their meshes' extents (link frame,
// metres, to the digits it prints): J6 (W1) runs from 0.145 m behind its joint to 0.085 m
// before it, 0.09 m wide; J1 (S1) is 0.275 x 0.234 m across and 0.177 m high; J5 (E2) fills a
// third of its 0.16 x 0.12 x 0.28 m box; J2 (S2) is 0.34 m long and 0.15 m wide.
TEST(Pa10Meshes, ExtentsTheReadmeQuotes) {
  HRIPROX_DATA_OR_SKIP(derived, "pa10-derived");
  const auto box = [&](const char* file) {
    const auto mesh = io::readMesh(derived + "/choreonoid_stl/" + file);
    Eigen::AlignedBox3d b;
    for (const Eigen::Vector3d& v : mesh.vertices) b.extend(v);
    return b;
  };
  const Eigen::AlignedBox3d j6 = box("J6.stl");
  EXPECT_NEAR(j6.min().z(), -0.145, 5e-4);
  EXPECT_NEAR(j6.max().z(), 0.085, 5e-4);
  EXPECT_NEAR(j6.sizes().x(), 0.09, 5e-3);
  const Eigen::AlignedBox3d j1 = box("J1.stl");
  EXPECT_NEAR(j1.sizes().x(), 0.275, 5e-4);
  EXPECT_NEAR(j1.sizes().y(), 0.234, 5e-4);
  EXPECT_NEAR(j1.sizes().z(), 0.177, 1e-3);  // 0.1775
  const Eigen::AlignedBox3d j5 = box("J5.stl");
  EXPECT_NEAR(j5.sizes().x(), 0.16, 5e-3);
  EXPECT_NEAR(j5.sizes().y(), 0.12, 5e-3);
  EXPECT_NEAR(j5.sizes().z(), 0.28, 5e-3);
  // Its solid: the union volume the table holds (the mesh's shells overlap).
  EXPECT_NEAR(readTable(derived + "/..").at("J5").union_cm3 * 1e-6 / j5.volume(), 1.0 / 3.0, 0.02);
  const Eigen::AlignedBox3d j2 = box("J2.stl");
  EXPECT_NEAR(j2.sizes().z(), 0.34, 5e-3);
  EXPECT_NEAR(j2.sizes().x(), 0.15, 5e-3);
}

TEST(Pa10Meshes, UnreadableFileIsAnInputError) {
  HRIPROX_DATA_OR_SKIP(derived, "pa10-derived");
  const std::string data = derived + "/..";
  EXPECT_THROW(io::readMesh(data + "/pa10-derived/choreonoid_stl/NO_SUCH.stl"), InputError);
  EXPECT_THROW(io::readMesh(data + "/pa10-derived/pa10_link_volumes.csv"), InputError);
}

}  // namespace
}  // namespace hriprox
