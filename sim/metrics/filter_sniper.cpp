#include "sim/metrics/filter_sniper.hpp"

#include <algorithm>

namespace protean::sim::metrics {

FilterSniper::FilterSniper(FilterModel model, const FilterNoise& noise, const AdversaryObserver::Settings& settings,
                           bool with_errors)
    : filter_(model, noise), settings_(settings) {
  int longest = settings_.aim_steps;
  for (const int lead : settings_.lead_steps) longest = std::max(longest, lead);
  ring_size_ = longest + 1;
  truth_.resize(static_cast<std::size_t>(ring_size_));
  forecast_.resize(static_cast<std::size_t>(ring_size_));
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
  ForecastSteps path(*forecast_[slot(k)], dt);
  bool hit = true;
  // The ring's slots from k + 1 on, wrapping (no division per step).
  std::size_t i = slot(k + 1);
  const auto size = static_cast<std::size_t>(ring_size_);
  for (int j = 1; j <= settings_.aim_steps && hit; ++j, i = i + 1 == size ? 0 : i + 1) {
    hit = (path.next() - truth_[i]).norm() < settings_.hit_radius_m;
  }
  const int part = second_part_from_ >= 0 && k >= second_part_from_ ? 1 : 0;
  ++tries_[part];
  solutions_[part] += hit;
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
