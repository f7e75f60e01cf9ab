// Joint-rate estimators (paper eqs. 2–5): hand-computed windows, agreement with a literal
// transcription of eqs. 3–5 and of a least-squares fit on long noisy series (ring-buffer
// wrap-around included), input checks, unwrapping, and the accuracy study: RMS error against
// the true rate of finite differences and adaptive windowing on noisy ramps, sinusoids and
// rate steps at several sampling periods.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <random>

#include "hriprox/angle_unwrap.hpp"
#include "hriprox/error.hpp"
#include "hriprox/forward_kinematics.hpp"
#include "hriprox/rate_estimator.hpp"

namespace {

using namespace hriprox;

std::vector<double> times(std::size_t n, double dt) {
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = static_cast<double>(k) * dt;
  return t;
}

TEST(AdaptiveWindow, TakesTheLargestValidWindowNotTheFirstFailure) {
  // Newest last. Window 2 fails (its line misses the sample of age 1 by 0.125 > 0.1), window
  // 3 holds (misses by 0.09 and 0.07): eq. 3 asks for the largest n, so n = 3, rate −0.27/3.
  const std::vector<double> y = {0.27, 0.25, 0.0, 0.0};
  const double eps[1] = {0.1};
  JointRateEstimator e(RateEstimator::AdaptiveWindow, eps, 8);
  for (std::size_t k = 0; k < y.size(); ++k) e.push(static_cast<double>(k), std::span(&y[k], 1));
  EXPECT_EQ(e.windows()[0], 3);
  EXPECT_NEAR(e.rates()[0], -0.09, 1e-15);
}

TEST(AdaptiveWindow, StepShrinksTheWindowToOne) {
  const std::vector<double> y = {0, 0, 0, 0, 1};
  const auto r = estimateRateSeries(RateEstimator::AdaptiveWindow, 0.1, 8, times(5, 0.5), y);
  EXPECT_DOUBLE_EQ(r.back(), 2.0);  // (1 − 0) / 0.5: no longer window stays within ε
  EXPECT_DOUBLE_EQ(r[0], 0.0);      // no rate from one sample
}

TEST(AdaptiveWindow, ExactOnARampUsingTheWholeWindow) {
  std::vector<double> y(50);
  for (std::size_t k = 0; k < y.size(); ++k) y[k] = 0.3 + 0.7 * 0.01 * static_cast<double>(k);
  const double eps[1] = {1e-9};
  JointRateEstimator e(RateEstimator::AdaptiveWindow, eps, 16);
  for (std::size_t k = 0; k < y.size(); ++k) e.push(0.01 * static_cast<double>(k), std::span(&y[k], 1));
  EXPECT_EQ(e.windows()[0], 16);
  EXPECT_NEAR(e.rates()[0], 0.7, 1e-12);
}

TEST(AdaptiveWindowBestFit, HandComputedLeastSquaresWindow) {
  // Samples 0, 1, 1 at t = 0, 1, 2: least-squares slope 1/2, residuals −1/6, 1/3, −1/6.
  const std::vector<double> y = {0, 1, 1};
  EXPECT_DOUBLE_EQ(estimateRateSeries(RateEstimator::AdaptiveWindowBestFit, 0.4, 8, times(3, 1.0), y).back(), 0.5);
  // With ε below 1/3 only the two newest samples remain: slope 0.
  EXPECT_DOUBLE_EQ(estimateRateSeries(RateEstimator::AdaptiveWindowBestFit, 0.3, 8, times(3, 1.0), y).back(), 0.0);
}

TEST(FiniteDifference, IsEquation2) {
  const std::vector<double> y = {1.0, 1.5, 1.25};
  const auto r = estimateRateSeries(RateEstimator::FiniteDifference, 0.0, 1, times(3, 0.25), y);
  EXPECT_DOUBLE_EQ(r[1], 2.0);
  EXPECT_DOUBLE_EQ(r[2], -1.0);
}

// Eqs. 3–5 written out literally with sample indices (uniform Δt), O(n²) per window.
std::pair<int, double> literalEndFit(const std::vector<double>& y, std::size_t k, double eps, int max_window,
                                     double dt) {
  int best = 0;
  double rate = 0.0;
  for (int n = 1; n <= max_window && static_cast<std::size_t>(n) <= k; ++n) {
    bool ok = true;
    for (int i = 1; i <= n; ++i) {
      const double estimate = y[k] - i * (y[k] - y[k - n]) / n;  // eq. 4
      ok = ok && std::abs(y[k - i] - estimate) <= eps;             // eq. 3
    }
    if (ok) {
      best = n;
      rate = (y[k] - y[k - n]) / (n * dt);  // eq. 5
    }
  }
  return {best, rate};
}

// Least squares with Eigen's QR, every window checked from scratch.
std::pair<int, double> literalBestFit(const std::vector<double>& y, std::size_t k, double eps, int max_window,
                                      double dt) {
  int best = 0;
  double rate = 0.0;
  for (int n = 1; n <= max_window && static_cast<std::size_t>(n) <= k; ++n) {
    Eigen::MatrixXd a(n + 1, 2);
    Eigen::VectorXd b(n + 1);
    for (int i = 0; i <= n; ++i) {
      a(i, 0) = 1.0;
      a(i, 1) = static_cast<double>(k - static_cast<std::size_t>(i)) * dt;
      b(i) = y[k - static_cast<std::size_t>(i)];
    }
    const Eigen::Vector2d x = a.colPivHouseholderQr().solve(b);
    if ((a * x - b).cwiseAbs().maxCoeff() <= eps || n == 1) {
      best = n;
      rate = x(1);
    }
  }
  return {best, rate};
}

TEST(AdaptiveWindow, AgreesWithLiteralEquationsOnLongNoisySeries) {
  std::mt19937_64 rng(17);
  std::normal_distribution<double> noise(0.0, 0.002);
  const double dt = 0.01, eps = 0.0052;
  const int max_window = 20;
  std::vector<double> y(600);
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double t = static_cast<double>(k) * dt;
    y[k] = 0.4 * std::sin(2.0 * t) + (t > 3.0 ? 0.8 * (t - 3.0) : 0.0) + noise(rng);
  }
  for (const RateEstimator method : {RateEstimator::AdaptiveWindow, RateEstimator::AdaptiveWindowBestFit}) {
    const double e[1] = {eps};
    JointRateEstimator estimator(method, e, max_window);
    int long_windows = 0;
    for (std::size_t k = 0; k < y.size(); ++k) {
      estimator.push(static_cast<double>(k) * dt, std::span(&y[k], 1));
      if (k == 0) continue;
      const auto [n, rate] = method == RateEstimator::AdaptiveWindow ? literalEndFit(y, k, eps, max_window, dt)
                                                                      : literalBestFit(y, k, eps, max_window, dt);
      ASSERT_EQ(estimator.windows()[0], n) << toString(method) << " sample " << k;
      ASSERT_NEAR(estimator.rates()[0], rate, 1e-9 * (1.0 + std::abs(rate))) << toString(method) << " sample " << k;
      long_windows += n > 3;
    }
    EXPECT_GT(long_windows, 100) << "the series should exercise long windows";
  }
}

