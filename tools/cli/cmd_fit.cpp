// `hriprox fit`: the minimum-volume capsule of each link's geometry, its axis free in the link
// frame (volumes::fitMinimumCapsule), written as a model file whose bones carry their fit in
// comments, and optionally as JSON. SOURCE is a URDF (each link's collision geometry) or a
// model file with --meshes DIR (one mesh per bone, as for the PA-10).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "command.hpp"
#include "hriprox/bullet/convex_hull.hpp"
#include "hriprox/error.hpp"
#include "hriprox/io/mesh.hpp"
#include "hriprox/io/model_file.hpp"
#include "hriprox/io/model_yaml.hpp"
#include "hriprox/io/urdf.hpp"
#include "hriprox/volume/capsule_fit.hpp"
#include "hriprox/volume/pa10_links.hpp"

namespace hriprox::cli {
namespace {

namespace fs = std::filesystem;

struct FitArgs {
  std::string source;
  std::vector<std::string> packages;
  std::string meshes;
  std::string out;
  std::string json;
  int directions = volumes::CapsuleFitOptions{}.directions;
  double round = 1e-5;
};

// One link's fit, whatever the source.
struct Fitted {
  std::string link;
  std::vector<std::string> geometry;
  std::vector<Eigen::Vector3d> points;  // the hull's vertices (or balls' centres for spheres)
  std::vector<Sphere> balls;
  std::optional<double> geometry_m3;
  double hull_m3 = 0;
  Capsule capsule;
};

// Segment ends rounded to `step` (m), then the radius recomputed from the balls and rounded up:
// a readable model file whose capsules still hold every ball.
Capsule rounded(const Capsule& c, std::span<const Sphere> balls, double step) {
  if (!(step > 0)) return c;
  const auto snap = [step](const Eigen::Vector3d& v) { return Eigen::Vector3d((v / step).array().round() * step); };
  Capsule r{snap(c.a), snap(c.b), 0.0};
  r.radius = std::ceil(volumes::farthestFromSegment(balls, r) / step) * step;
  while (volumes::farthestFromSegment(balls, r) > r.radius) r.radius += step;  // the ceil's own rounding
  return r;
}

std::vector<std::pair<std::string, std::string>> parsePackages(const std::vector<std::string>& packages) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& p : packages) {
    const std::size_t eq = p.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == p.size())
      throw InputError("", 0, "--package", "NAME=DIR, got '" + p + "'");
    out.emplace_back(p.substr(0, eq), p.substr(eq + 1));
  }
  return out;
}

std::vector<Eigen::Vector3d> centres(std::span<const Sphere> balls) {
  std::vector<Eigen::Vector3d> c;
  for (const Sphere& b : balls) c.push_back(b.center);
  return c;
}

// --- URDF ---------------------------------------------------------------------------------

Skeleton fitUrdf(const FitArgs& args, std::vector<Fitted>& out) {
  io::UrdfOptions o;
  o.packages = parsePackages(args.packages);
  o.package_hint = "--package NAME=DIR";
  o.fit.directions = args.directions;
  o.warn = [](const std::string& m) { std::cerr << "hriprox fit: " << m << '\n'; };
  io::UrdfRobot robot = io::readUrdfRobot(args.source, o);
  std::vector<Bone> bones = robot.skeleton.bones();
  for (std::size_t k = 0; k < robot.links.size(); ++k) {
    io::LinkFit& l = robot.links[k];
    Fitted f;
    f.link = l.link;
    f.geometry = l.geometry;
    f.balls = l.balls;
    f.geometry_m3 = l.geometry_volume;
    const std::vector<Eigen::Vector3d> c = centres(l.balls);
    f.hull_m3 = convexHull(c).volume;
    f.capsule = rounded(l.capsule, f.balls, args.round);
    bones[k].start = f.capsule.a;
    bones[k].end = f.capsule.b;
    bones[k].surface_radius = f.capsule.radius;
    out.push_back(std::move(f));
  }
  Skeleton s;
  s.name = robot.skeleton.name;
  for (const Node& n : robot.skeleton.nodes()) s.addNode(n);
  s.coordinates() = robot.skeleton.coordinates();
  for (const Bone& b : bones) s.addBone(b);
  return s;
}

// --- Model file with a mesh directory -------------------------------------------------------

