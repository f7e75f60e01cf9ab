// The C++ side of the Python tests: prints what the C++ API answers, at 17 significant
// digits, for the same inputs the tests give the module, so they can compare bit for bit.
//
//   hriprox_python_reference scene BACKEND < configurations.csv
//       the PA-10 / standing-operator scene of tools/examples (pa10_human_scene.hpp): per row of
//       7 joint angles (rad): distance, robot link, other object, other link, witnesses, normal,
//       self distance, is_free at the scene's margin; then one line "motion" with checkMotion of
//       the scene's start -> goal.
//   hriprox_python_reference tracker MODEL < frames.csv
//       an ActorTracker (default options) on MODEL fed rows "time,q...": after each frame its
//       status, then per bone the dynamic capsule (a, b, radius) and link speed, and the rates.
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "../../tools/examples/pa10_human_scene.hpp"

using namespace hriprox;

namespace {

std::vector<std::vector<double>> readRows(std::istream& in) {
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

void vec(const Eigen::Vector3d& v) { std::printf(",%.17g,%.17g,%.17g", v.x(), v.y(), v.z()); }

int scene(const std::string& backend) {
  examples::Pa10HumanScene sc = examples::makePa10HumanScene(std::string(HRIPROX_SOURCE_DIR) + "/models", backend);
  for (const std::vector<double>& q : readRows(std::cin)) {
    const ClearanceResult r = sc.service.clearance(sc.robot, q);
    std::printf("%.17g,%s,%s,%s", r.distance, std::string(r.closest.name_a).c_str(), std::string(r.other).c_str(),
                std::string(r.closest.name_b).c_str());
    vec(r.closest.point_a);
    vec(r.closest.point_b);
    vec(r.closest.normal);
    std::printf(",%.17g,%d\n", r.self_distance, sc.service.isFree(sc.robot, q, sc.margin) ? 1 : 0);
  }
  const MotionCheck m = sc.service.checkMotion(sc.robot, sc.start, sc.goal, sc.margin);
  std::printf("motion,%d,%.17g,%zu\n", m.free ? 1 : 0, m.last_free_fraction, m.queries);
  return 0;
}

int tracker(const std::string& model) {
  auto skeleton = std::make_shared<const Skeleton>(io::loadSkeleton(model));
  ActorTracker t(skeleton, TrackerOptions{});
  for (const std::vector<double>& row : readRows(std::cin)) {
    const Status s = t.push(row[0], std::span(row).subspan(1), Eigen::Isometry3d::Identity());
    std::printf("%s\n", std::string(toString(s)).c_str());
    for (std::size_t k = 0; k < t.capsules().size(); ++k) {
      const Capsule& c = t.capsules()[k];
      std::printf("%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", c.a.x(), c.a.y(), c.a.z(), c.b.x(), c.b.y(),
                  c.b.z(), c.radius, t.linkSpeeds()[k]);
    }
    for (std::size_t k = 0; k < t.rates().size(); ++k) std::printf("%s%.17g", k ? "," : "", t.rates()[k]);
    std::printf("\n");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  try {
    if (mode == "scene" && argc == 3) return scene(argv[2]);
    if (mode == "tracker" && argc == 3) return tracker(argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hriprox_python_reference: %s\n", e.what());
    return 2;
  }
  std::fprintf(stderr, "usage: hriprox_python_reference scene BACKEND | tracker MODEL (input on stdin)\n");
  return 2;
}
