#include "sim/metrics/filter_sniper.hpp"

#include <algorithm>
#include <cmath>
#include <span>

namespace protean::sim::metrics {

FilterSniper::FilterSniper(FilterModel model, const FilterNoise& noise, const AdversaryObserver::Settings& settings,
                           bool with_errors)
    : filter_(model, noise), settings_(settings) {
  int longest = settings_.aim_steps;
  for (const int lead : settings_.lead_steps) longest = std::max(longest, lead);
  ring_size_ = longest + 1;
  truth_.resize(static_cast<std::size_t>(ring_size_));
  forecast_.resize(static_cast<std::size_t>(ring_size_));
  path_.resize(static_cast<std::size_t>(std::max(settings_.aim_steps, 0)));
  if (with_errors) errors_.resize(settings_.lead_steps.size());
}

void FilterSniper::observe(const Eigen::Vector2d& truth_m, const Eigen::Vector2d& measured_m) {
  const std::int64_t n = n_++;
  filter_.update(measured_m);
  const std::int64_t first = 2 * kEstimationWindow;
  truth_[slot(n)] = truth_m;
  forecast_[slot(n)] = filter_.ready() && n >= first ? std::optional<Forecast>(filter_.forecast()) : std::nullopt;
  const double dt = settings_.dt_s;
  // Forecasts made `lead` samples ago, checked against where the robot is now.
  for (std::size_t l = 0; l < errors_.size(); ++l) {
    const std::int64_t k = n - settings_.lead_steps[l];
    if (k < first || !forecast_[slot(k)]) continue;
    errors_[l].add((forecast_[slot(k)]->at(settings_.lead_steps[l] * dt) - truth_m).norm());
  }
  // The aim window that began `aim_steps` ago is now complete.
  const std::int64_t k = n - settings_.aim_steps;
  if (k < first || !forecast_[slot(k)]) return;
  const int part = second_part_from_ >= 0 && k >= second_part_from_ ? 1 : 0;
  ++tries_[part];
  solutions_[part] += aimed(*forecast_[slot(k)], k, truth_m);
}

bool FilterSniper::aimed(const Forecast& forecast, std::int64_t k, const Eigen::Vector2d& last_truth_m) const {
  const double dt = settings_.dt_s;
  const double r = settings_.hit_radius_m;
  // Most windows are missed at their far end: where the forecast lies off the robot's
  // last position by more than the rounding between stepping and the closed form, the
  // walk would miss too (at that step or before), and need not be taken.
  const double bound_m = stepping_error_bound_m(forecast, settings_.aim_steps, dt);
  const double last_off_m = (forecast.at(settings_.aim_steps * dt) - last_truth_m).norm();
  if (last_off_m >= r + bound_m) return false;
  // The walk, first on the path computed with no step waiting on the last: a step nearer
  // or farther than the radius by more than the two paths' rounding apart is the stepped
  // path's verdict too. Only a window with a step too near the radius to tell is walked
  // along the stepped path itself.
  const std::span<Eigen::Vector2d> path(path_);
  forecast_path_interleaved(forecast, dt, path);
  const double margin_m = 2.0 * bound_m;
  if (margin_m < r) {
    const double sure_in2 = (r - margin_m) * (r - margin_m), sure_out2 = (r + margin_m) * (r + margin_m);
    bool unsure = false;
    std::size_t i = slot(k + 1);
    const auto size = static_cast<std::size_t>(ring_size_);
    for (std::size_t j = 0; j < path.size(); ++j, i = i + 1 == size ? 0 : i + 1) {
      const double d2 = (path[j] - truth_[i]).squaredNorm();
      if (d2 < sure_in2) continue;
      if (d2 >= sure_out2) return false;
      unsure = true;
    }
    if (!unsure) return true;
  }
  return walked(forecast, k);
}

bool FilterSniper::walked(const Forecast& forecast, std::int64_t k) const {
  // |step - truth| < r along the stepped path, as squared distances against r^2 widened
  // by far more than their rounding, and the square root only between the two.
  const double r = settings_.hit_radius_m;
  const double r2_below = r * r * (1.0 - 1e-12);
  const double r2_above = r * r * (1.0 + 1e-12);
  const std::span<Eigen::Vector2d> path(path_);
  forecast_path(forecast, settings_.dt_s, path);
  // The ring's slots from k + 1 on, wrapping (no division per step).
  std::size_t i = slot(k + 1);
  const auto size = static_cast<std::size_t>(ring_size_);
  for (std::size_t j = 0; j < path.size(); ++j, i = i + 1 == size ? 0 : i + 1) {
    const double d2 = (path[j] - truth_[i]).squaredNorm();
    if (d2 < r2_below) continue;
    if (d2 >= r2_above || !(std::sqrt(d2) < r)) return false;
  }
  return true;
}

std::optional<double> FilterSniper::fraction(int from_part, int to_part) const {
  std::int64_t tries = 0, solutions = 0;
  for (int p = from_part; p < to_part; ++p) {
    tries += tries_[p];
    solutions += solutions_[p];
  }
  if (tries == 0) return std::nullopt;
  return static_cast<double>(solutions) / static_cast<double>(tries);
}

std::optional<double> FilterSniper::error_quantile(std::size_t lead_index, double q) const {
  if (lead_index >= errors_.size()) return std::nullopt;
  return errors_[lead_index].quantile(q);
}

}  // namespace protean::sim::metrics
