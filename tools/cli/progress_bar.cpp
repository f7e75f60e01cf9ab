#include "progress_bar.hpp"

#include <unistd.h>

#include <iostream>

namespace hriprox::cli {

ProgressBar::ProgressBar(std::string label, std::string unit, std::chrono::milliseconds delay)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      start_(std::chrono::steady_clock::now()),
      delay_(delay),
      tty_(isatty(STDERR_FILENO) != 0) {}

ProgressBar::~ProgressBar() {
  if (shown_) std::cerr << "\r\033[K" << std::flush;
}

void ProgressBar::update(std::size_t done, std::size_t total) {
  if (!tty_) return;
  if (!shown_ && std::chrono::steady_clock::now() - start_ < delay_) return;
  shown_ = true;
  const int percent = static_cast<int>(100 * done / (total ? total : 1));
  if (percent == last_percent_ && done != total) return;
  last_percent_ = percent;
  const int width = 30;
  const int filled = percent * width / 100;
  std::cerr << '\r' << label_ << " [" << std::string(static_cast<std::size_t>(filled), '#')
            << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << percent << "% (" << done << "/"
            << total << " " << unit_ << ")" << std::flush;
}

std::function<void(std::size_t, std::size_t)> ProgressBar::callback() {
  if (!tty_) return {};
  return [this](std::size_t done, std::size_t total) { update(done, total); };
}

}  // namespace hriprox::cli
