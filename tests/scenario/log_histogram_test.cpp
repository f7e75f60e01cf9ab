// The bounded-memory quantiles of long replays against the exact nearest-rank quantiles of a
// sorted copy, on random data of several shapes: within the stated relative error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "hriprox/scenario/log_histogram.hpp"
#include "hriprox/scenario/replay.hpp"

namespace hriprox::scenario {
namespace {

// Nearest rank max(1, ⌈p·n⌉) of a sorted sample: the definition LogHistogram approximates.
double nearestRank(const std::vector<double>& sorted, double p) {
  const double n = static_cast<double>(sorted.size());
  const auto rank = std::clamp<std::size_t>(static_cast<std::size_t>(std::ceil(p * n)), 1, sorted.size());
  return sorted[rank - 1];
}

void expectWithinBound(const std::vector<double>& v, const char* what) {
  LogHistogram h;
  for (double x : v) h.add(x);
  std::vector<double> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  double worst = 0.0;
  for (double p = 0.0; p <= 1.0; p += 0.001) {
    const double exact = nearestRank(sorted, p);
    const double err = std::abs(h.quantile(p) - exact) / exact;
    worst = std::max(worst, err);
    ASSERT_LE(err, LogHistogram::kRelativeError) << what << " n " << v.size() << " p " << p;
  }
  // The bound is tight: with many distinct values some quantile comes close to it.
  if (v.size() >= 10000) {
    EXPECT_GT(worst, 0.5 * LogHistogram::kRelativeError) << what;
  }
  EXPECT_EQ(h.count(), v.size());
  EXPECT_EQ(h.min(), sorted.front());
  EXPECT_EQ(h.max(), sorted.back());
  double sum = 0.0;
  for (double x : v) sum += x;
  EXPECT_DOUBLE_EQ(h.sum(), sum);
  // The figures of a replay's summary against the exact ones of timingStats (which averages
  // the two middle values for an even count: the histogram's median is the lower one).
  const TimingStats exact = timingStats(v);
  EXPECT_LE(std::abs(h.quantile(0.99) - exact.p99), LogHistogram::kRelativeError * exact.p99) << what;
  EXPECT_EQ(h.max(), exact.max);
  EXPECT_NEAR(h.mean(), exact.mean, 1e-12 * exact.mean);
  if (v.size() % 2 == 1) {
    EXPECT_LE(std::abs(h.quantile(0.5) - exact.median), LogHistogram::kRelativeError * exact.median) << what;
  }
}

TEST(LogHistogram, QuantilesWithinTheStatedErrorOfTheExactOnes) {
  std::mt19937_64 rng(11);
  std::lognormal_distribution<double> frame_time(std::log(10e-6), 0.8);  // ~10 µs, heavy tail
  std::uniform_real_distribution<double> wide(std::log(2e-9), std::log(900.0));  // 11 decades
  std::exponential_distribution<double> expo(1e4);
  for (const std::size_t n : {1u, 2u, 3u, 101u, 1000u, 100001u}) {
    std::vector<double> a(n), b(n), c(n);
    for (std::size_t i = 0; i < n; ++i) {
      a[i] = frame_time(rng);
      b[i] = std::exp(wide(rng));
      c[i] = 1e-9 + expo(rng);
    }
    expectWithinBound(a, "log-normal");
    expectWithinBound(b, "log-uniform over 11 decades");
    expectWithinBound(c, "exponential");
  }
}

TEST(LogHistogram, MemoryDoesNotDependOnTheCount) {
  // The same counters hold one value or a million; what a quantile costs is a walk over them.
  LogHistogram h;
  for (int i = 0; i < 1000000; ++i) h.add(1e-6 * (1 + i % 1000));
  EXPECT_EQ(h.count(), 1000000u);
  EXPECT_LE(std::abs(h.quantile(0.5) - 500e-6), LogHistogram::kRelativeError * 500e-6);
  EXPECT_LE(std::abs(h.quantile(0.999) - 999e-6), LogHistogram::kRelativeError * 999e-6);
}

TEST(LogHistogram, ConstantTinyHugeAndInvalidValues) {
  LogHistogram h;
  EXPECT_EQ(h.quantile(0.5), 0.0);
  EXPECT_EQ(h.mean(), 0.0);
  for (int i = 0; i < 1000; ++i) h.add(2.5e-6);
  EXPECT_EQ(h.quantile(0.5), 2.5e-6);  // one value: clamped to the exact minimum and maximum
  h.add(std::numeric_limits<double>::quiet_NaN());
  h.add(-1.0);
  EXPECT_EQ(h.count(), 1000u);
  EXPECT_EQ(h.ignored(), 2u);
  LogHistogram edges;
  edges.add(0.0);
  edges.add(1e-12);
  edges.add(1e6);  // beyond the last bin: counted there, the maximum exact
  edges.add(std::numeric_limits<double>::infinity());
  EXPECT_EQ(edges.count(), 4u);
  EXPECT_EQ(edges.quantile(0.0), 0.0);
  EXPECT_EQ(edges.quantile(0.5), 0.0);  // below 1 ns: the minimum
  EXPECT_EQ(edges.max(), std::numeric_limits<double>::infinity());
  EXPECT_GE(edges.quantile(0.75), LogHistogram::kHigh / 1.01);
  EXPECT_TRUE(std::isfinite(edges.quantile(0.75)));
}

}  // namespace
}  // namespace hriprox::scenario
