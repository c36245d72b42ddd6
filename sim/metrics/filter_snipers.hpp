#pragma once
// The tracking-filter snipers a run is measured against (filter_sniper.hpp): every model
// of tracking_filter.hpp with its default noises, and every model self-tuned. A tuned
// sniper runs the model at each process-noise multiplier of kTuningMultipliers (every PSD
// of the model scaled alike), takes the one that fired most over the run's first part and
// is scored by that one's firing over the second part: it tunes itself on what it has
// seen. The choice is made when the second part starts, and the multipliers not chosen
// stop there (they are never scored on the second part). All see the same measurements: the chassis position plus
// Gaussian noise of `observer_noise_m` per coordinate, from a stream seeded by the run's seed.

#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "sim/metrics/filter_sniper.hpp"

namespace protean::sim::metrics {

inline constexpr std::array<FilterModel, 4> kFilterModels{FilterModel::kalman_cv, FilterModel::kalman_ca,
                                                          FilterModel::ekf_ct, FilterModel::imm};
inline constexpr std::array<double, 3> kTuningMultipliers{0.1, 1.0, 10.0};

/// The default noises of `model` with every process-noise PSD it uses times `multiplier`.
FilterNoise scaled_noise(FilterModel model, const FilterNoise& noise, double multiplier);

class FilterSnipers {
 public:
  FilterSnipers(const AdversaryObserver::Settings& settings, double observer_noise_m, std::uint64_t seed);

  /// The robot's true position at the next sample.
  void observe(const Eigen::Vector2d& truth_m);
  /// The run's second part starts now (tuned snipers are scored from here).
  void start_second_part();

  /// The sniper with the default noises.
  const FilterSniper& sniper(FilterModel model) const;
  struct Tuned {
    double multiplier = 1.0;                   ///< the process-noise multiplier it chose
    double first_part_firing = 0.0;            ///< that one's firing over the first part
    std::optional<double> second_part_firing;  ///< ...and over the second (its score)
  };
  /// The self-tuned sniper; empty until both parts have aim windows.
  std::optional<Tuned> tuned(FilterModel model) const;
  double observer_noise_m() const { return noise_m_; }

 private:
  double noise_m_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  /// [model][multiplier]; the multiplier 1 keeps prediction errors too.
  std::vector<std::vector<FilterSniper>> snipers_;
  /// [model]: the multiplier chosen when the second part started (an index into
  /// kTuningMultipliers), empty before, or when the first part had no aim window.
  std::vector<std::optional<std::size_t>> chosen_;
  bool second_part_ = false;
};

}  // namespace protean::sim::metrics
