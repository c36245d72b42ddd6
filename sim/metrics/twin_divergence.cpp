#include "sim/metrics/twin_divergence.hpp"

#include <algorithm>
#include <cmath>

namespace protean::sim::metrics {

TwinDivergence twin_divergence(const std::vector<double>& times_s, const std::vector<Eigen::Vector2d>& positions_a,
                               const std::vector<Eigen::Vector2d>& positions_b, const std::vector<DrawnFto>& ftos_a,
                               const std::vector<DrawnFto>& ftos_b, double separation_m, double tick_s) {
  TwinDivergence out;
  const std::size_t ftos = std::min(ftos_a.size(), ftos_b.size());
  for (std::size_t k = 0; k < ftos; ++k) {
    const DrawnFto& a = ftos_a[k];
    const DrawnFto& b = ftos_b[k];
    if (!out.first_fto_differs && (a.t_s != b.t_s || a.t_a != b.t_a))
      out.first_fto_differs = static_cast<std::int64_t>(k + 1);
    if (std::abs(a.t_s - b.t_s) > tick_s || std::abs(a.t_a - b.t_a) > tick_s) {
      out.first_fto_diverged = static_cast<std::int64_t>(k + 1);
      break;
    }
  }
  const std::size_t samples = std::min({times_s.size(), positions_a.size(), positions_b.size()});
  for (std::size_t i = 0; i < samples; ++i) {
    if ((positions_a[i] - positions_b[i]).norm() > separation_m) {
      out.separated_s = times_s[i];
      out.ftos_before_separation = static_cast<std::int64_t>(
          std::count_if(ftos_a.begin(), ftos_a.end(), [&](const DrawnFto& f) { return f.placed_s <= times_s[i]; }));
      break;
    }
  }
  return out;
}

double ftos_until_divergence(double epsilon, double delta) {
  return std::log(delta / epsilon) / std::log(kCatMapStretch);
}

}  // namespace protean::sim::metrics