// The mesh of a bone in DIR: a file named after the bone (any extension assimp reads), else
// the Choreonoid PA-10 part of that bone (volumes::kPa10Links).
std::string meshOfBone(const std::string& dir, const std::string& bone) {
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().stem() == bone) return e.path().string();
  for (const volumes::Pa10Link& l : volumes::kPa10Links)
    if (l.bone == bone && fs::exists(fs::path(dir) / l.mesh)) return (fs::path(dir) / l.mesh).string();
  return {};
}

Skeleton fitModel(const FitArgs& args, std::vector<Fitted>& out) {
  if (!fs::is_directory(args.meshes)) throw InputError(args.meshes, 0, "--meshes", "a directory holding one mesh per bone");
  io::LoadOptions lo;
  lo.quiet = true;
  const Skeleton model = io::loadSkeleton(args.source, lo);
  Skeleton s;
  s.name = model.name;
  for (const Node& n : model.nodes()) s.addNode(n);
  s.coordinates() = model.coordinates();
  for (const Bone& bone : model.bones()) {
    const std::string mesh = meshOfBone(args.meshes, bone.name);
    if (mesh.empty()) {
      std::cerr << "hriprox fit: bone '" << bone.name << "': no mesh named after it in " << args.meshes << ": no bone\n";
      continue;
    }
    Fitted f;
    f.link = bone.name;
    const volumes::TriangleMesh m = io::readMesh(mesh);
    f.geometry.push_back(mesh);
    std::vector<Eigen::Vector3d> points = volumes::uniqueVertices(m);
    if (volumes::badEdgeCount(m) == 0) f.geometry_m3 = std::fabs(volumes::signedVolume(m));
    // Parts that move on the link (the PA-10's fingers): their meshes at both ends of their
    // travel; the convex hull of the two holds every position in between.
    for (const volumes::Pa10MovingPart& part : volumes::kPa10MovingParts) {
      if (part.bone != bone.name || !fs::exists(fs::path(args.meshes) / part.mesh)) continue;
      const std::string path = (fs::path(args.meshes) / part.mesh).string();
      const Eigen::Vector3d axis(part.axis[0], part.axis[1], part.axis[2]);
      for (const Eigen::Vector3d& v : volumes::uniqueVertices(io::readMesh(path)))
        for (const double q : {part.lower, part.upper}) points.push_back(v + q * axis);
      std::ostringstream g;
      g << path << " moving " << part.lower << " … " << part.upper << " m along (" << axis.x() << ", " << axis.y() << ", "
        << axis.z() << ")";
      f.geometry.push_back(g.str());
      f.geometry_m3.reset();  // several parts: their union's volume is not known here
    }
    const ConvexHull hull = convexHull(points);
    f.hull_m3 = hull.volume;
    f.balls = volumes::asBalls(points);
    volumes::CapsuleFitOptions fit;
    fit.directions = args.directions;
    const std::vector<Sphere> hull_balls = volumes::asBalls(hull.vertices);
    f.capsule = rounded(volumes::fitMinimumCapsule(std::span<const Sphere>(hull_balls), fit), f.balls, args.round);
    Bone b = bone;
    b.start = f.capsule.a;
    b.end = f.capsule.b;
    b.child = -1;
    b.surface_radius = f.capsule.radius;
    s.addBone(b);
    out.push_back(std::move(f));
  }
  return s;
}

std::string comment(const Fitted& f) {
  std::ostringstream c;
  c.setf(std::ios::fixed);
  c.precision(1);
  const double cap = volume(f.capsule) * 1e6;
  c << "fitted to";
  for (const std::string& g : f.geometry) c << (&g == &f.geometry.front() ? " " : "; ") << fs::path(g.substr(0, g.find(' '))).filename().string() << (g.find(' ') != std::string::npos ? g.substr(g.find(' ')) : "");
  c << "\ncapsule " << cap << " cm3, convex hull " << f.hull_m3 * 1e6 << " cm3";
  if (f.geometry_m3) c << ", geometry " << *f.geometry_m3 * 1e6 << " cm3: waste " << cap - *f.geometry_m3 * 1e6 << " cm3";
  else c << ": waste against the hull " << cap - f.hull_m3 * 1e6 << " cm3";
  return c.str();
}

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