TEST(JointRateEstimator, ChannelsAreIndependent) {
  // Five channels with different signals and ε, together, equal five estimators alone.
  std::mt19937_64 rng(31);
  std::normal_distribution<double> noise(0.0, 0.003);
  const double eps[5] = {0.002, 0.005, 0.01, 0.02, 0.05};
  for (const RateEstimator method : {RateEstimator::FiniteDifference, RateEstimator::AdaptiveWindow,
                                     RateEstimator::AdaptiveWindowBestFit}) {
    JointRateEstimator all(method, eps, 12);
    std::vector<JointRateEstimator> single;
    for (int c = 0; c < 5; ++c) single.emplace_back(method, std::span(&eps[c], 1), 12);
    for (int k = 0; k < 200; ++k) {
      const double t = 0.01 * k + 0.001 * std::sin(k);  // jittered sampling
      double y[5];
      for (int c = 0; c < 5; ++c) y[c] = std::sin((c + 1) * t) * (c % 2 ? 1.0 : 0.1) + noise(rng);
      all.push(t, y);
      for (int c = 0; c < 5; ++c) {
        single[static_cast<std::size_t>(c)].push(t, std::span(&y[c], 1));
        ASSERT_EQ(all.rates()[static_cast<std::size_t>(c)], single[static_cast<std::size_t>(c)].rates()[0]);
        ASSERT_EQ(all.windows()[static_cast<std::size_t>(c)], single[static_cast<std::size_t>(c)].windows()[0]);
      }
    }
  }
}

