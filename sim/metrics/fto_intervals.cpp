#include "sim/metrics/fto_intervals.hpp"

namespace protean::sim::metrics {

double mtbfto_eq6_s(const Eigen::Vector2d& t_s, const Eigen::Vector2d& t_a) {
  return ((t_s.y() - t_s.x()) + (t_a.y() - t_a.x())) / 2.0;
}

double mtbfto_expected_s(const Eigen::Vector2d& t_s, const Eigen::Vector2d& t_a) {
  return (t_s.x() + t_s.y()) / 2.0 + (t_a.x() + t_a.y()) / 2.0;
}

std::optional<double> mean_interval_s(const std::vector<double>& times) {
  if (times.size() < 2) return std::nullopt;
  return (times.back() - times.front()) / static_cast<double>(times.size() - 1);
}

}  // namespace protean::sim::metrics
