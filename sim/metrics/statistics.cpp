#include "sim/metrics/statistics.hpp"

#include <algorithm>
#include <cmath>

namespace protean::sim::metrics {

std::optional<double> quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return values[below] + fraction * (values[above] - values[below]);
}

std::optional<double> mean(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  double sum = 0.0;
  for (const double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

std::optional<double> rms_deviation(const std::vector<double>& values, double reference) {
  if (values.empty()) return std::nullopt;
  double sum = 0.0;
  for (const double v : values) sum += (v - reference) * (v - reference);
  return std::sqrt(sum / static_cast<double>(values.size()));
}

}  // namespace protean::sim::metrics