// The end-fit sweep as it was written before it ran on SIMD lanes with early exits: one
// channel at a time, every window, the interval intersection of eq. 3 with the same
// arithmetic. The estimator must give the same doubles, not just close ones.
struct ReferenceEndFit {
  double rate = 0.0;
  int window = 0;
};
ReferenceEndFit referenceEndFit(const std::vector<double>& t, const std::vector<double>& y, std::size_t k,
                                double eps, int max_window) {
  ReferenceEndFit out;
  double lower = -std::numeric_limits<double>::infinity(), upper = std::numeric_limits<double>::infinity();
  for (int n = 1; n <= max_window && static_cast<std::size_t>(n) <= k; ++n) {
    const std::size_t i = k - static_cast<std::size_t>(n);
    const double inv = 1.0 / (t[k] - t[i]);
    const double d = y[k] - y[i];
    const double slope = d * inv;
    if (slope >= lower && slope <= upper) {
      out.rate = slope;
      out.window = n;
    }
    lower = std::max(lower, (d - eps) * inv);
    upper = std::min(upper, (d + eps) * inv);
  }
  return out;
}

TEST(AdaptiveWindow, LanesAndEarlyExitsGiveTheReferenceSweepBitForBit) {
  // 21 channels (two whole blocks of 8 and a partial one): slow and fast sinusoids, ramps,
  // steps and noise, jittered times, a window of 32 that the ring buffer wraps many times.
  constexpr std::size_t kChannels = 21;
  constexpr int kWindow = 32;
  std::mt19937_64 rng(23);
  std::normal_distribution<double> noise(0.0, 0.002);
  std::vector<double> eps(kChannels);
  for (std::size_t c = 0; c < kChannels; ++c) eps[c] = 0.001 * static_cast<double>(1 + c % 7);
  JointRateEstimator e(RateEstimator::AdaptiveWindow, eps, kWindow);
  std::vector<double> t;
  std::vector<std::vector<double>> y(kChannels);
  std::size_t short_windows = 0, long_windows = 0;
  for (std::size_t k = 0; k < 1500; ++k) {
    t.push_back(0.01 * static_cast<double>(k) + 0.002 * std::sin(static_cast<double>(k)));
    double row[kChannels];
    for (std::size_t c = 0; c < kChannels; ++c) {
      const double f = 0.1 * static_cast<double>(1 + c % 11);  // Hz
      double v = (c % 3 == 0 ? 0.8 : 0.2) * std::sin(2 * std::numbers::pi * f * t.back() + static_cast<double>(c));
      if (c % 5 == 1) v += (t.back() > 7.0 ? 0.5 : 0.0) + 0.3 * t.back();  // step and ramp
      row[c] = v + (c % 2 ? noise(rng) : 0.0);
      y[c].push_back(row[c]);
    }
    e.push(t.back(), row);
    if (k == 0) continue;
    for (std::size_t c = 0; c < kChannels; ++c) {
      const ReferenceEndFit r = referenceEndFit(t, y[c], k, eps[c], kWindow);
      ASSERT_EQ(e.windows()[c], r.window) << "channel " << c << " sample " << k;
      ASSERT_EQ(e.rates()[c], r.rate) << "channel " << c << " sample " << k;
      short_windows += r.window < 8;
      long_windows += r.window == kWindow;
    }
  }
  // Both the early exit and the full sweep must have been exercised.
  EXPECT_GT(short_windows, 1000u);
  EXPECT_GT(long_windows, 1000u);
}

