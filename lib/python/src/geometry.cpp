// Capsule and the vectorised capsule-pair distance.
#include <algorithm>
#include <array>
#include <memory>
#include <sstream>
#include <string>

#include "arrays.hpp"
#include "bindings.hpp"
#include "hriprox/analytic/batch_kernel.hpp"
#include "hriprox/analytic/capsule_set.hpp"
#include "hriprox/backends.hpp"
#include "hriprox/error.hpp"
#include "hriprox/signed_distance.hpp"
#include "hriprox/volume/capsule_fit.hpp"

namespace hriprox::python {
namespace {

py::array_t<double> vec3(const Eigen::Vector3d& v) {
  py::array_t<double> out(3);
  for (int i = 0; i < 3; ++i) out.mutable_data()[i] = v[i];
  return out;
}

// The capsules of argument rows i (a, b, ra) with their field names for error messages.
Capsule capsuleAt(const Rows& a, const Rows& b, const Doubles& r, std::size_t i) {
  return {{a.data()[3 * i], a.data()[3 * i + 1], a.data()[3 * i + 2]},
          {b.data()[3 * i], b.data()[3 * i + 1], b.data()[3 * i + 2]},
          r.data()[i]};
}

void checkCapsule(const Capsule& c, std::size_t i, const char* which) {
  if (!isValid(c))
    throw InputError("", 0, std::string(which) + "[" + std::to_string(i) + "]",
                     "finite coordinates within 1e50 m and a radius >= 0");
}

// The smallest capsule holding points (radii None) or balls (centres with radii).
Capsule fitCapsule(py::handle points_in, py::handle radii_in, int directions, int refine) {
  const Rows p = rowsOf(points_in, "points", 3, "3");
  volume::CapsuleFitOptions options;
  options.directions = directions;
  options.refine = refine;
  if (!(directions >= 1)) throw InputError("", 0, "directions", "at least one direction");
  if (!(refine >= 0)) throw InputError("", 0, "refine", "a number of lines >= 0");
  std::vector<Sphere> balls(p.rows);
  const Doubles r = radii_in.is_none() ? Doubles() : vectorOf(radii_in, "radii", p.rows, true);
  for (std::size_t i = 0; i < p.rows; ++i) {
    const auto row = p.row(i, 3);
    balls[i] = {{row[0], row[1], row[2]}, radii_in.is_none() ? 0.0 : r.data()[i]};
  }
  py::gil_scoped_release release;
  return volume::fitMinimumCapsule(std::span<const Sphere>(balls), options);
}

py::dict distance(py::handle a_in, py::handle b_in, py::handle ra_in, py::handle c_in, py::handle d_in,
                  py::handle rb_in, const std::string& backend_name, bool witnesses) {
  const Rows a = rowsOf(a_in, "a", 3, "3"), b = rowsOf(b_in, "b", 3, "3");
  const Rows c = rowsOf(c_in, "c", 3, "3"), d = rowsOf(d_in, "d", 3, "3");
  const std::size_t n = a.rows;
  const bool single = a.single && b.single && c.single && d.single;
  for (const Rows* r : {&b, &c, &d})
    if (r->rows != n)
      throw py::value_error("a, b, c, d: expected the same number of rows, got " + std::to_string(a.rows) + ", " +
                            std::to_string(b.rows) + ", " + std::to_string(c.rows) + ", " + std::to_string(d.rows));
  const Doubles ra = vectorOf(ra_in, "ra", n, true), rb = vectorOf(rb_in, "rb", n, true);
  for (std::size_t i = 0; i < n; ++i) {
    checkCapsule(capsuleAt(a, b, ra, i), i, "a, b, ra");
    checkCapsule(capsuleAt(c, d, rb, i), i, "c, d, rb");
  }

  py::dict out;
  auto dist = newArray<double>(lead(n, single));
  double* dv = dist.mutable_data();
  if (!witnesses) {
    if (backend_name != "analytic") throw py::value_error("witnesses=False: only with backend='analytic' (the SIMD kernel)");
    // The batch kernel of the analytic backend, eight pairs per block (what PairDistance times),
    // packed in chunks that stay in cache rather than all at once.
    constexpr std::size_t kChunkBlocks = 64;
    std::vector<analytic::CapsuleBlock> ba(kChunkBlocks), bb(kChunkBlocks);
    std::vector<double> values(kChunkBlocks * analytic::kLanes);
    {
      py::gil_scoped_release release;
      const analytic::Kernels& kernels = analytic::bestKernels();
      for (std::size_t first = 0; first < n; first += kChunkBlocks * analytic::kLanes) {
        const std::size_t count = std::min(n - first, kChunkBlocks * analytic::kLanes);
        const std::size_t blocks = (count + analytic::kLanes - 1) / analytic::kLanes;
        for (std::size_t k = 0; k < blocks * analytic::kLanes; ++k) {
          const auto lane = static_cast<std::uint32_t>(k % analytic::kLanes);
          if (k < count) {
            const Capsule ca = capsuleAt(a, b, ra, first + k), cb = capsuleAt(c, d, rb, first + k);
            analytic::setLane(ba[k / analytic::kLanes], lane, &ca);
            analytic::setLane(bb[k / analytic::kLanes], lane, &cb);
          } else {
            analytic::setLane(ba[k / analytic::kLanes], lane, nullptr);
            analytic::setLane(bb[k / analytic::kLanes], lane, nullptr);
          }
        }
        kernels.lanePairs(ba.data(), bb.data(), blocks, values.data());
        std::copy(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(count), dv + first);
      }
    }
    out["distance"] = dist;
    return out;
  }

  auto pa = newArray<double>(lead(n, single, {3})), pb = newArray<double>(lead(n, single, {3}));
  auto normal = newArray<double>(lead(n, single, {3}));
  auto defined = newArray<bool>(lead(n, single));
  auto s = newArray<double>(lead(n, single)), t = newArray<double>(lead(n, single));
  double *pav = pa.mutable_data(), *pbv = pb.mutable_data(), *nv = normal.mutable_data();
  double *sv = s.mutable_data(), *tv = t.mutable_data();
  bool* defv = defined.mutable_data();
  const auto store = [&](std::size_t i, double value, const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                         const Eigen::Vector3d& nrm, bool def, double si, double ti) {
    dv[i] = value;
    for (int k = 0; k < 3; ++k) {
      pav[3 * i + k] = p[k];
      pbv[3 * i + k] = q[k];
      nv[3 * i + k] = nrm[k];
    }
    defv[i] = def;
    sv[i] = si;
    tv[i] = ti;
  };
  if (backend_name == "analytic") {
    // The exact scalar routine (what the analytic backend reports for a pair).
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) {
      const SignedDistance r = signedDistance(capsuleAt(a, b, ra, i), capsuleAt(c, d, rb, i));
      store(i, r.distance, r.point_a, r.point_b, r.normal, r.normal_defined, r.s, r.t);
    }
  } else {
    // Any backend, one single-link actor per capsule (as `hriprox distance --backend`).
    std::unique_ptr<ProximityBackend> backend = makeBackend(backend_name);
    const std::array<std::string, 1> first{"a"}, second{"b"};
    const ActorId ia = backend->addActor("first", first), ib = backend->addActor("second", second);
    DistanceResult result;
    const DistanceRequest request;
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) {
      const Capsule ca = capsuleAt(a, b, ra, i), cb = capsuleAt(c, d, rb, i);
      backend->updateActor(ia, std::span(&ca, 1));
      backend->updateActor(ib, std::span(&cb, 1));
      backend->distance(ia, ib, request, result);
      const PairDistance& p = result.minimum;
      store(i, p.distance, p.point_a, p.point_b, p.normal, p.normal_defined, p.s, p.t);
    }
  }
  out["distance"] = dist;
  out["point_a"] = pa;
  out["point_b"] = pb;
  out["normal"] = normal;
  out["normal_defined"] = defined;
  out["s"] = s;
  out["t"] = t;
  return out;
}

}  // namespace

