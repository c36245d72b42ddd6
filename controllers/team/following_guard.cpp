#include "controllers/team/following_guard.hpp"

#include <algorithm>
#include <cmath>

#include "controllers/geometry/closed_loop.hpp"

namespace protean::controllers::team {

bool ahead_in_lane(const Pose2& self, const BodyFootprint& body, const Pose2& other,
                   const FollowingSettings& settings) {
  const Eigen::Vector2d h = self.heading(), n(-h.y(), h.x());
  const Eigen::Vector2d d = other.position_m() - self.position_m();
  return d.dot(h) > 0.0 && std::abs(d.dot(n)) < 2.0 * body.half_width_m + settings.lane_margin_m;
}

double following_factor(const Pose2& self, const BodyFootprint& body, std::span<const Pose2> others,
                        const FollowingSettings& settings) {
  const Eigen::Vector2d h = self.heading();
  double factor = 1.0;
  for (const Pose2& other : others) {
    if (!ahead_in_lane(self, body, other, settings)) continue;
    const double gap_m = (other.position_m() - self.position_m()).dot(h) - body.front_m - body.back_m;
    factor = std::min(factor,
                      std::clamp((gap_m - settings.stop_at_m) / (settings.slow_from_m - settings.stop_at_m), 0.0, 1.0));
  }
  return factor;
}

std::vector<double> following_factors(std::span<const Pose2> poses, std::span<const double> places_m,
                                      double loop_length_m, int direction, const BodyFootprint& body,
                                      const FollowingSettings& settings) {
  std::vector<double> factors(poses.size(), 1.0);
  std::vector<Pose2> followed;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    followed.clear();
    for (std::size_t j = 0; j < poses.size(); ++j) {
      if (j == i) continue;
      if (ahead_in_lane(poses[j], body, poses[i], settings)) {
        // j has i ahead in its lane too: i goes on if it is ahead of j along the loop (by
        // less than half the loop, in the direction of travel).
        if (geometry::wrapped_arc_m(direction * (places_m[i] - places_m[j]), loop_length_m) > 0.0) continue;
      }
      followed.push_back(poses[j]);
    }
    factors[i] = following_factor(poses[i], body, followed, settings);
  }
  return factors;
}

}  // namespace protean::controllers::team
