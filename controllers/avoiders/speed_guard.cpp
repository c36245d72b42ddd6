#include "controllers/avoiders/speed_guard.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace protean::controllers {

double free_distance_ahead(const Pose2& pose, const ScanPoints& points, double half_width_m) {
  const Eigen::Vector2d x = pose.position_m();
  const Eigen::Vector2d u = pose.heading();
  double free = points.max_range_m;
  for (std::size_t i = 0; i < points.point_W.size(); ++i) {
    if (!points.hit[i]) continue;
    const Eigen::Vector2d p = points.point_W[i] - x;
    const double along = p.dot(u);
    const double lateral = std::abs(p.x() * u.y() - p.y() * u.x());
    if (along > 0.0 && lateral < half_width_m) free = std::min(free, along);
  }
  return free;
}

DriveCommand guard_speed(const DriveCommand& command, const Pose2& pose, const ScanPoints& points,
                         const SpeedGuardConfig& config) {
  const Eigen::Vector2d x = pose.position_m();
  std::optional<Eigen::Vector2d> nearest;
  for (std::size_t i = 0; i < points.point_W.size(); ++i) {
    if (points.hit[i] && (!nearest || (points.point_W[i] - x).norm() < (*nearest - x).norm())) nearest = points.point_W[i];
  }
  if (nearest && (*nearest - x).norm() < config.too_close_m) {
    const bool ahead = (*nearest - x).dot(pose.heading()) > 0.0;
    return {ahead ? -config.creep_mps : config.creep_mps,
            std::clamp(command.omega_radps, -config.creep_yaw_rate_radps, config.creep_yaw_rate_radps)};
  }
  if (command.v_mps <= 0.0) return command;
  const double free = free_distance_ahead(pose, points, config.half_width_m);
  const double scale = std::clamp((free - config.stop_m) / (config.slow_m - config.stop_m), 0.0, 1.0);
  return {command.v_mps * scale, command.omega_radps};
}

}  // namespace protean::controllers
