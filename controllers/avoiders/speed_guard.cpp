#include "controllers/avoiders/speed_guard.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

namespace protean::controllers {

namespace {
constexpr double kCreepRoomM = 0.02;    ///< room beyond the reflex distance a creep needs (m)
constexpr double kTurnProbeRad = 0.1;   ///< how far a turn is tried ahead of time (rad)

/// The least distance from the hits to the body's rectangle after turning `turn_rad`
/// on the spot (about the axle).
double footprint_clearance(const Pose2& pose, const ScanPoints& points, const SpeedGuardConfig& config, double turn_rad) {
  const double yaw = pose.yaw_rad + turn_rad;
  const Eigen::Vector2d heading(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d left(-heading.y(), heading.x());
  // The axle stays put: the pose point moves round it.
  const Eigen::Vector2d axle = pose.position_m() + config.turn_centre_x_m * pose.heading();
  const Eigen::Vector2d centre = axle - config.turn_centre_x_m * heading;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.point_W.size(); ++i) {
    if (!points.hit[i]) continue;
    const Eigen::Vector2d r = points.point_W[i] - centre;
    const double along = r.dot(heading);
    const double across = r.dot(left);
    const double dx = std::max({along - config.body_front_m, -config.body_back_m - along, 0.0});
    const double dy = std::max(std::abs(across) - config.body_half_width_m, 0.0);
    best = std::min(best, std::hypot(dx, dy));
  }
  return best;
}
}  // namespace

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

SpeedGuardConfig speed_guard_for(double clearance_m) {
  constexpr double kBodyShare = 0.7;  // the robot's circumscribed radius as a share of the clearance
  SpeedGuardConfig config;
  config.half_width_m = kBodyShare * clearance_m;
  config.stop_m = clearance_m - 0.02;
  config.slow_m = clearance_m + 0.1;
  config.too_close_m = kBodyShare * clearance_m + 0.02;
  return config;
}

DriveCommand guard_speed(const DriveCommand& command, const Pose2& pose, const ScanPoints& points,
                         const SpeedGuardConfig& config) {
  const Eigen::Vector2d x = pose.position_m();
  std::optional<Eigen::Vector2d> nearest;
  for (std::size_t i = 0; i < points.point_W.size(); ++i) {
    if (points.hit[i] && (!nearest || (points.point_W[i] - x).norm() < (*nearest - x).norm())) nearest = points.point_W[i];
  }
  if (nearest && (*nearest - x).norm() < config.too_close_m) {
    // Creep the way, ahead or back, with more room in a body-wide corridor (not simply away
    // from the nearest point: between two obstacles, backing off one can put the rear
    // into the other); if neither has room, only turn, slowly.
    Pose2 reversed = pose;
    reversed.yaw_rad += std::numbers::pi;
    const double ahead = free_distance_ahead(pose, points, config.half_width_m);
    const double behind = free_distance_ahead(reversed, points, config.half_width_m);
    double v = 0.0;
    if (std::max(ahead, behind) > config.too_close_m + kCreepRoomM) v = ahead >= behind ? config.creep_mps : -config.creep_mps;
    double omega = std::clamp(command.omega_radps, -config.creep_yaw_rate_radps, config.creep_yaw_rate_radps);
    // Turning swings the corners about the axle: not into a hit.
    const double now = footprint_clearance(pose, points, config, 0.0);
    if (omega != 0.0 && footprint_clearance(pose, points, config, std::copysign(kTurnProbeRad, omega)) < now) {
      omega = footprint_clearance(pose, points, config, -std::copysign(kTurnProbeRad, omega)) > now
                  ? -std::copysign(config.creep_yaw_rate_radps, omega)
                  : 0.0;
    }
    return {v, omega};
  }
  if (command.v_mps <= 0.0) return command;
  const double free = free_distance_ahead(pose, points, config.half_width_m);
  const double scale = std::clamp((free - config.stop_m) / (config.slow_m - config.stop_m), 0.0, 1.0);
  return {command.v_mps * scale, command.omega_radps};
}

}  // namespace protean::controllers
