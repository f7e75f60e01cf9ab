// The SIMD batch kernel against the exact scalar routine (hriprox::signedDistance): 10⁶
// random pairs and every degenerate class at three scales, on every instruction set this CPU
// runs. The kernel's value must match the scalar distance to 1e-12 of the scene scale.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "hriprox/testing/peer_cases.hpp"
#include "hriprox/analytic/batch_kernel.hpp"
#include "hriprox/analytic/capsule_set.hpp"
#include "hriprox/signed_distance.hpp"
#include "hriprox/testing/random_scenes.hpp"

namespace hriprox {
namespace {

using analytic::CapsuleBlock;
using analytic::kLanes;
using analytic::SimdPath;

std::vector<SimdPath> supportedPaths() {
  std::vector<SimdPath> out;
  for (SimdPath p : {SimdPath::Sse2, SimdPath::Avx2, SimdPath::Avx512})
    if (analytic::isSupported(p)) out.push_back(p);
  return out;
}

// Kernel values of the pairs, lane-wise, on one instruction set.
std::vector<double> kernelValues(SimdPath path, const std::vector<std::pair<Capsule, Capsule>>& pairs) {
  const std::size_t blocks = (pairs.size() + kLanes - 1) / kLanes;
  std::vector<CapsuleBlock> a(blocks), b(blocks);
  for (std::size_t k = 0; k < blocks * kLanes; ++k) {
    const bool real = k < pairs.size();
    analytic::setLane(a[k / kLanes], k % kLanes, real ? &pairs[k].first : nullptr);
    analytic::setLane(b[k / kLanes], k % kLanes, real ? &pairs[k].second : nullptr);
  }
  std::vector<double> out(blocks * kLanes);
  analytic::kernels(path).lanePairs(a.data(), b.data(), blocks, out.data());
  out.resize(pairs.size());
  return out;
}

double sceneScale(const Capsule& a, const Capsule& b) {
  return std::max({a.a.cwiseAbs().maxCoeff(), a.b.cwiseAbs().maxCoeff(), b.a.cwiseAbs().maxCoeff(),
                   b.b.cwiseAbs().maxCoeff()}) +
         std::max(a.radius, b.radius);
}

// Largest |kernel − scalar| / scene scale over the pairs, on every supported path.
double worstRelativeError(const std::vector<std::pair<Capsule, Capsule>>& pairs, const char* what) {
  double worst = 0.0;
  for (SimdPath path : supportedPaths()) {
    const std::vector<double> v = kernelValues(path, pairs);
    double path_worst = 0.0;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const double exact = signedDistance(pairs[i].first, pairs[i].second).distance;
      const double diff = std::abs(v[i] - exact);  // 0 also for a scene of two points at 0
      const double err = diff == 0.0 ? 0.0 : diff / sceneScale(pairs[i].first, pairs[i].second);
      if (!(err <= 1e-12)) {
        ADD_FAILURE() << what << " pair " << i << " on " << analytic::simdPathName(path) << ": kernel "
                      << v[i] << " scalar " << exact;
        return err;
      }
      path_worst = std::max(path_worst, err);
    }
    std::cout << "  " << what << " [" << analytic::simdPathName(path) << "]: " << pairs.size()
              << " pairs, largest |kernel - scalar| / scale = " << path_worst << "\n";
    worst = std::max(worst, path_worst);
  }
  return worst;
}

TEST(BatchKernel, ReportsThePathsOfThisCpu) {
  const std::vector<SimdPath> paths = supportedPaths();
  ASSERT_FALSE(paths.empty());
  EXPECT_EQ(paths.front(), SimdPath::Sse2);
  EXPECT_TRUE(analytic::isSupported(analytic::bestSimdPath()));
  EXPECT_EQ(analytic::bestSimdPath(), paths.back());
  std::cout << "  best path on this CPU: " << analytic::simdPathName(analytic::bestSimdPath()) << "\n";
  for (SimdPath p : {SimdPath::Avx2, SimdPath::Avx512})
    if (!analytic::isSupported(p)) {
      EXPECT_THROW(analytic::kernels(p), std::invalid_argument);
    }
}

TEST(BatchKernel, MatchesScalarOnAMillionRandomPairs) {
  std::mt19937_64 rng(2024);
  std::vector<std::pair<Capsule, Capsule>> pairs;
  pairs.reserve(1'000'000);
  for (int i = 0; i < 1'000'000; ++i) pairs.push_back(testing::randomCapsulePair(rng));
  // Every pair within 1e-12 (worstRelativeError fails on the first that is not); the README's
  // figure for the worst of them, on every path of this CPU: 9e-16 of the scale.
  EXPECT_LE(worstRelativeError(pairs, "random"), 9e-16);
}

// A random rotation (uniform quaternion).
Eigen::Matrix3d randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

enum class Degenerate { Parallel, NearlyParallel, ColinearOverlap, ZeroLength, BothPoints, Crossing,
                        NearCrossing, SharedEnd };

// Pairs of one degenerate class, built in a canonical frame, then rotated, moved and scaled.
std::vector<std::pair<Capsule, Capsule>> degeneratePairs(Degenerate kind, double scale, int count,
                                                         std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), len(0.05, 1.0), rad(0.0, 0.1);
  std::vector<std::pair<Capsule, Capsule>> out;
  for (int i = 0; i < count; ++i) {
    const double l1 = len(rng), l2 = len(rng);
    Eigen::Vector3d a1(0, 0, 0), b1(l1, 0, 0), a2 = a1, b2 = b1;
    const double off = u(rng), h = 0.3 * u(rng);
    switch (kind) {
      case Degenerate::Parallel:
        a2 = {off, h, 0.0}, b2 = {off + (i % 2 ? l2 : -l2), h, 0.0};
        break;
      case Degenerate::NearlyParallel: {
        const double ang = 1e-9 * (i % 2 ? 1.0 : -1.0);
        a2 = {off, h, 0.0}, b2 = a2 + l2 * Eigen::Vector3d(std::cos(ang), std::sin(ang) * 0.6, std::sin(ang) * 0.8);
        break;
      }
      case Degenerate::ColinearOverlap:
        a2 = {0.5 * l1 * (1 + u(rng)), 0.0, 0.0}, b2 = a2 + Eigen::Vector3d(i % 2 ? l2 : -l2, 0, 0);
        break;
      case Degenerate::ZeroLength:
        a2 = b2 = Eigen::Vector3d(u(rng), h, 0.3 * u(rng));
        break;
      case Degenerate::BothPoints:
        b1 = a1, a2 = b2 = Eigen::Vector3d(u(rng), h, 0.3 * u(rng)) * (i % 3 ? 1.0 : 1e-9);
        break;
      case Degenerate::Crossing: {
        const double s = 0.5 * (1 + u(rng)) * l1;
        a2 = {s, -0.5 * l2, 0.0}, b2 = {s, 0.5 * l2, 0.0};
        a2 = Eigen::Vector3d(s, 0, 0) + Eigen::AngleAxisd(u(rng) * 3.0, Eigen::Vector3d::UnitX()) * (a2 - Eigen::Vector3d(s, 0, 0));
        b2 = 2 * Eigen::Vector3d(s, 0, 0) - a2;
        break;
      }
      case Degenerate::NearCrossing: {
        const double s = 0.5 * (1 + u(rng)) * l1;
        a2 = {s, -0.5 * l2, 1e-9}, b2 = {s, 0.5 * l2, 1e-9};
        break;
      }
      case Degenerate::SharedEnd:
        a2 = b1, b2 = b1 + l2 * Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
        break;
    }
    const Eigen::Matrix3d R = randomRotation(rng);
    const Eigen::Vector3d t(u(rng), u(rng), u(rng));
    const auto place = [&](const Eigen::Vector3d& p) { return Eigen::Vector3d(scale * (R * p + t)); };
    Capsule c1{place(a1), place(b1), scale * rad(rng)}, c2{place(a2), place(b2), scale * rad(rng)};
    if (kind == Degenerate::SharedEnd) c2.a = c1.b;  // exactly shared after rounding too
    if (kind == Degenerate::BothPoints) c1.b = c1.a, c2.b = c2.a;
    if (kind == Degenerate::ZeroLength) c2.b = c2.a;
    out.push_back(i % 2 ? std::make_pair(c1, c2) : std::make_pair(c2, c1));
  }
  return out;
}