void bindGeometry(py::module_& m) {
  py::class_<Capsule>(m, "Capsule",
                      "A sphere-swept line: every point within `radius` of the segment a-b (metres, world "
                      "frame). A zero-length segment is a sphere.")
      .def(py::init([](py::handle a, py::handle b, double radius) {
             const Capsule c{point(a, "a"), point(b, "b"), radius};
             if (!isValid(c)) throw InputError("", 0, "Capsule", "finite coordinates within 1e50 m and a radius >= 0");
             return c;
           }),
           py::arg("a"), py::arg("b"), py::arg("radius"))
      .def_property_readonly("a", [](const Capsule& c) { return vec3(c.a); }, "segment start (m), shape (3,)")
      .def_property_readonly("b", [](const Capsule& c) { return vec3(c.b); }, "segment end (m), shape (3,)")
      .def_readonly("radius", &Capsule::radius, "radius (m)")
      .def_property_readonly("length", &Capsule::length, "segment length (m)")
      .def_property_readonly("volume", [](const Capsule& c) { return volumeOf(c); }, "exact volume (m^3)")
      .def("__repr__", [](const Capsule& c) {
        std::ostringstream s;
        s.precision(17);
        s << "Capsule(a=[" << c.a.x() << ", " << c.a.y() << ", " << c.a.z() << "], b=[" << c.b.x() << ", " << c.b.y()
          << ", " << c.b.z() << "], radius=" << c.radius << ")";
        return s.str();
      });

  m.def("fit_capsule", &fitCapsule, py::arg("points"), py::arg("radii") = py::none(), py::kw_only(),
        py::arg("directions") = 2000, py::arg("refine") = 6,
        R"(The smallest capsule (free axis) holding every point of `points` (N, 3), or with `radii`
(N,) or a scalar, every ball of those centres and radii (metres): what `hriprox fit` fits to
a link's geometry (hriprox/volume/capsule_fit.hpp). directions: the global stage's directions
over the half sphere; refine: the best distinct lines refined locally. Every input point or
ball lies inside the returned Capsule exactly (up to the rounding of one distance). An empty
or non-finite input or a negative radius raises InputError. Releases the GIL.)");

  m.def("distance", &distance, py::arg("a"), py::arg("b"), py::arg("ra"), py::arg("c"), py::arg("d"), py::arg("rb"),
        py::kw_only(), py::arg("backend") = "analytic", py::arg("witnesses") = true,
        R"(Signed distances of N capsule pairs: capsule i is segment a[i]-b[i] with radius ra[i]
against segment c[i]-d[i] with radius rb[i] (metres).

a, b, c, d: shape (N, 3), or (3,) for one pair; ra, rb: shape (N,) or scalars. Float64
C-contiguous inputs are read in place.

Returns a dict of new arrays: distance (N,) (> 0 apart, < 0 overlapping), point_a, point_b
(N, 3) witnesses on the two surfaces, normal (N, 3) unit from a to b, normal_defined (N,)
(False where the cores meet), s, t (N,) segment parameters. backend='analytic' runs the exact
scalar routine (bit for bit what the analytic backend and `hriprox distance` report); another
backend name runs that backend pair by pair, as `hriprox distance --backend`.
witnesses=False returns only 'distance', from the SIMD batch kernel (analytic only; equal to
the exact routine to about 1e-15 of the coordinates' scale).

Invalid capsules (NaN, infinite, negative radius) raise InputError naming the row. Releases
the GIL; thread-safe.)");
}

}  // namespace hriprox::python
