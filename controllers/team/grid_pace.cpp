#include "controllers/team/grid_pace.hpp"

#include <algorithm>

namespace protean::controllers::team {

double grid_pace_factor(double lead_m, double step_s, double cruise_mps, const GridPaceSettings& settings) {
  const double wanted_mps = settings.pace * cruise_mps - 2.0 * lead_m / step_s;
  return std::clamp(wanted_mps / cruise_mps, settings.min_factor, 1.0);
}

}  // namespace protean::controllers::team
