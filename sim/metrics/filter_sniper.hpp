#pragma once
// A sniper who tracks the robot with a filter of tracking_filter.hpp, as a run happens,
// in constant memory. It sees a measurement of the chassis position at every sample and
// fires by the same rule as the extrapolating snipers of adversary.hpp: at each sample
// from the (2 w)-th on (w = kEstimationWindow) at which the filter has started, a try;
// a firing solution when the filter's forecast from that sample stays within the hit
// radius of where the robot really is at every one of the next aim_steps samples.
// Prediction errors at each lead go into histograms, as adversary_observer.hpp's.

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "sim/metrics/adversary_observer.hpp"
#include "sim/metrics/tracking_filter.hpp"

namespace protean::sim::metrics {

class FilterSniper {
 public:
  /// `settings` gives the sampling, leads, aim window and hit radius (its straight-run
  /// fields are not used); without `with_errors` no prediction errors are kept.
  FilterSniper(FilterModel model, const FilterNoise& noise, const AdversaryObserver::Settings& settings,
               bool with_errors = true);

  /// The robot's true position at the next sample, and the sniper's measurement of it.
  void observe(const Eigen::Vector2d& truth_m, const Eigen::Vector2d& measured_m);

  /// From now on, aim windows that start count toward the second part of the run.
  void start_second_part() { second_part_from_ = n_; }

  std::optional<double> firing_fraction() const { return fraction(0, 2); }
  /// Over the aim windows that started before start_second_part() (part 0) or after (1).
  std::optional<double> part_firing_fraction(int part) const { return fraction(part, part + 1); }
  std::optional<double> error_quantile(std::size_t lead_index, double q) const;
  FilterModel model() const { return filter_.model(); }

 private:
  std::optional<double> fraction(int from_part, int to_part) const;
  /// Whether the forecast made at sample k stays within the hit radius of the robot at
  /// every sample of the aim window after it (the last of which is `last_truth_m`).
  bool aimed(const Forecast& forecast, std::int64_t k, const Eigen::Vector2d& last_truth_m) const;
  /// The same, walking the stepped forecast path (forecast_path) step by step.
  bool walked(const Forecast& forecast, std::int64_t k) const;
  std::size_t slot(std::int64_t i) const { return static_cast<std::size_t>(i % ring_size_); }

  TrackingFilter filter_;
  AdversaryObserver::Settings settings_;
  std::int64_t ring_size_;
  std::vector<Eigen::Vector2d> truth_;
  std::vector<std::optional<Forecast>> forecast_;  ///< the filter's forecast at each sample, once started
  std::vector<ErrorHistogram> errors_;             ///< per lead
  mutable std::vector<Eigen::Vector2d> path_;      ///< scratch: an aim window's forecast path
  std::int64_t n_ = 0;
  std::int64_t second_part_from_ = -1;  ///< the first sample of the second part, once marked
  std::int64_t tries_[2] = {0, 0};
  std::int64_t solutions_[2] = {0, 0};
};

}  // namespace protean::sim::metrics
