// `hriprox cases`: exact reference cases as CSV — capsule pairs of the degenerate classes at
// chosen scales with their exact signed distance (GMP, rounded once to double), for testing
// distance code in any language; `hriprox distance --check FILE` measures a backend on them.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "hriprox/error.hpp"
#include "hriprox/testing/reference_cases.hpp"

namespace hriprox::cli {
namespace {

struct CasesArgs {
  std::vector<std::string> classes;
  std::vector<double> scales;
  int count = 100;
  std::uint64_t seed = 1;
  double max_offset = 1e3;
  std::string out;
};

void runCases(const CasesArgs& args) {
  testing::ReferenceCaseOptions options;
  for (const std::string& name : args.classes) {
    const auto c = testing::parseCaseClass(name);
    if (!c) {
      std::string known;
      for (testing::CaseClass k : testing::allCaseClasses())
        known += (known.empty() ? "" : ", ") + std::string(testing::caseClassName(k));
      throw InputError("", 0, "--classes", "one of " + known + "; got '" + name + "'");
    }
    options.classes.push_back(*c);
  }
  if (!args.scales.empty()) options.scales = args.scales;
  options.count = args.count;
  options.seed = args.seed;
  options.max_offset = args.max_offset;
  const std::vector<testing::ReferenceCase> cases = testing::referenceCases(options);

  std::ofstream file;
  std::ostream* out = &std::cout;
  if (args.out != "-") {
    file.open(args.out);
    if (!file) throw InputError(args.out, 0, "--out", "a file that can be written");
    out = &file;
  }
  *out << "class,scale,ax,ay,az,bx,by,bz,ra,cx,cy,cz,dx,dy,dz,rb,distance\n";
  char buf[32];
  const auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.17g", v);  // round-trips every double
    *out << ',' << buf;
  };
  for (const testing::ReferenceCase& c : cases) {
    *out << testing::caseClassName(c.kind);
    put(c.scale);
    for (const Capsule* k : {&c.a, &c.b}) {
      for (const Eigen::Vector3d* p : {&k->a, &k->b})
        for (int i = 0; i < 3; ++i) put((*p)[i]);
      put(k->radius);
    }
    put(c.distance);
    *out << '\n';
  }
  out->flush();
  if (!*out) throw InputError(args.out, 0, "--out", "a file that can be written (write failed)");
  if (args.out != "-") std::cerr << "hriprox cases: " << cases.size() << " cases written to " << args.out << "\n";
}

const bool registered = registerCommand(
    "cases", "Exact reference cases: degenerate capsule pairs with their exact signed distance, as CSV",
    [](CLI::App& sub) {
      auto args = std::make_shared<CasesArgs>();
      std::string classes;
      for (testing::CaseClass k : testing::allCaseClasses())
        classes += (classes.empty() ? "" : ", ") + std::string(testing::caseClassName(k));
      sub.footer(
          "Each row: class,scale,ax,ay,az,bx,by,bz,ra,cx,cy,cz,dx,dy,dz,rb,distance (metres, 17\n"
          "significant digits): capsule a-b with radius ra, capsule c-d with radius rb, and their\n"
          "signed distance (negative when they overlap) computed exactly in rational arithmetic\n"
          "(GMP) from the double inputs and rounded once to double. Classes: " + classes + ".\n"
          "Cores are 0.1-1 x scale long, within +-scale of the origin; two thirds of the pairs are\n"
          "then moved by up to --max-offset metres. Per class and scale, the cases depend only on\n"
          "--seed and --count. Check a backend on the file with `hriprox distance --check FILE`.");
      sub.add_option("--classes", args->classes, "Classes to write (default: all)")->delimiter(',');
      sub.add_option("--scales", args->scales, "Scales in metres (default: 1e-6,1e-3,1,1e3)")
          ->delimiter(',')
          ->check(CLI::PositiveNumber);
      sub.add_option("--count", args->count, "Cases per class and scale")->capture_default_str()->check(
          CLI::NonNegativeNumber);
      sub.add_option("--seed", args->seed, "Random seed")->capture_default_str();
      sub.add_option("--max-offset", args->max_offset, "Largest offset from the origin, metres (0: none)")
          ->capture_default_str()
          ->check(CLI::NonNegativeNumber);
      sub.add_option("--out", args->out, "Output CSV file ('-': standard output)")->required();
      sub.callback([args] { runCases(*args); });
    });

}  // namespace
}  // namespace hriprox::cli
