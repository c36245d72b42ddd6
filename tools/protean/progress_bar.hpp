#pragma once
// A one-line progress bar on stderr for long work: shown only on a terminal, at most
// ten redraws a second, erased when done.

#include <chrono>
#include <string>

namespace protean::tools {

class ProgressBar {
 public:
  /// `enabled` false (e.g. --quiet) silences it; it is also silent when stderr is no terminal.
  ProgressBar(std::string label, bool enabled);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// `fraction` in [0, 1]; `detail` is shown after the bar (e.g. "lap 3/40, 212x real time").
  void update(double fraction, const std::string& detail = "");
  void finish();

 private:
  std::string label_;
  bool active_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace protean::tools
