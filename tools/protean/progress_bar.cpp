#include "tools/protean/progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace protean::tools {

ProgressBar::ProgressBar(std::string label, bool enabled)
    : label_(std::move(label)),
      active_(enabled && isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(double fraction, const std::string& detail) {
  if (!active_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  drawn_ = true;
  fraction = std::clamp(fraction, 0.0, 1.0);
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(std::lround(fraction * kWidth));
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  std::string eta = "--";
  if (fraction > 0.01) {
    const double remaining_s = elapsed_s * (1.0 - fraction) / fraction;
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%d:%02d", static_cast<int>(remaining_s) / 60,
                  static_cast<int>(remaining_s) % 60);
    eta = buffer;
  }
  std::fprintf(stderr, "\r\033[K%s [%s%s] %3.0f%% ETA %s %s", label_.c_str(),
               std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(), fraction * 100.0, eta.c_str(),
               detail.c_str());
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (active_ && drawn_) {
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
  }
  drawn_ = false;
}

}  // namespace protean::tools
