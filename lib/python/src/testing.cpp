// hriprox.testing: the exact reference cases of hriprox::testing (the rows `hriprox cases`
// writes) as arrays laid out for hriprox.distance.
#include <string>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"
#include "hriprox/error.hpp"
#include "hriprox/testing/reference_cases.hpp"

namespace hriprox::python {
namespace {

std::vector<std::string> classNames() {
  std::vector<std::string> names;
  for (testing::CaseClass c : testing::allCaseClasses()) names.emplace_back(testing::caseClassName(c));
  return names;
}

py::dict cases(const std::vector<std::string>& classes, const std::vector<double>& scales, int count,
               std::uint64_t seed, double max_offset) {
  testing::ReferenceCaseOptions options;
  for (const std::string& name : classes) {
    const auto c = testing::parseCaseClass(name);
    if (!c) {
      std::string known;
      for (const std::string& k : classNames()) known += (known.empty() ? "" : ", ") + k;
      throw InputError("", 0, "classes", "one of " + known + "; got '" + name + "'");
    }
    options.classes.push_back(*c);
  }
  options.scales = scales;
  options.count = count;
  options.seed = seed;
  options.max_offset = max_offset;
  std::vector<testing::ReferenceCase> rows;
  {
    py::gil_scoped_release release;  // the exact (GMP) distances are the long part
    rows = testing::referenceCases(options);
  }

  const std::size_t n = rows.size();
  const auto sn = static_cast<py::ssize_t>(n);
  auto scale = newArray<double>({sn}), ra = newArray<double>({sn}), rb = newArray<double>({sn});
  auto distance = newArray<double>({sn});
  auto a = newArray<double>({sn, 3}), b = newArray<double>({sn, 3});
  auto c = newArray<double>({sn, 3}), d = newArray<double>({sn, 3});
  py::list kind;
  for (std::size_t i = 0; i < n; ++i) {
    const testing::ReferenceCase& r = rows[i];
    kind.append(std::string(testing::caseClassName(r.kind)));
    scale.mutable_data()[i] = r.scale;
    ra.mutable_data()[i] = r.a.radius;
    rb.mutable_data()[i] = r.b.radius;
    distance.mutable_data()[i] = r.distance;
    for (int k = 0; k < 3; ++k) {
      a.mutable_data()[3 * i + k] = r.a.a[k];
      b.mutable_data()[3 * i + k] = r.a.b[k];
      c.mutable_data()[3 * i + k] = r.b.a[k];
      d.mutable_data()[3 * i + k] = r.b.b[k];
    }
  }
  py::dict out;
  out["class"] = py::module_::import("numpy").attr("array")(kind, "str");
  out["scale"] = scale;
  out["a"] = a;
  out["b"] = b;
  out["ra"] = ra;
  out["c"] = c;
  out["d"] = d;
  out["rb"] = rb;
  out["distance"] = distance;
  return out;
}

}  // namespace

void bindTesting(py::module_& m) {
  py::module_ t = m.def_submodule("_testing", "hriprox::testing (re-exported by hriprox.testing)");
  t.def("case_classes", &classNames,
        "The classes of the exact reference cases, in the order cases() lists them: generic, "
        "parallel, nearly_parallel, colinear, crossing, shared_end, zero_length, touching.");
  t.def("cases", &cases, py::arg("classes") = std::vector<std::string>{},
        py::arg("scales") = std::vector<double>{1e-6, 1e-3, 1.0, 1e3}, py::arg("count") = 100,
        py::arg("seed") = 1, py::arg("max_offset") = 1e3,
        "Exact reference cases (hriprox::testing::referenceCases, the rows of `hriprox cases`): "
        "count capsule pairs per class and scale, classes outermost, with their exact signed "
        "distance computed in rational arithmetic (GMP) from the double inputs and rounded once. "
        "classes: names from case_classes() (empty: all); scales: metres, each > 0 (cores 0.1-1 x "
        "scale long); two thirds of the pairs are moved by up to max_offset metres from the "
        "origin (the class's pair rounded to doubles there: the exact distance is that of the "
        "rounded inputs). The same seed gives the same rows for each class and scale, whatever else is "
        "asked. Returns a dict of arrays, N rows: 'class' (N,) str, 'scale' (N,), 'a', 'b' (N, 3) "
        "and 'ra' (N,) the first capsule, 'c', 'd', 'rb' the second (the arguments of "
        "hriprox.distance), 'distance' (N,) m, negative when they overlap. Bad arguments raise "
        "hriprox.InputError naming the field.");
}

}  // namespace hriprox::python