TEST(BatchKernel, MatchesScalarOnDegenerateClassesAtEveryScale) {
  std::mt19937_64 rng(99);
  const std::pair<Degenerate, const char*> kinds[] = {
      {Degenerate::Parallel, "parallel"},          {Degenerate::NearlyParallel, "nearly parallel 1e-9 rad"},
      {Degenerate::ColinearOverlap, "colinear overlapping"}, {Degenerate::ZeroLength, "zero-length"},
      {Degenerate::BothPoints, "two points"},      {Degenerate::Crossing, "crossing"},
      {Degenerate::NearCrossing, "crossing 1e-9 apart"}, {Degenerate::SharedEnd, "shared end point"}};
  double worst = 0.0;
  for (double scale : {1e-6, 1.0, 1e3})
    for (const auto& [kind, what] : kinds) {
      const auto pairs = degeneratePairs(kind, scale, 2000, rng);
      const std::string label = std::string(what) + " @" + std::to_string(scale);
      worst = std::max(worst, worstRelativeError(pairs, label.c_str()));
    }
  EXPECT_LE(worst, 1e-12);
}

TEST(BatchKernel, MatchesScalarOnEveryCaseOfTheSharedBackendSuite) {
  std::vector<std::pair<Capsule, Capsule>> pairs;
  for (const testing::PeerCase& c : testing::peerCases()) {
    pairs.push_back({c.a, c.b});
    pairs.push_back({c.b, c.a});
  }
  ASSERT_GT(pairs.size(), 10u);
  EXPECT_LE(worstRelativeError(pairs, "backend suite cases"), 1e-12);
}

