#include "controllers/avoiders/boundary_follower.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace protean::controllers {

std::optional<DriveCommand> BoundaryFollower::step(const Pose2& pose, const ScanPoints& points,
                                                   int obstacle_side) const {
  const Eigen::Vector2d x = pose.position_m();
  std::optional<std::size_t> nearest;
  double nearest_distance = 0.0;
  for (std::size_t i = 0; i < points.point_W.size(); ++i) {
    if (!points.hit[i]) continue;
    const Eigen::Vector2d r = points.point_W[i] - x;
    const double relative = wrap_angle(std::atan2(r.y(), r.x()) - pose.yaw_rad);
    // The followed side, and what is ahead: an obstacle in front matters to both sides.
    if (obstacle_side * relative < -std::numbers::pi / 4) continue;
    const double distance = r.norm();
    if (!nearest || distance < nearest_distance) {
      nearest = i;
      nearest_distance = distance;
    }
  }
  if (!nearest) return std::nullopt;
  const Eigen::Vector2d r = points.point_W[*nearest] - x;
  const double toward = std::atan2(r.y(), r.x());
  const double correction =
      std::clamp(config_.follow_gain * (nearest_distance - config_.clearance_m), -std::numbers::pi / 3, std::numbers::pi / 3);
  const double tangent = toward - obstacle_side * std::numbers::pi / 2 + obstacle_side * correction;
  // As far as the speed guard looks: a heading it would stop on is not free.
  const double lookahead_m = config_.clearance_m + 0.1;
  constexpr double kStepRad = std::numbers::pi / 36;
  double heading = tangent;
  for (int k = 0; k < 72; ++k) {
    const double candidate = tangent - obstacle_side * k * kStepRad;
    const Eigen::Vector2d ahead = x + lookahead_m * Eigen::Vector2d(std::cos(candidate), std::sin(candidate));
    if (corridor_clear(points, x, ahead, config_.body_radius_m())) {
      heading = candidate;
      break;
    }
  }
  const Eigen::Vector2d aim = x + Eigen::Vector2d(std::cos(heading), std::sin(heading));
  return steer_toward(pose, aim, config_.steering);
}

}  // namespace protean::controllers
