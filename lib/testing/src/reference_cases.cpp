#include "hriprox/testing/reference_cases.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "hriprox/error.hpp"
#include "hriprox/testing/degenerate_scenes.hpp"
#include "hriprox/testing/exact_reference.hpp"
#include "hriprox/testing/random_scenes.hpp"

namespace hriprox::testing {
namespace {

constexpr std::array<CaseClass, 8> kClasses = {CaseClass::Generic,  CaseClass::Parallel,  CaseClass::NearlyParallel,
                                               CaseClass::Colinear, CaseClass::Crossing,  CaseClass::SharedEnd,
                                               CaseClass::ZeroLength, CaseClass::Touching};
constexpr std::array<std::string_view, 8> kNames = {"generic",  "parallel",   "nearly_parallel", "colinear",
                                                    "crossing", "shared_end", "zero_length",     "touching"};

std::uint64_t bitsOf(double v) {
  std::uint64_t u = 0;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

// One generator per class and scale, so a subset of the classes or scales gives the same cases
// as the full set.
class CaseGenerator {
 public:
  CaseGenerator(std::uint64_t seed, CaseClass kind, double scale)
      : kind_(kind), scale_(scale), scenes_(streamSeed(seed, kind, scale)) {}

  ReferenceCase next(double max_offset) {
    ReferenceCase c;
    c.kind = kind_;
    c.scale = scale_;
    std::pair<Segment, Segment> s = kind_ == CaseClass::Touching ? separated() : segments(kind_);
    double ra = 0.0, rb = 0.0;
    if (kind_ == CaseClass::Generic) {  // the radii of randomCapsulePair: up to scale / 10
      ra = uniform(0.0, 0.1) * scale_;
      rb = uniform(0.0, 0.1) * scale_;
    } else {
      ra = radius();
      rb = radius();
    }
    if (kind_ == CaseClass::Touching) {
      // Radii that add up to the segment distance rounded to double: the surfaces touch to
      // within rounding, and the exact distance says on which side.
      const double gap = preciseSqrt(exactSegmentDistance(s.first, s.second).squared).get_d();
      ra = uniform(0.0, 1.0) * gap;
      rb = gap - ra;
    }
    const Eigen::Vector3d shift = offset(max_offset);
    c.a = {s.first.a + shift, s.first.b + shift, ra};
    c.b = {s.second.a + shift, s.second.b + shift, rb};
    c.distance = exactSignedDistance(c.a, c.b);
    return c;
  }

 private:
  static std::uint64_t streamSeed(std::uint64_t seed, CaseClass kind, double scale) {
    const std::uint64_t s = bitsOf(scale);
    std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                      static_cast<std::uint32_t>(kind), static_cast<std::uint32_t>(s),
                      static_cast<std::uint32_t>(s >> 32)};
    std::array<std::uint32_t, 2> out{};
    seq.generate(out.begin(), out.end());
    return (std::uint64_t{out[0]} << 32) | out[1];
  }

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(scenes_.rng()); }

  std::pair<Segment, Segment> segments(CaseClass kind) {
    switch (kind) {
      case CaseClass::Parallel: return scenes_.next(Degeneracy::kParallel, scale_);
      case CaseClass::NearlyParallel: return scenes_.next(Degeneracy::kNearlyParallel, scale_);
      case CaseClass::Colinear: return scenes_.next(Degeneracy::kColinear, scale_);
      case CaseClass::Crossing: return scenes_.next(Degeneracy::kCrossing, scale_);
      case CaseClass::SharedEnd: return scenes_.next(Degeneracy::kSharedEnd, scale_);
      case CaseClass::ZeroLength: return scenes_.next(Degeneracy::kZeroLength, scale_);
      case CaseClass::Generic:
      case CaseClass::Touching: break;
    }
    // Generic: the random pairs of the other tests (end points uniform in a cube of side
    // `scale` centred on the origin), without their radii.
    const auto [a, b] = randomCapsulePair(scenes_.rng(), scale_);
    return {a.segment(), b.segment()};
  }

  // A pair of any other class whose cores do not meet.
  std::pair<Segment, Segment> separated() {
    for (;;) {
      const CaseClass kind = kClasses[std::uniform_int_distribution<std::size_t>(0, kClasses.size() - 2)(scenes_.rng())];
      std::pair<Segment, Segment> s = segments(kind);
      if (exactSegmentDistance(s.first, s.second).squared > 0) return s;
    }
  }

  // A quarter of the radii are zero (bare segments and points), the others up to scale / 4.
  double radius() {
    if (std::bernoulli_distribution(0.25)(scenes_.rng())) return 0.0;
    return uniform(0.0, 0.25) * scale_;
  }

  Eigen::Vector3d offset(double max_offset) {
    if (!(max_offset > 0.0) || std::bernoulli_distribution(1.0 / 3.0)(scenes_.rng())) return Eigen::Vector3d::Zero();
    std::normal_distribution<double> g;
    Eigen::Vector3d u = Eigen::Vector3d::Zero();
    while (u.norm() < 1e-3)
      for (int i = 0; i < 3; ++i) u[i] = g(scenes_.rng());
    const double lo = std::min(scale_, max_offset);
    const double length = std::exp(uniform(std::log(lo), std::log(max_offset)));
    return length * u.normalized();
  }

  CaseClass kind_;
  double scale_;
  DegenerateScenes scenes_;
};

}  // namespace

std::span<const CaseClass> allCaseClasses() { return kClasses; }

std::string_view caseClassName(CaseClass c) { return kNames[static_cast<std::size_t>(c)]; }

std::optional<CaseClass> parseCaseClass(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (kNames[i] == name) return kClasses[i];
  return std::nullopt;
}

std::vector<ReferenceCase> referenceCases(const ReferenceCaseOptions& options) {
  for (double s : options.scales)
    if (!(std::isfinite(s) && s > 0.0))
      throw InputError("", 0, "scales", "expected finite scales > 0 (m), got " + std::to_string(s));
  if (options.count < 0)
    throw InputError("", 0, "count", "expected a count >= 0, got " + std::to_string(options.count));
  if (!(options.max_offset >= 0.0 && std::isfinite(options.max_offset)))
    throw InputError("", 0, "max_offset", "expected a finite offset >= 0 (m)");
  const std::span<const CaseClass> classes =
      options.classes.empty() ? allCaseClasses() : std::span<const CaseClass>(options.classes);
  std::vector<ReferenceCase> out;
  out.reserve(classes.size() * options.scales.size() * static_cast<std::size_t>(options.count));
  for (CaseClass kind : classes)
    for (double scale : options.scales) {
      CaseGenerator generator(options.seed, kind, scale);
      for (int i = 0; i < options.count; ++i) out.push_back(generator.next(options.max_offset));
    }
  return out;
}

}  // namespace hriprox::testing