TEST(JointRateEstimator, RefusesBadInputAndKeepsItsState) {
  const double eps[2] = {0.01, 0.02};
  JointRateEstimator e(RateEstimator::AdaptiveWindow, eps, 4);
  const double a[2] = {0.0, 0.0}, b[2] = {0.1, 0.2};
  e.push(0.0, a);
  e.push(0.1, b);
  const double rate0 = e.rates()[0];
  const double nan[2] = {0.1, std::nan("")}, one[1] = {0.0};
  EXPECT_THROW(e.push(0.2, nan), InputError);
  EXPECT_THROW(e.push(0.1, b), InputError);  // time does not increase
  EXPECT_THROW(e.push(std::numeric_limits<double>::infinity(), b), InputError);
  EXPECT_THROW(e.push(0.3, one), InputError);
  EXPECT_EQ(e.samples(), 2);
  EXPECT_DOUBLE_EQ(e.rates()[0], rate0);
  EXPECT_NEAR(rate0, 1.0, 1e-12);
  const double bad_eps[1] = {0.0};
  EXPECT_THROW(JointRateEstimator(RateEstimator::AdaptiveWindow, bad_eps, 4), InputError);
  EXPECT_THROW(JointRateEstimator(RateEstimator::AdaptiveWindow, eps, 0), InputError);
  RateEstimator parsed{};
  EXPECT_TRUE(parseRateEstimator("adaptive_window_best_fit", parsed));
  EXPECT_EQ(parsed, RateEstimator::AdaptiveWindowBestFit);
  EXPECT_FALSE(parseRateEstimator("kalman", parsed));
}

TEST(AngleUnwrap, RemovesWrapsAndBvhJumps) {
  EXPECT_NEAR(unwrapAngle(3.1, -3.1), 2 * std::numbers::pi - 3.1, 1e-15);
  EXPECT_NEAR(unwrapAngle(-3.1, 3.1), 3.1 - 2 * std::numbers::pi, 1e-15);
  EXPECT_NEAR(unwrapAngle(10.0, 10.05 - 4 * std::numbers::pi), 10.05, 1e-12);
  // A joint turning at 3 rad/s, read in (−π, π], sampled at 100 Hz.
  std::vector<double> raw(300), t = times(300, 0.01);
  for (std::size_t k = 0; k < raw.size(); ++k) raw[k] = std::remainder(3.0 * t[k], 2 * std::numbers::pi);
  std::vector<double> unwrapped = raw;
  for (std::size_t k = 1; k < raw.size(); ++k) unwrapped[k] = unwrapAngle(unwrapped[k - 1], raw[k]);
  const auto wrapped_rates = estimateRateSeries(RateEstimator::FiniteDifference, 0.0, 1, t, raw);
  const auto rates = estimateRateSeries(RateEstimator::AdaptiveWindow, 0.0052, 32, t, unwrapped);
  double worst_wrapped = 0.0, worst = 0.0;
  for (std::size_t k = 1; k < raw.size(); ++k) {
    worst_wrapped = std::max(worst_wrapped, std::abs(wrapped_rates[k] - 3.0));
    worst = std::max(worst, std::abs(rates[k] - 3.0));
  }
  EXPECT_GT(worst_wrapped, 500.0);  // what a wrap does to eq. 2 without unwrapping
  EXPECT_LT(worst, 1e-9);
}

