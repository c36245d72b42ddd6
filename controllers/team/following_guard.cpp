#include "controllers/team/following_guard.hpp"

#include <algorithm>
#include <cmath>

namespace protean::controllers::team {

double following_factor(const Pose2& self, const BodyFootprint& body, std::span<const Pose2> others,
                        const FollowingSettings& settings) {
  const Eigen::Vector2d h = self.heading(), n(-h.y(), h.x());
  double factor = 1.0;
  for (const Pose2& other : others) {
    const Eigen::Vector2d d = other.position_m() - self.position_m();
    const double along = d.dot(h), across = d.dot(n);
    if (along <= 0.0 || std::abs(across) >= 2.0 * body.half_width_m + settings.lane_margin_m) continue;
    const double gap_m = along - body.front_m - body.back_m;
    factor = std::min(factor,
                      std::clamp((gap_m - settings.stop_at_m) / (settings.slow_from_m - settings.stop_at_m), 0.0, 1.0));
  }
  return factor;
}

}  // namespace protean::controllers::team
