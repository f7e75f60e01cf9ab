// A progress bar on standard error for long runs of the command line (replay, demo, coverage):
// drawn only on a terminal, and only once the run has taken longer than `delay`.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>

namespace hriprox::cli {

class ProgressBar {
 public:
  ProgressBar(std::string label, std::string unit, std::chrono::milliseconds delay = std::chrono::seconds(1));
  ~ProgressBar();  // clears the bar's line if it was drawn
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(std::size_t done, std::size_t total);
  // A callback for ReplayOptions::progress and sweptCoverage, or empty when standard error is
  // not a terminal. The bar must outlive it.
  std::function<void(std::size_t, std::size_t)> callback();

 private:
  std::string label_, unit_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::milliseconds delay_;
  bool tty_ = false;
  bool shown_ = false;
  int last_percent_ = -1;
};

}  // namespace hriprox::cli
