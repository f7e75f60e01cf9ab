// The batch sine and cosine of the forward kinematics (hriprox::sinCos) against long double
// sinl/cosl, on every instruction set this CPU runs, and the paths against each other.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "hriprox/simd.hpp"

namespace {

using hriprox::SimdLevel;

std::vector<SimdLevel> levels() {
  std::vector<SimdLevel> out;
  for (SimdLevel l : {SimdLevel::Sse2, SimdLevel::Avx2, SimdLevel::Avx512})
    if (static_cast<int>(l) <= static_cast<int>(hriprox::cpuSimdLevel())) out.push_back(l);
  return out;
}

// Error of `got` in units of the last place of the true value.
double ulps(double got, long double truth) {
  const double t = static_cast<double>(truth);
  const double ulp = std::nextafter(std::abs(t), std::numeric_limits<double>::infinity()) - std::abs(t);
  return static_cast<double>(std::abs(static_cast<long double>(got) - truth) / ulp);
}

std::vector<double> angles() {
  std::mt19937_64 rng(11);
  std::vector<double> x;
  std::uniform_real_distribution<double> small(-4.0, 4.0), exponent(-30.0, 19.0);
  for (int i = 0; i < 100000; ++i) x.push_back(small(rng));
  for (int i = 0; i < 100000; ++i) x.push_back((i % 2 ? -1.0 : 1.0) * std::exp2(exponent(rng)));
  // Around the quadrant boundaries, where the reduction cancels most.
  for (int k = -1000; k <= 1000; ++k)
    for (int d = -3; d <= 3; ++d) x.push_back(std::nextafter(k * std::numbers::pi / 4, d * 1e300) + d * 1e-12);
  x.push_back(0.0);
  x.push_back(-0.0);
  return x;
}

TEST(SinCos, WithinOneAndAHalfUlpOnEveryPath) {
  const std::vector<double> x = angles();
  for (SimdLevel level : levels()) {
    std::vector<double> s(x.size()), c(x.size());
    hriprox::sinCos(level, x, s, c);
    double worst = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const long double xl = x[i];
      worst = std::max({worst, ulps(s[i], sinl(xl)), ulps(c[i], cosl(xl))});
    }
    std::cout << "  " << hriprox::toString(level) << ": worst error " << worst << " ulp over " << x.size()
              << " angles\n";
    EXPECT_LE(worst, 1.5) << hriprox::toString(level);
  }
}

TEST(SinCos, PathsAgreeBitForBitAndOddSizesWork) {
  const std::vector<double> all = angles();
  for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{9}, std::size_t{1001}}) {
    const std::vector<double> x(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n));
    std::vector<double> s0(n), c0(n);
    hriprox::sinCos(SimdLevel::Sse2, x, s0, c0);
    for (SimdLevel level : levels()) {
      std::vector<double> s(n), c(n);
      hriprox::sinCos(level, x, s, c);
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(s[i], s0[i]) << hriprox::toString(level) << " x = " << x[i];
        ASSERT_EQ(c[i], c0[i]) << hriprox::toString(level) << " x = " << x[i];
      }
    }
  }
}

TEST(SinCos, LargeAndNonFiniteAnglesFallBackToTheLibrary) {
  const std::vector<double> x = {0x1p19 + 0.5, -1e10, 1e300, std::numeric_limits<double>::infinity(),
                                 std::numeric_limits<double>::quiet_NaN()};
  std::vector<double> s(x.size()), c(x.size());
  hriprox::sinCos(x, s, c);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(s[i], std::sin(x[i]));
    EXPECT_EQ(c[i], std::cos(x[i]));
  }
  for (std::size_t i = 3; i < x.size(); ++i) EXPECT_TRUE(std::isnan(s[i]) && std::isnan(c[i]));
}

}  // namespace