void runFit(const FitArgs& args) {
  if (args.directions < 1) throw InputError("", 0, "--directions", "at least 1 direction");
  if (!(args.round >= 0 && args.round <= 0.01)) throw InputError("", 0, "--round", "a step in [0, 0.01] m");
  std::vector<Fitted> fitted;
  Skeleton s;
  const io::SourceKind kind = io::sourceKind(args.source);
  if (kind == io::SourceKind::Urdf) {
    if (!args.meshes.empty()) throw InputError("", 0, "--meshes", "no --meshes with a URDF (its links name their meshes)");
    s = fitUrdf(args, fitted);
  } else if (kind == io::SourceKind::Model) {
    if (args.meshes.empty()) throw InputError(args.source, 0, "--meshes", "a mesh directory for a model file (--meshes DIR)");
    s = fitModel(args, fitted);
  } else {
    throw InputError(args.source, 0, "SOURCE", "a URDF or a model file with --meshes (a BVH has no geometry)");
  }

  io::ModelComments comments;
  std::ostringstream header;
  header << "Bones fitted by `hriprox fit " << fs::path(args.source).filename().string()
         << (args.meshes.empty() ? "" : " --meshes DIR") << "`: the minimum-volume capsule of each link's geometry\n"
         << "with its axis free in the link frame (segment ends rounded to " << args.round << " m, radius rounded up).";
  comments.header = header.str();
  for (const Fitted& f : fitted) comments.bones[f.link] = comment(f);
  const std::string yaml = io::writeModelYaml(s, comments);
  if (args.out.empty()) {
    std::cout << yaml;
  } else {
    std::ofstream o(args.out);
    if (!(o << yaml)) throw InputError(args.out, 0, "--out", "a writable file");
  }
  if (!args.json.empty()) {
    nlohmann::json j;
    j["links"] = nlohmann::json::array();
    for (const Fitted& f : fitted)
      j["links"].push_back({{"link", f.link},
                            {"geometry", f.geometry},
                            {"capsule", {{"a", vec(f.capsule.a)}, {"b", vec(f.capsule.b)}, {"r", f.capsule.radius}}},
                            {"capsule_m3", volume(f.capsule)},
                            {"geometry_m3", f.geometry_m3 ? nlohmann::json(*f.geometry_m3) : nlohmann::json(nullptr)},
                            {"hull_m3", f.hull_m3}});
    std::ofstream o(args.json);
    if (!(o << j.dump(2) << '\n')) throw InputError(args.json, 0, "--json", "a writable file");
  }
}

const bool registered = registerCommand(
    "fit", "Fit a minimum-volume capsule to each link's geometry and write a model file", [](CLI::App& sub) {
      auto args = std::make_shared<FitArgs>();
      sub.footer(
          "SOURCE: a URDF (each link's collision geometry, its visual geometry when it has none)\n"
          "or a model file with --meshes DIR (the mesh of each bone: a file named after the bone,\n"
          "or the PA-10's Choreonoid part: base BASE.stl, S1 J1.stl, ..., W2 J7.stl with the\n"
          "fingers HAND_L/HAND_R.stl at both ends of their travel). Each bone becomes the\n"
          "minimum-volume capsule of its link's geometry, axis free in the link frame; its comment\n"
          "says what it holds, its volume and its waste. Links without geometry get no bone and\n"
          "are listed on standard error. A mesh that cannot be found or read is an error (exit 2).\n"
          "--json FILE: {\"links\": [{\"link\", \"geometry\", \"capsule\": {\"a\", \"b\", \"r\"},\n"
          "\"capsule_m3\", \"geometry_m3\" (null when unknown), \"hull_m3\"}]}, link frame, m, m^3.");
      sub.add_option("source", args->source, "URDF or model file")->required();
      sub.add_option("--package", args->packages, "URDF package:// location NAME=DIR (repeatable)");
      sub.add_option("--meshes", args->meshes, "Mesh directory for a model file SOURCE");
      sub.add_option("--out", args->out, "Write the model file here (default: standard output)");
      sub.add_option("--json", args->json, "Also write the fits as JSON");
      sub.add_option("--directions", args->directions, "Directions of the global search")->capture_default_str();
      sub.add_option("--round", args->round, "Round segment ends to this step (m; 0: no rounding)")->capture_default_str();
      sub.callback([args] { runFit(*args); });
    });

}  // namespace
}  // namespace hriprox::cli
