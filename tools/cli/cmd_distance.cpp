// `hriprox distance`: signed distance and witness points of capsule pairs given as CSV rows
// (ax,ay,az,bx,by,bz,ra,cx,cy,cz,dx,dy,dz,rb), computed by the chosen backend; with --check, the
// backend's worst error on a file of exact reference cases (`hriprox cases`) per class and scale.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "command.hpp"
#include "hriprox/backends.hpp"
#include "hriprox/error.hpp"
#include "hriprox/io/capsule_pairs.hpp"
#include "hriprox/io/csv.hpp"
#include "hriprox/testing/reference_cases.hpp"

namespace hriprox::cli {
namespace {

struct DistanceArgs {
  std::string backend = "analytic";
  std::string file;  // empty or "-": standard input
  std::string check;  // a reference-case file: report errors instead of distances
};

// One class and scale of a reference-case file.
struct CheckGroup {
  std::string kind;
  double scale = 0.0;
  std::size_t cases = 0;
  double worst = 0.0;  // |d − exact| / scene scale
  long worst_line = 0;
  std::size_t outside = 0;  // cases outside the backend's accuracy contract
};

std::string format(double v, const char* f) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

void runCheck(const DistanceArgs& args) {
  static constexpr std::array<const char*, 17> kColumns = {
      "class", "scale", "ax", "ay", "az", "bx", "by", "bz", "ra", "cx", "cy", "cz", "dx", "dy", "dz", "rb", "distance"};
  std::ifstream in(args.check);
  if (!in) throw InputError(args.check, 0, "", "cannot open the file for reading");
  io::CsvReader csv(in, args.check);
  std::unique_ptr<ProximityBackend> backend = makeBackend(args.backend);
  const Accuracy contract = backend->accuracy();
  const std::array<std::string, 1> first{"a"}, second{"b"};
  const ActorId a = backend->addActor("first", first);
  const ActorId b = backend->addActor("second", second);
  DistanceResult result;
  std::vector<CheckGroup> groups;
  bool header_checked = false;
  while (csv.next()) {
    if (!header_checked) {
      const std::vector<std::string>& h = csv.header();
      if (h.size() != kColumns.size())
        throw InputError(args.check, 1, "header",
                         "the header of `hriprox cases` (class,scale,ax,...,rb,distance), 17 columns");
      for (std::size_t i = 0; i < kColumns.size(); ++i)
        if (h[i] != kColumns[i])
          throw InputError(args.check, 1, "header", "column " + std::to_string(i + 1) + " named '" + kColumns[i] +
                                                        "', got '" + h[i] + "'");
      header_checked = true;
    }
    csv.expectFields(kColumns.size());
    const std::string kind(csv.fields()[0]);
    if (kind.empty()) throw InputError(args.check, csv.line(), "class", "a class name, got an empty field");
    double v[17];
    for (std::size_t i = 1; i < kColumns.size(); ++i) {
      v[i] = csv.number(i, kColumns[i]);
      if (std::abs(v[i]) > kMaxCoordinate)
        throw InputError(args.check, csv.line(), kColumns[i],
                         "expected a magnitude of at most 1e50 m, got " + std::string(csv.fields()[i]));
    }
    if (!(v[1] > 0.0))
      throw InputError(args.check, csv.line(), "scale", "expected a scale > 0, got " + std::string(csv.fields()[1]));
    for (int r : {8, 15})
      if (v[r] < 0.0)
        throw InputError(args.check, csv.line(), kColumns[r],
                         "expected a radius >= 0, got " + std::string(csv.fields()[r]));
    const Capsule ca{{v[2], v[3], v[4]}, {v[5], v[6], v[7]}, v[8]};
    const Capsule cb{{v[9], v[10], v[11]}, {v[12], v[13], v[14]}, v[15]};
    const double exact = v[16];
    backend->updateActor(a, std::span(&ca, 1));
    backend->updateActor(b, std::span(&cb, 1));
    backend->distance(a, b, {}, result);
    if (!result.found) throw std::runtime_error("backend returned no distance at line " + std::to_string(csv.line()));
    const double d = result.minimum.distance;
    const double scale = testing::sceneScale(ca, cb);
    // The file's distance is the exact one rounded once: half an ulp of it.
    const double tol = contract.tolerance(scale) + 0.5 * std::abs(exact) * 2.2204460492503131e-16;
    const double slack = backend->linkSlack(a, 0) + backend->linkSlack(b, 0);
    const bool inside = contract.isExact() ? std::abs(d - exact) <= tol
                                           : d <= std::max(exact, 0.0) + tol && d >= exact - slack - tol;
    auto g = std::find_if(groups.begin(), groups.end(),
                          [&](const CheckGroup& x) { return x.kind == kind && x.scale == v[1]; });
    if (g == groups.end()) {
      groups.push_back({kind, v[1]});
      g = groups.end() - 1;
    }
    ++g->cases;
    const double err = std::isfinite(d) ? std::abs(d - exact) / scale : INFINITY;
    if (err > g->worst || g->worst_line == 0) {
      g->worst = err;
      g->worst_line = csv.line();
    }
    g->outside += !inside;
  }
  std::size_t outside = 0, cases = 0;
  std::cout << "backend " << backend->name() << ": "
            << (contract.isExact() ? "exact" : "conservative (plus each link's slack)") << " within "
            << format(contract.relative, "%g") << " x scene scale + " << format(contract.absolute, "%g") << " m\n"
            << "errors |d - exact| in units of the scene scale (largest |coordinate|, radius or core length)\n\n"
            << "class            scale     cases  worst      line  outside contract\n";
  for (const CheckGroup& g : groups) {
    std::printf("%-16s %-9s %5zu  %-9s %5ld  %zu\n", g.kind.c_str(), format(g.scale, "%g").c_str(), g.cases,
                format(g.worst, "%.2e").c_str(), g.worst_line, g.outside);
    outside += g.outside;
    cases += g.cases;
  }
  std::fflush(stdout);
  std::cout << "\n" << cases << " cases, " << outside << " outside the contract\n";
  std::cout.flush();
  if (outside > 0)
    throw std::runtime_error(std::to_string(outside) + " of " + std::to_string(cases) + " cases of " + args.check +
                             " are outside backend " + args.backend + "'s accuracy contract");
}

void runDistance(const DistanceArgs& args) {
  if (!args.check.empty()) {
    if (!args.file.empty()) throw InputError("", 0, "--check", "either a CSV file of pairs or --check FILE, not both");
    return runCheck(args);
  }
  std::ifstream file_stream;
  std::istream* in = &std::cin;
  std::string source = "<stdin>";
  if (!args.file.empty() && args.file != "-") {
    file_stream.open(args.file);
    if (!file_stream) throw InputError(args.file, 0, "", "cannot open the file for reading");
    in = &file_stream;
    source = args.file;
  }
  // Each row is a tiny scene: one single-link actor per capsule.
  std::unique_ptr<ProximityBackend> backend = makeBackend(args.backend);
  const std::array<std::string, 1> first{"a"};
  const std::array<std::string, 1> second{"b"};
  const ActorId a = backend->addActor("first", first);
  const ActorId b = backend->addActor("second", second);
  DistanceResult result;
  const DistanceRequest request;
  std::cout << "distance,p1x,p1y,p1z,p2x,p2y,p2z\n";
  std::cout.precision(17);
  io::readCapsulePairs(*in, source, [&](const Capsule& ca, const Capsule& cb, long line) {
    backend->updateActor(a, std::span(&ca, 1));
    backend->updateActor(b, std::span(&cb, 1));
    backend->distance(a, b, request, result);
    if (!result.found) throw std::runtime_error("backend returned no distance at line " + std::to_string(line));
    const PairDistance& p = result.minimum;
    std::cout << p.distance << ',' << p.point_a.x() << ',' << p.point_a.y() << ',' << p.point_a.z() << ','
              << p.point_b.x() << ',' << p.point_b.y() << ',' << p.point_b.z() << '\n';
  });
  std::cout.flush();
}

const bool registered = registerCommand(
    "distance", "Signed distance and witness points of capsule pairs read as CSV",
    [](CLI::App& sub) {
      auto args = std::make_shared<DistanceArgs>();
      sub.footer(
          "Input: one pair per row, 14 numbers ax,ay,az,bx,by,bz,ra,cx,cy,cz,dx,dy,dz,rb (metres):\n"
          "segment a-b with radius ra, segment c-d with radius rb; a zero-length segment is a\n"
          "sphere. A first line starting with a letter is a header and is skipped.\n"
          "Output: CSV distance,p1x,p1y,p1z,p2x,p2y,p2z (signed distance, negative when the\n"
          "capsules overlap; witness points on the first and second surfaces), 17 digits.\n"
          "With --check FILE (written by `hriprox cases`): the backend's worst error per class\n"
          "and scale, |d - exact| in units of the scene scale (largest |coordinate|, radius or\n"
          "core length of the pair), and how many cases lie outside its accuracy contract; exit\n"
          "status 1 if any does.");
      std::string names;
      for (const std::string& n : backendNames()) names += (names.empty() ? "" : ", ") + n;
      sub.add_option("--backend", args->backend, "Proximity backend: " + names)->capture_default_str();
      sub.add_option("file", args->file, "CSV file (default: standard input)");
      sub.add_option("--check", args->check, "Reference-case file of `hriprox cases`: report the backend's errors");
      sub.callback([args] { runDistance(*args); });
    });

}  // namespace
}  // namespace hriprox::cli
