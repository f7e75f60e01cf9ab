// `hriprox volumes`: the paper's Table 1 on the real PA-10 meshes — real volume (union of the
// shells, and the plain sum), tightest SSL on the bone axis, minimal enclosing sphere, the
// ratio (sphere − SSL)/sphere next to the paper's numbers — and the waste (bounding − real) of
// every representation, including the sphere sets of the Bullet backends.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command.hpp"
#include "hriprox/error.hpp"
#include "volume_report.hpp"

namespace hriprox::cli {
namespace {

struct VolumesArgs {
  std::string robot;
  std::string meshes;
  std::string fitted;
  std::string json;
};

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json capsuleJson(const Capsule& c) {
  return {{"a", vec(c.a)}, {"b", vec(c.b)}, {"r", c.radius}, {"cm3", cm3(volumeOf(c))}};
}
nlohmann::json sphereJson(const Sphere& s) { return {{"c", vec(s.center)}, {"r", s.radius}}; }

std::string num(double v, int decimals = 1) {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

void runVolumes(const VolumesArgs& args) {
  RobotVolumeOptions options;
  options.robot = args.robot.empty() ? defaultBoneBoundRobotModel() : args.robot;
  options.meshes = args.meshes.empty() ? defaultMeshDir() : args.meshes;
  options.fitted = args.fitted == "none" ? "" : args.fitted.empty() ? defaultRobotModel() : args.fitted;
  const std::vector<RobotLinkReport> links = analysePa10(options);
  const bool have_sets = !links.empty() && !links[0].sphere_sets.empty();

  std::ostringstream t1, t2;
  t1 << "Table 1 on the PA-10 meshes (cm³; ratio = (sphere − SSL bone-bound)/sphere; paper = Corrales et al.).\n"
     << "SSL: the bone of the fitted model (" << (options.fitted.empty() ? std::string("none") : std::filesystem::path(options.fitted).filename().string())
     << ", the minimum-volume capsule of the link's mesh, axis free);\n"
     << "SSL bone-bound: segment on the bone axis of the robot model, ends and radius optimised;\n"
     << "SSL bone ends: segment = that bone (the paper's definition), least radius.\n\n"
     << "| link | mesh | real (union) | ± | real (sum) | paper real | SSL | SSL/real | paper SSL | paper SSL/real | SSL bone-bound | SSL bone ends | sphere | paper sphere | ratio % | paper ratio % |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  t2 << "Waste = bounding − real (cm³). SSL: tightest on the bone axis / with a free axis; sphere:\n"
     << "minimal enclosing; kN: N spheres fitted to the mesh; model SSL: the bone with the surface\n"
     << "radius of the robot model (what the backends use); bullet*: the spheres the Bullet backends\n"
     << "put on the model SSL (union volume)\n\n"
     << "| link | real | SSL (fitted) | SSL | SSL bone ends | SSL free | sphere | k2 | k3 | k4 | model SSL |"
     << (have_sets ? " bullet | bullet_1886 | bullet_2380 |" : "") << "\n|---|---|---|---|---|---|---|---|---|---|---|"
     << (have_sets ? "---|---|---|" : "") << "\n";

  nlohmann::json jlinks = nlohmann::json::array();
  struct Totals {
    double real = 0, sum = 0, ssl = 0, ssl_bone = 0, ssl_fitted = 0, ssl_free = 0, sphere = 0, model = 0;
    std::map<int, double> k;
    std::map<std::string, double> sets;
    double paper_real = 0, paper_ssl = 0, ratio_sum = 0, paper_ratio_sum = 0, paper_sphere = 0, our_real_7 = 0, our_ssl_7 = 0,
           our_sphere_7 = 0, our_fitted_7 = 0;
  } tot;
  for (const RobotLinkReport& r : links) {
    const auto& f = r.fit;
    const double real = cm3(f.real.volume), ssl = cm3(volumeOf(f.ssl)), sph = cm3(volumeOf(f.sphere));
    const double ssl_free = cm3(volumeOf(f.ssl_free)), model = cm3(volumeOf(r.model_capsule));
    const double ssl_bone = cm3(volumeOf(f.ssl_bone));
    const bool have_fitted = !options.fitted.empty();
    const double ssl_fitted = have_fitted ? cm3(volumeOf(r.fitted_capsule)) : std::nan("");
    const double ratio = 100.0 * (sph - ssl) / sph;
    const auto& p = r.link.paper;
    t1 << "| " << r.link.table_name << " | " << r.link.mesh << " | " << num(real) << " | "
       << num(cm3(f.real.error_estimate)) << " | " << num(cm3(f.real.signed_sum)) << " | "
       << (p ? num(p->real_cm3) : "–") << " | " << (have_fitted ? num(ssl_fitted) : "–") << " | "
       << (have_fitted ? num(ssl_fitted / real, 2) : "–") << " | " << (p ? num(p->ssl_cm3) : "–") << " | "
       << (p ? num(p->ssl_cm3 / p->real_cm3, 2) : "–") << " | " << num(ssl) << " | " << num(ssl_bone) << " | "
       << num(sph) << " | " << (p ? num(p->sphere_cm3) : "–") << " | " << num(ratio, 2) << " | "
       << (p ? num(p->ratio_pct, 2) : "–") << " |\n";
    t2 << "| " << r.link.table_name << " | " << num(real) << " | " << (have_fitted ? num(ssl_fitted - real) : "–") << " | "
       << num(ssl - real) << " | "
       << num(ssl_bone - real) << " | " << num(ssl_free - real) << " | " << num(sph - real);
    nlohmann::json jcov = nlohmann::json::array();
    for (const auto& c : f.coverings) {
      t2 << " | " << num(cm3(c.volume.volume) - real);
      tot.k[c.k] += cm3(c.volume.volume) - real;
      nlohmann::json js = nlohmann::json::array();
      for (const Sphere& s : c.spheres) js.push_back(sphereJson(s));
      jcov.push_back({{"k", c.k}, {"cm3", cm3(c.volume.volume)}, {"lower_cm3", cm3(c.volume.lower)},
                      {"upper_cm3", cm3(c.volume.upper)}, {"spheres", js}});
    }
    t2 << " | " << num(model - real) << " |";
    nlohmann::json jsets = nlohmann::json::object();
    for (const auto& [name, v] : r.sphere_sets) {
      t2 << " " << num(cm3(v.volume) - real) << " |";
      tot.sets[name] += cm3(v.volume) - real;
      jsets[name] = {{"cm3", cm3(v.volume)}, {"lower_cm3", cm3(v.lower)}, {"upper_cm3", cm3(v.upper)},
                     {"waste_cm3", cm3(v.volume) - real}};
    }
    t2 << "\n";
    tot.real += real;
    tot.sum += cm3(f.real.signed_sum);
    tot.ssl += ssl - real;
    tot.ssl_free += ssl_free - real;
    tot.ssl_bone += ssl_bone - real;
    if (have_fitted) tot.ssl_fitted += ssl_fitted - real;
    tot.sphere += sph - real;
    tot.model += model - real;
    if (p) {
      tot.paper_real += p->real_cm3;
      tot.paper_ssl += p->ssl_cm3 - p->real_cm3;
      tot.paper_sphere += p->sphere_cm3 - p->real_cm3;
      tot.our_real_7 += real;
      tot.ratio_sum += ratio;
      tot.paper_ratio_sum += p->ratio_pct;
      tot.our_ssl_7 += ssl - real;
      tot.our_sphere_7 += sph - real;
      if (have_fitted) tot.our_fitted_7 += ssl_fitted - real;
    }
    nlohmann::json j = {
        {"link", r.link.table_name},
        {"mesh", r.link.mesh},
        {"real_cm3", real},
        {"real_sum_cm3", cm3(f.real.signed_sum)},
        {"real_error_estimate_cm3", cm3(f.real.error_estimate)},
        {"ssl_cm3", ssl},
        {"sphere_cm3", sph},
        {"ratio_pct", ratio},
        {"ssl", {{"a", vec(f.ssl.a)}, {"b", vec(f.ssl.b)}, {"r", f.ssl.radius}}},
        {"sphere", sphereJson(f.sphere)},
        {"ssl_free", capsuleJson(f.ssl_free)},
        {"ssl_bone", capsuleJson(f.ssl_bone)},
        {"model_ssl", capsuleJson(r.model_capsule)},
        {"ssl_fitted", have_fitted ? capsuleJson(r.fitted_capsule) : nlohmann::json(nullptr)},
        {"ssl_fitted_cm3", have_fitted ? nlohmann::json(ssl_fitted) : nlohmann::json(nullptr)},
        {"coverings", jcov},
        {"sphere_sets", jsets},
        {"waste_cm3", {{"ssl", ssl - real}, {"ssl_free", ssl_free - real}, {"ssl_bone", ssl_bone - real}, {"sphere", sph - real},
                       {"model_ssl", model - real}}},
        {"paper", p ? nlohmann::json{{"real_cm3", p->real_cm3}, {"ssl_cm3", p->ssl_cm3},
                                     {"sphere_cm3", p->sphere_cm3}, {"ratio_pct", p->ratio_pct}}
                    : nlohmann::json(nullptr)},
    };
    jlinks.push_back(j);
  }
  t2 << "| total | " << num(tot.real) << " | " << (options.fitted.empty() ? "–" : num(tot.ssl_fitted)) << " | " << num(tot.ssl) << " | " << num(tot.ssl_bone) << " | "
     << num(tot.ssl_free) << " | "
     << num(tot.sphere);
  for (const auto& [k, v] : tot.k) t2 << " | " << num(v);
  t2 << " | " << num(tot.model) << " |";
  for (const auto& [name, v] : tot.sets) t2 << " " << num(v) << " |";
  t2 << "\n";
  // The paper's "on average 64 %" (its §5) is the mean of the ratio column over Base…W1.
  t2 << "\nBase…W1 (the links of Table 1): SSL waste fitted " << (options.fitted.empty() ? "–" : num(tot.our_fitted_7))
     << " cm³, bone-bound " << num(tot.our_ssl_7) << " cm³ (paper " << num(tot.paper_ssl) << "), sphere waste " << num(tot.our_sphere_7) << " cm³ (paper " << num(tot.paper_sphere)
     << "); mean ratio (sphere − SSL)/sphere " << num(tot.ratio_sum / 7.0, 2) << " % (paper "
     << num(tot.paper_ratio_sum / 7.0, 2) << " %).\n";
  std::cout << t1.str() << "\n" << t2.str();

  if (!args.json.empty()) {
    nlohmann::json totals = {{"real_cm3", tot.real},      {"real_sum_cm3", tot.sum},
                             {"waste_ssl_cm3", tot.ssl},  {"waste_ssl_free_cm3", tot.ssl_free}, {"waste_ssl_bone_cm3", tot.ssl_bone},
                             {"waste_ssl_fitted_cm3", tot.ssl_fitted}, {"waste_ssl_fitted_table1_links_cm3", tot.our_fitted_7},
                             {"waste_ssl_table1_links_cm3", tot.our_ssl_7},
                             {"waste_sphere_cm3", tot.sphere}, {"waste_model_ssl_cm3", tot.model},
                             {"paper_waste_ssl_cm3", tot.paper_ssl}, {"paper_waste_sphere_cm3", tot.paper_sphere},
                             {"mean_ratio_pct_table1_links", tot.ratio_sum / 7.0},
                             {"paper_mean_ratio_pct", tot.paper_ratio_sum / 7.0}};
    for (const auto& [k, v] : tot.k) totals["waste_k" + std::to_string(k) + "_cm3"] = v;
    for (const auto& [name, v] : tot.sets) totals["waste_" + name + "_cm3"] = v;
    const nlohmann::json doc = {{"robot", options.robot}, {"meshes", options.meshes},
                                {"units", "shapes in metres in each mesh file's frame; volumes in cm^3"},
                                {"links", jlinks}, {"totals", totals}};
    std::ofstream out(args.json);
    if (!out) throw InputError(args.json, 0, "--json", "a file that can be written");
    out << doc.dump(2) << "\n";
  }
}

const bool registered = registerCommand(
    "volumes", "Table 1 of the paper on the PA-10 meshes: real, SSL and sphere volumes and waste",
    [](CLI::App& sub) {
      auto args = std::make_shared<VolumesArgs>();
      sub.footer(
          "Real volume: union of the mesh's shells (winding number along vertical lines; '±' is\n"
          "3 standard errors over shifted grids), and the plain signed-tetrahedron sum. SSL: the\n"
          "bone of the fitted model (--fitted, default models/robots/pa10.yaml: `hriprox fit`\n"
          "on these meshes). SSL bone-bound: the least-volume capsule whose segment lies on the bone\n"
          "axis of the robot model (--robot, default pa10_bone_bound.yaml: origin to next joint) and holds every vertex (the\n"
          "ratio column uses it); SSL bone ends: the segment is the bone. Sphere: the minimal enclosing\n"
          "sphere (Welzl). With --json the fitted shapes are written in each mesh file's frame\n"
          "(metres), so that anyone can check that every vertex is inside.");
      sub.add_option("--robot", args->robot, "Robot model whose bones give the axes (default: models/robots/pa10_bone_bound.yaml)");
      sub.add_option("--fitted", args->fitted,
                     "Model with the fitted bones (default: models/robots/pa10.yaml; 'none': no fitted column)");
      sub.add_option("--meshes", args->meshes,
                     "Directory with BASE.stl, J1.stl … J7.stl (default: ../shared/data/pa10-derived/choreonoid_stl)");
      sub.add_option("--json", args->json, "Also write the numbers and shapes to this JSON file");
      sub.callback([args] { runVolumes(*args); });
    });

}  // namespace
}  // namespace hriprox::cli
