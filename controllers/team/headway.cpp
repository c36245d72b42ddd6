#include "controllers/team/headway.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace protean::controllers::team {

std::vector<double> headway_factors(std::span<const double> s_m, double loop_m, const HeadwaySettings& settings) {
  const std::size_t n = s_m.size();
  std::vector<double> factors(n, 1.0);
  if (n < 2 || !(loop_m > 0.0)) return factors;
  const double spacing_m = loop_m / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    double ahead = std::numeric_limits<double>::infinity(), behind = ahead;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const double forward = std::fmod(std::fmod(s_m[j] - s_m[i], loop_m) + loop_m, loop_m);
      ahead = std::min(ahead, forward);
      behind = std::min(behind, loop_m - forward);
    }
    factors[i] = std::clamp(settings.pace - settings.gain * (behind - ahead) / spacing_m, settings.min_factor, 1.0);
  }
  return factors;
}

}  // namespace protean::controllers::team
