#include "sim/metrics/slip_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace protean::sim::metrics {

void SlipStatistics::add(double abs_slip_ratio, double threshold) {
  if (!std::isfinite(abs_slip_ratio)) return;
  const double s = std::abs(abs_slip_ratio);
  const auto bin = static_cast<std::size_t>(std::min<double>(kBins, std::floor(s / kBinWidth)));
  ++bins_[bin];
  ++samples_;
  if (s > threshold) ++above_;
  sum_ += s;
}

std::optional<double> SlipStatistics::mean() const {
  if (samples_ == 0) return std::nullopt;
  return sum_ / static_cast<double>(samples_);
}

std::optional<double> SlipStatistics::quantile(double q) const {
  if (samples_ == 0) return std::nullopt;
  const auto wanted = static_cast<std::int64_t>(std::ceil(q * static_cast<double>(samples_)));
  std::int64_t seen = 0;
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    seen += bins_[i];
    if (seen >= std::max<std::int64_t>(wanted, 1)) return static_cast<double>(i + 1) * kBinWidth;
  }
  return static_cast<double>(kBins) * kBinWidth;
}

std::optional<double> SlipStatistics::fraction_above() const {
  if (samples_ == 0) return std::nullopt;
  return static_cast<double>(above_) / static_cast<double>(samples_);
}

}  // namespace protean::sim::metrics
