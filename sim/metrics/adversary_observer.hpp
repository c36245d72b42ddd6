#pragma once
// The adversary of adversary.hpp watching a run as it happens, in constant memory: a
// ring buffer of the last samples the predictions need, histograms of the prediction
// errors (0.1 mm bins below 1 m, 1 mm to 10 m, 1 cm to 100 m), exact counts of firing
// solutions and of straight-run lengths. The firing fractions and straight runs equal
// the whole-track functions exactly; error quantiles to a bin (a test checks both).

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "sim/metrics/adversary.hpp"

namespace protean::sim::metrics {

/// Non-negative values in fixed bins, for quantiles in constant memory.
class ErrorHistogram {
 public:
  ErrorHistogram();
  void add(double value_m);
  std::int64_t count() const { return count_; }
  /// Quantile with statistics.hpp's interpolation between order statistics, on bin centres.
  std::optional<double> quantile(double q) const;

 private:
  static std::size_t bin_of(double value_m);
  static double centre_of(std::size_t bin);
  double value_at_rank(std::int64_t rank) const;
  std::vector<std::int64_t> bins_;
  std::int64_t count_ = 0;
};

class AdversaryObserver {
 public:
  struct Settings {
    double dt_s = 0.05;
    std::vector<int> lead_steps{20, 40, 80};
    int aim_steps = 40;
    double aim_s = 2.0;  ///< straight runs at least this long count as aimable
    double hit_radius_m = 0.3;
    double heading_threshold_rad = 0.1745;
    double min_speed_mps = 0.05;
    double min_duration_s = 0.5;
  };
  explicit AdversaryObserver(Settings settings);

  /// The next position, `dt_s` after the previous one.
  void observe(const Eigen::Vector2d& position_m);

  const Settings& settings() const { return settings_; }
  std::int64_t samples() const { return n_; }
  std::optional<double> error_quantile(std::size_t lead_index, Predictor predictor, double q) const;
  std::optional<double> firing_fraction(Predictor predictor) const;
  std::int64_t straight_segments() const { return segments_; }
  /// Total time in straight runs at least settings().aim_s long.
  double aimable_time_s() const { return aimable_s_; }
  std::optional<double> straight_quantile_s(double q) const;
  std::optional<double> straight_mean_s() const;

 private:
  const Eigen::Vector2d& at(std::int64_t i) const { return ring_[static_cast<std::size_t>(i % ring_size_)]; }
  /// The two predictors' extrapolations from sample i (i >= 2 w), made when i was seen.
  const std::array<Extrapolation, 2>& from(std::int64_t i) const {
    return extrapolations_[static_cast<std::size_t>(i % ring_size_)];
  }
  /// Whether the extrapolation from k stays within the hit radius of every sample of the
  /// aim window after it (the last first: a window is mostly missed at its far end).
  bool aimed(const Extrapolation& guess, std::int64_t k) const;
  void end_segment(std::int64_t length_steps);

  Settings settings_;
  std::int64_t ring_size_;
  std::vector<Eigen::Vector2d> ring_;
  std::vector<std::array<Extrapolation, 2>> extrapolations_;
  std::int64_t n_ = 0;                  ///< samples seen
  std::vector<ErrorHistogram> errors_;  ///< [lead][predictor]
  std::int64_t tries_[2] = {0, 0};
  std::int64_t solutions_[2] = {0, 0};
  // Straight runs.
  std::optional<double> start_heading_;
  std::int64_t start_ = 0;
  std::map<std::int64_t, std::int64_t> segment_lengths_;  ///< length in samples -> how many
  std::int64_t segments_ = 0;
  double segment_sum_s_ = 0.0;
  double aimable_s_ = 0.0;
};

}  // namespace protean::sim::metrics
