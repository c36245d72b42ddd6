#include "sim/metrics/adversary_observer.hpp"

#include <algorithm>
#include <cmath>

#include "controllers/core/types.hpp"

namespace protean::sim::metrics {

namespace {
constexpr std::size_t kFine = 10000;                          // 0.1 mm bins below 1 m
constexpr std::size_t kMedium = 9000;                         // 1 mm bins from 1 to 10 m
constexpr std::size_t kCoarse = 9000;                         // 1 cm bins from 10 to 100 m
constexpr std::size_t kBins = kFine + kMedium + kCoarse + 1;  // and one for beyond

/// statistics.hpp's quantile (interpolating between order statistics) over `count`
/// values known by rank.
template <typename ValueAtRank>
double interpolated_quantile(std::int64_t count, double q, const ValueAtRank& value_at_rank) {
  const double position = q * static_cast<double>(count - 1);
  const auto below = static_cast<std::int64_t>(std::floor(position));
  const std::int64_t above = std::min(below + 1, count - 1);
  const double fraction = position - static_cast<double>(below);
  const double a = value_at_rank(below);
  return a + fraction * (value_at_rank(above) - a);
}
}  // namespace

ErrorHistogram::ErrorHistogram() : bins_(kBins, 0) {}

std::size_t ErrorHistogram::bin_of(double v) {
  if (!(v >= 0.0)) return 0;
  if (v < 1.0) return std::min(kFine - 1, static_cast<std::size_t>(v / 1e-4));
  if (v < 10.0) return kFine + std::min(kMedium - 1, static_cast<std::size_t>((v - 1.0) / 1e-3));
  if (v < 100.0) return kFine + kMedium + std::min(kCoarse - 1, static_cast<std::size_t>((v - 10.0) / 1e-2));
  return kBins - 1;
}

double ErrorHistogram::centre_of(std::size_t bin) {
  if (bin < kFine) return (static_cast<double>(bin) + 0.5) * 1e-4;
  if (bin < kFine + kMedium) return 1.0 + (static_cast<double>(bin - kFine) + 0.5) * 1e-3;
  if (bin < kBins - 1) return 10.0 + (static_cast<double>(bin - kFine - kMedium) + 0.5) * 1e-2;
  return 100.0;
}

void ErrorHistogram::add(double value_m) {
  ++bins_[bin_of(value_m)];
  ++count_;
}

double ErrorHistogram::value_at_rank(std::int64_t rank) const {
  std::int64_t seen = 0;
  for (std::size_t b = 0; b < bins_.size(); ++b) {
    seen += bins_[b];
    if (seen > rank) return centre_of(b);
  }
  return centre_of(bins_.size() - 1);
}

std::optional<double> ErrorHistogram::quantile(double q) const {
  if (count_ == 0) return std::nullopt;
  return interpolated_quantile(count_, q, [this](std::int64_t rank) { return value_at_rank(rank); });
}

AdversaryObserver::AdversaryObserver(Settings settings) : settings_(std::move(settings)) {
  int longest = settings_.aim_steps;
  for (const int lead : settings_.lead_steps) longest = std::max(longest, lead);
  ring_size_ = 2 * kEstimationWindow + longest + 1;
  ring_.resize(static_cast<std::size_t>(ring_size_));
  extrapolations_.resize(static_cast<std::size_t>(ring_size_));
  errors_.resize(2 * settings_.lead_steps.size());
}

void AdversaryObserver::end_segment(std::int64_t length_steps) {
  const double d = static_cast<double>(length_steps) * settings_.dt_s;
  if (d < settings_.min_duration_s) return;
  ++segment_lengths_[length_steps];
  ++segments_;
  segment_sum_s_ += d;
  if (d >= settings_.aim_s) aimable_s_ += d;
}

bool AdversaryObserver::aimed(const Extrapolation& guess, std::int64_t k) const {
  const int aim = settings_.aim_steps;
  const double r = settings_.hit_radius_m;
  // The verdict is every sample's own (at() stands alone): the order of the checks does
  // not change it.
  if (!((guess.at(aim) - at(k + aim)).norm() < r)) return false;
  return guess.within(r, aim - 1, [&](int j) -> const Eigen::Vector2d& { return at(k + j); });
}

void AdversaryObserver::observe(const Eigen::Vector2d& position_m) {
  const std::int64_t n = n_++;
  ring_[static_cast<std::size_t>(n % ring_size_)] = position_m;
  const std::int64_t w = kEstimationWindow;
  const double dt = settings_.dt_s;
  const Predictor predictors[2] = {Predictor::constant_velocity, Predictor::constant_turn_rate};
  if (n >= 2 * w) {
    auto& made = extrapolations_[static_cast<std::size_t>(n % ring_size_)];
    for (int p = 0; p < 2; ++p)
      made[static_cast<std::size_t>(p)] = Extrapolation(at(n), at(n - w), at(n - 2 * w), dt, predictors[p]);
  }
  // Predictions made `lead` samples ago, checked against where the robot is now.
  for (std::size_t l = 0; l < settings_.lead_steps.size(); ++l) {
    const std::int64_t k = n - settings_.lead_steps[l];
    if (k < 2 * w) continue;
    for (std::size_t p = 0; p < 2; ++p) {
      const Eigen::Vector2d guess = from(k)[p].at(settings_.lead_steps[l]);
      errors_[2 * l + p].add((guess - position_m).norm());
    }
  }
  // The aim window that began `aim_steps` ago is now complete.
  const std::int64_t k = n - settings_.aim_steps;
  if (k >= 2 * w) {
    for (std::size_t p = 0; p < 2; ++p) {
      ++tries_[p];
      solutions_[p] += aimed(from(k)[p], k);
    }
  }
  // Straight runs, as straight_segment_durations() finds them.
  if (n < w) return;
  const Eigen::Vector2d d = position_m - at(n - w);
  const bool moving = d.norm() / (static_cast<double>(w) * dt) >= settings_.min_speed_mps;
  if (!moving) {
    if (start_heading_ && n > start_) end_segment(n - start_);
    start_heading_.reset();
    return;
  }
  const double heading = std::atan2(d.y(), d.x());
  if (!start_heading_) {
    start_heading_ = heading;
    start_ = n;
  } else if (std::abs(controllers::wrap_angle(heading - *start_heading_)) > settings_.heading_threshold_rad) {
    end_segment(n - start_);
    start_heading_ = heading;
    start_ = n;
  }
}

std::optional<double> AdversaryObserver::error_quantile(std::size_t lead_index, Predictor predictor, double q) const {
  return errors_[2 * lead_index + (predictor == Predictor::constant_velocity ? 0 : 1)].quantile(q);
}

std::optional<double> AdversaryObserver::firing_fraction(Predictor predictor) const {
  const int p = predictor == Predictor::constant_velocity ? 0 : 1;
  if (tries_[p] == 0) return std::nullopt;
  return static_cast<double>(solutions_[p]) / static_cast<double>(tries_[p]);
}

std::optional<double> AdversaryObserver::straight_quantile_s(double q) const {
  if (segments_ == 0) return std::nullopt;
  auto value_at = [&](std::int64_t rank) {
    std::int64_t seen = 0;
    for (const auto& [length, count] : segment_lengths_) {
      seen += count;
      if (seen > rank) return static_cast<double>(length) * settings_.dt_s;
    }
    return static_cast<double>(segment_lengths_.rbegin()->first) * settings_.dt_s;
  };
  return interpolated_quantile(segments_, q, value_at);
}

std::optional<double> AdversaryObserver::straight_mean_s() const {
  if (segments_ == 0) return std::nullopt;
  return segment_sum_s_ / static_cast<double>(segments_);
}

}  // namespace protean::sim::metrics