TEST(AngleUnwrap, EulerTwinIsTheSameRotationForEveryOrder) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (const EulerOrder order : {EulerOrder::XYZ, EulerOrder::XZY, EulerOrder::YXZ, EulerOrder::YZX,
                                 EulerOrder::ZXY, EulerOrder::ZYX}) {
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector3d e(u(rng), u(rng), u(rng));
      // A reference near the twin makes unwrapEuler pick it.
      const Eigen::Vector3d twin(e[0] + std::numbers::pi, std::numbers::pi - e[1], e[2] + std::numbers::pi);
      const Eigen::Vector3d picked = unwrapEuler(twin + Eigen::Vector3d(0.01, -0.02, 0.01), e);
      EXPECT_LT((picked - twin).norm(), 1e-12);
      EXPECT_LT((eulerRotation(order, picked[0], picked[1], picked[2]) - eulerRotation(order, e[0], e[1], e[2])).norm(),
                1e-12)
          << toString(order);
      // Without a flip in the data it keeps the direct representation.
      EXPECT_LT((unwrapEuler(e + Eigen::Vector3d(0.01, 0.01, -0.02), e) - e).norm(), 1e-12);
    }
  }
}

// ---- accuracy study --------------------------------------------------------------------

struct Signal {
  const char* name;
  bool slow;  // the regime where the paper says adaptive windowing wins
  std::function<double(double)> y, rate;
};

std::vector<Signal> signals() {
  const double two_pi = 2 * std::numbers::pi;
  return {
      {"ramp 0.05 rad/s", true, [](double t) { return 0.05 * t; }, [](double) { return 0.05; }},
      {"ramp 2 rad/s", false, [](double t) { return 2.0 * t; }, [](double) { return 2.0; }},
      {"sine 0.3 rad 0.1 Hz", true, [=](double t) { return 0.3 * std::sin(two_pi * 0.1 * t); },
       [=](double t) { return 0.3 * two_pi * 0.1 * std::cos(two_pi * 0.1 * t); }},
      {"sine 0.5 rad 1.5 Hz", false, [=](double t) { return 0.5 * std::sin(two_pi * 1.5 * t); },
       [=](double t) { return 0.5 * two_pi * 1.5 * std::cos(two_pi * 1.5 * t); }},
      {"rate step 0 -> 0.3 rad/s", true, [](double t) { return t > 5.0 ? 0.3 * (t - 5.0) : 0.0; },
       [](double t) { return t > 5.0 ? 0.3 : 0.0; }},
  };
}

double rmsError(RateEstimator method, const Signal& s, double dt, double sigma, double eps, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  const int max_window = 32;
  const std::size_t n = static_cast<std::size_t>(std::llround(10.0 / dt));
  const double e[1] = {eps};
  JointRateEstimator estimator(method, e, max_window);
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    const double y = s.y(t) + noise(rng);
    estimator.push(t, std::span(&y, 1));
    if (k <= static_cast<std::size_t>(max_window)) continue;  // warm-up
    const double err = estimator.rates()[0] - s.rate(t);
    sum += err * err;
    ++count;
  }
  return std::sqrt(sum / static_cast<double>(count));
}