TEST(BatchKernel, InstructionSetsAgree) {
  std::mt19937_64 rng(5);
  std::vector<std::pair<Capsule, Capsule>> pairs;
  for (int i = 0; i < 50'000; ++i) pairs.push_back(testing::randomCapsulePair(rng, i % 2 ? 1.0 : 1e3));
  const auto reference = kernelValues(SimdPath::Sse2, pairs);
  for (SimdPath path : supportedPaths()) {
    const auto v = kernelValues(path, pairs);
    double worst = 0.0;
    for (std::size_t i = 0; i < pairs.size(); ++i)
      worst = std::max(worst, std::abs(v[i] - reference[i]) / sceneScale(pairs[i].first, pairs[i].second));
    std::cout << "  " << analytic::simdPathName(path) << " vs sse2: largest difference / scale = " << worst << "\n";
    EXPECT_LE(worst, 1e-14) << analytic::simdPathName(path);
  }
}

TEST(BatchKernel, PaddingLanesNeverWin) {
  // 3 real capsules against a block padded with 5 padding lanes: the padding reads +inf.
  std::vector<std::pair<Capsule, Capsule>> pairs;
  std::mt19937_64 rng(1);
  for (int i = 0; i < 3; ++i) pairs.push_back(testing::randomCapsulePair(rng));
  for (SimdPath path : supportedPaths()) {
    CapsuleBlock a, b;
    for (std::uint32_t l = 0; l < kLanes; ++l) {
      analytic::setLane(a, l, l < 3 ? &pairs[l].first : nullptr);
      analytic::setLane(b, l, l < 3 ? &pairs[l].second : nullptr);
    }
    double out[kLanes];
    analytic::kernels(path).lanePairs(&a, &b, 1, out);
    for (std::uint32_t l = 0; l < kLanes; ++l) {
      if (l < 3)
        EXPECT_NEAR(out[l], signedDistance(pairs[l].first, pairs[l].second).distance, 1e-12);
      else
        EXPECT_EQ(out[l], std::numeric_limits<double>::infinity());
    }
  }
}

}  // namespace
}  // namespace hriprox
