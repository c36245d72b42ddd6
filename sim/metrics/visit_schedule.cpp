#include "sim/metrics/visit_schedule.hpp"

#include <algorithm>
#include <cmath>

namespace protean::sim::metrics {

void VisitSchedule::visit(std::size_t waypoint, double t_s) {
  visits_s_[waypoint].push_back(t_s);
  if (last_) ++transitions_[{*last_, waypoint}];
  last_ = waypoint;
}

std::vector<VisitSchedule::Idleness> VisitSchedule::idleness() const {
  std::vector<Idleness> out;
  for (const auto& [waypoint, times] : visits_s_) {
    if (times.size() < 2) continue;
    Idleness idle{waypoint, static_cast<std::int64_t>(times.size() - 1), 0.0, 0.0};
    for (std::size_t k = 1; k < times.size(); ++k) {
      const double gap = times[k] - times[k - 1];
      idle.mean_s += gap;
      idle.worst_s = std::max(idle.worst_s, gap);
    }
    idle.mean_s /= static_cast<double>(idle.intervals);
    out.push_back(idle);
  }
  return out;
}

std::optional<double> VisitSchedule::order_entropy_bits() const {
  if (transitions_.empty()) return std::nullopt;
  std::map<std::size_t, std::int64_t> leaving;
  std::int64_t total = 0;
  for (const auto& [pair, count] : transitions_) {
    leaving[pair.first] += count;
    total += count;
  }
  double h = 0.0;
  for (const auto& [pair, count] : transitions_) {
    // p(i) p(j | i) log2 p(j | i) = (n_ij / N) log2 (n_ij / n_i)
    const double conditional = static_cast<double>(count) / static_cast<double>(leaving[pair.first]);
    h -= static_cast<double>(count) / static_cast<double>(total) * std::log2(conditional);
  }
  return h == 0.0 ? 0.0 : h;  // no -0
}

}  // namespace protean::sim::metrics