TEST(RateAccuracy, AdaptiveWindowBeatsFiniteDifferenceOnSlowMotionAtSmallPeriods) {
  const double eps = 0.0052;  // rad, the paper's ε
  std::printf("RMS rate error (rad/s), 10 s per series, Gaussian noise sigma, eps = %.4f rad, max window 32\n", eps);
  std::printf("%-26s %8s %8s | %10s %10s %10s\n", "signal", "dt (s)", "sigma", "FD", "AW end", "AW best");
  const auto all = signals();
  for (const double sigma_factor : {0.25, 0.5}) {
    const double sigma = sigma_factor * eps;
    for (const double dt : {0.001, 0.01, 0.04}) {
      std::vector<double> aw_by_signal;
      for (const Signal& s : all) {
        const double fd = rmsError(RateEstimator::FiniteDifference, s, dt, sigma, eps, 99);
        const double aw = rmsError(RateEstimator::AdaptiveWindow, s, dt, sigma, eps, 99);
        const double bf = rmsError(RateEstimator::AdaptiveWindowBestFit, s, dt, sigma, eps, 99);
        aw_by_signal.push_back(aw);
        std::printf("%-26s %8.3f %8.5f | %10.4f %10.4f %10.4f\n", s.name, dt, sigma, fd, aw, bf);
        if (s.slow && dt <= 0.01) {
          // Noise well inside ε (σ = ε/4): an order of magnitude better. Noise at ε/2 breaks
          // windows often (the end-fit line goes through two noisy samples): still better.
          const double factor = sigma_factor < 0.3 ? 0.2 : 0.8;
          EXPECT_LT(aw, factor * fd) << s.name << " dt " << dt;
          EXPECT_LT(bf, factor * fd) << s.name << " dt " << dt;
        }
        if (!s.slow && s.name[0] == 's' && dt == 0.01 && sigma_factor < 0.3) {
          // The other side of the trade-off: fast motion at 100 Hz. ε admits windows of up
          // to sqrt(8ε/|acceleration|) ≈ 30 ms whose slope lags the true rate by half a
          // window; eq. 2 lags only Δt/2.
          EXPECT_LT(fd, aw) << s.name;
        }
      }
      // Adding a ramp to every sample leaves the end-fit windows unchanged and adds exactly
      // the ramp's slope to the rate: both ramps have the same error.
      EXPECT_NEAR(aw_by_signal[0], aw_by_signal[1], 1e-9);
    }
  }
}

// The README's rows of the table above, at the precision it prints, and its "11.4–20.5×".
TEST(RateAccuracy, TheReadmeRows) {
  const double eps = 0.0052;
  struct Row {
    const char* signal;
    double dt, sigma, fd, aw, bf, tol;  // tol: half a unit of the last printed digit
  };
  const Row rows[] = {{"ramp 2 rad/s", 0.01, eps / 4, 0.184, 0.009, 0.0025, 5e-4},
                      {"sine 0.3 rad 0.1 Hz", 0.01, eps / 4, 0.184, 0.016, 0.014, 5e-4},
                      {"rate step 0 -> 0.3 rad/s", 0.01, eps / 4, 0.184, 0.016, 0.019, 5e-4},
                      {"sine 0.5 rad 1.5 Hz", 0.01, eps / 4, 0.242, 0.437, 0.619, 5e-4},
                      {"ramp 2 rad/s", 0.001, eps / 2, 3.64, 2.21, 1.10, 5e-3}};
  const auto all = signals();
  double least = INFINITY, most = 0.0;  // fd / aw on the slow rows
  for (const Row& row : rows) {
    SCOPED_TRACE(row.signal);
    const auto s = std::find_if(all.begin(), all.end(), [&](const Signal& x) { return std::string(x.name) == row.signal; });
    ASSERT_NE(s, all.end());
    const double fd = rmsError(RateEstimator::FiniteDifference, *s, row.dt, row.sigma, eps, 99);
    const double aw = rmsError(RateEstimator::AdaptiveWindow, *s, row.dt, row.sigma, eps, 99);
    const double bf = rmsError(RateEstimator::AdaptiveWindowBestFit, *s, row.dt, row.sigma, eps, 99);
    EXPECT_NEAR(fd, row.fd, row.tol);
    EXPECT_NEAR(aw, row.aw, row.tol);
    EXPECT_NEAR(bf, row.bf, row.bf < 0.01 ? 5e-5 : row.tol);
    // Slow and steady motion at 10 ms, noise ε/4: finite differences are 11.4–20.5× noisier.
    if (row.dt == 0.01 && row.fd < 0.2) {
      least = std::min(least, fd / aw);
      most = std::max(most, fd / aw);
    }
  }
  std::printf("fd / aw on the slow rows: %.4f to %.4f\n", least, most);
  EXPECT_NEAR(least, 11.4, 0.05);
  EXPECT_NEAR(most, 20.5, 0.05);
}

}  // namespace
