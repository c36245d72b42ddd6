#include "sim/metrics/filter_snipers.hpp"

namespace protean::sim::metrics {

namespace {
std::size_t index_of(FilterModel model) {
  for (std::size_t i = 0; i < kFilterModels.size(); ++i) {
    if (kFilterModels[i] == model) return i;
  }
  return 0;
}
constexpr std::uint64_t kNoiseStream = 0x6f627365727665ULL;  // the observer's own stream of the run's seed
}  // namespace

FilterNoise scaled_noise(FilterModel model, const FilterNoise& noise, double multiplier) {
  FilterNoise scaled = noise;
  switch (model) {
    case FilterModel::kalman_cv:
      scaled.cv_q *= multiplier;
      break;
    case FilterModel::kalman_ca:
      scaled.ca_q *= multiplier;
      break;
    case FilterModel::ekf_ct:
      scaled.ct_q *= multiplier;
      scaled.turn_rate_q *= multiplier;
      break;
    case FilterModel::imm:
      scaled.imm_cv_q *= multiplier;
      scaled.ct_q *= multiplier;
      scaled.turn_rate_q *= multiplier;
      break;
  }
  return scaled;
}

FilterSnipers::FilterSnipers(const AdversaryObserver::Settings& settings, double observer_noise_m, std::uint64_t seed)
    : noise_m_(observer_noise_m), rng_(seed ^ kNoiseStream) {
  FilterNoise noise;
  noise.dt_s = settings.dt_s;
  noise.measurement_m = observer_noise_m;
  for (const auto model : kFilterModels) {
    std::vector<FilterSniper>& row = snipers_.emplace_back();
    for (const double m : kTuningMultipliers)
      row.emplace_back(model, scaled_noise(model, noise, m), settings, m == 1.0);
  }
}

void FilterSnipers::observe(const Eigen::Vector2d& truth_m) {
  const double ex = gauss_(rng_);
  const double ey = gauss_(rng_);
  const Eigen::Vector2d measured = truth_m + noise_m_ * Eigen::Vector2d(ex, ey);
  for (std::size_t m = 0; m < snipers_.size(); ++m) {
    for (std::size_t i = 0; i < snipers_[m].size(); ++i) {
      // In the second part only the default and the chosen multiplier are still scored.
      if (second_part_ && kTuningMultipliers[i] != 1.0 && chosen_[m] != i) continue;
      snipers_[m][i].observe(truth_m, measured);
    }
  }
}

void FilterSnipers::start_second_part() {
  if (second_part_) return;
  second_part_ = true;
  chosen_.assign(snipers_.size(), std::nullopt);
  for (std::size_t m = 0; m < snipers_.size(); ++m) {
    std::optional<double> best;
    for (std::size_t i = 0; i < snipers_[m].size(); ++i) {
      const auto first = snipers_[m][i].part_firing_fraction(0);
      // The first of the best on the first part (the grid's order: the least noise).
      if (first && (!best || *first > *best)) {
        best = first;
        chosen_[m] = i;
      }
    }
    for (auto& s : snipers_[m]) s.start_second_part();
  }
}

const FilterSniper& FilterSnipers::sniper(FilterModel model) const {
  const auto& row = snipers_[index_of(model)];
  for (std::size_t i = 0; i < kTuningMultipliers.size(); ++i) {
    if (kTuningMultipliers[i] == 1.0) return row[i];
  }
  return row.front();
}

std::optional<FilterSnipers::Tuned> FilterSnipers::tuned(FilterModel model) const {
  const std::size_t m = index_of(model);
  if (!second_part_ || !chosen_[m]) return std::nullopt;
  const FilterSniper& s = snipers_[m][*chosen_[m]];
  const auto second = s.part_firing_fraction(1);
  if (!second) return std::nullopt;
  return Tuned{kTuningMultipliers[*chosen_[m]], *s.part_firing_fraction(0), second};
}

}  // namespace protean::sim::metrics
