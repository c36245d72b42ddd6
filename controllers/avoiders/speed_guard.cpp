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
constexpr double kTurnMarginM = 0.03;   ///< standing still, a turn keeping the footprint this far from every hit (m)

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

SpeedGuardConfig speed_guard_for(double clearance_m, double brake_mps2) {
  constexpr double kBodyShare = 0.7;  // the robot's circumscribed radius as a share of the clearance
  SpeedGuardConfig config;
  config.half_width_m = kBodyShare * clearance_m;
  config.stop_m = clearance_m - 0.02;
  config.slow_m = clearance_m + 0.1;
  config.too_close_m = kBodyShare * clearance_m + 0.02;
  config.brake_mps2 = brake_mps2;
  config.arc_room_m = clearance_m;
  return config;
}

namespace {

std::optional<DriveCommand> reflex(const DriveCommand& command, const Pose2& pose, const ScanPoints& points,
                                   const SpeedGuardConfig& config) {
  const Eigen::Vector2d x = pose.position_m();
  std::optional<Eigen::Vector2d> nearest;
  for (std::size_t i = 0; i < points.point_W.size(); ++i) {
    if (points.hit[i] && (!nearest || (points.point_W[i] - x).norm() < (*nearest - x).norm())) nearest = points.point_W[i];
  }
  if (nearest && (*nearest - x).norm() < config.too_close_m) {
    // Creep the way, ahead or back, with more room in a corridor as wide as the body (not
    // simply away from the nearest point: between two obstacles, backing off one can put
    // the rear into the other; and not the guard's wider corridor, or the obstacle beside
    // the robot that triggered the reflex blocks both ways); if neither has room, only
    // turn, slowly.
    Pose2 reversed = pose;
    reversed.yaw_rad += std::numbers::pi;
    const double body_corridor_m = config.body_half_width_m + kCreepRoomM;
    const double ahead = free_distance_ahead(pose, points, body_corridor_m);
    const double behind = free_distance_ahead(reversed, points, body_corridor_m);
    double v = 0.0;
    if (std::max(ahead, behind) > config.too_close_m + kCreepRoomM) v = ahead >= behind ? config.creep_mps : -config.creep_mps;
    double omega = std::clamp(command.omega_radps, -config.creep_yaw_rate_radps, config.creep_yaw_rate_radps);
    // Turning swings the corners about the axle: not into a hit. Standing still (no room
    // either way), a turn that brings a corner nearer is still taken while the footprint
    // keeps a margin from every hit, or the robot could stand for ever in a tight spot.
    const double now = footprint_clearance(pose, points, config, 0.0);
    const double enough = v == 0.0 ? std::min(now, kTurnMarginM) : now;
    if (omega != 0.0 && footprint_clearance(pose, points, config, std::copysign(kTurnProbeRad, omega)) < enough) {
      omega = footprint_clearance(pose, points, config, -std::copysign(kTurnProbeRad, omega)) >= enough
                  ? -std::copysign(config.creep_yaw_rate_radps, omega)
                  : 0.0;
    }
    return DriveCommand{v, omega};
  }
  return std::nullopt;
}

/// Forward speed scaled by the free distance straight ahead in the body-wide corridor.
DriveCommand limit_straight(const DriveCommand& command, const Pose2& pose, const ScanPoints& points,
                            const SpeedGuardConfig& config) {
  if (command.v_mps <= 0.0) return command;
  const double free = free_distance_ahead(pose, points, config.half_width_m);
  const double scale = std::clamp((free - config.stop_m) / (config.slow_m - config.stop_m), 0.0, 1.0);
  return {command.v_mps * scale, command.omega_radps};
}

}  // namespace

DriveCommand guard_speed(const DriveCommand& command, const Pose2& pose, const ScanPoints& points,
                         const SpeedGuardConfig& config) {
  if (const auto creep = reflex(command, pose, points, config)) return *creep;
  return limit_straight(command, pose, points, config);
}

DriveCommand guard_speed_on_arc(const DriveCommand& command, const Pose2& pose, const ScanPoints& points,
                                const SpeedGuardConfig& config) {
  if (const auto creep = reflex(command, pose, points, config)) return *creep;
  if (command.v_mps <= 0.0) return command;
  // Within the clearance of a hit (a gap, a corner) the corners' swing in a sharp turn
  // matters: by the free distance straight ahead, as guard_speed.
  if (nearest_hit_distance(points, pose.position_m()) < config.arc_room_m) return limit_straight(command, pose, points, config);
  // Free along the arc in the body-wide band, less the margin the corridor stops at.
  const geometry::Arc arc{pose.position_m(), pose.yaw_rad, command.omega_radps / command.v_mps, config.slow_m};
  const double room = free_arc_length(points, arc, config.half_width_m) - (config.stop_m - config.half_width_m);
  const double limit = std::sqrt(2.0 * config.brake_mps2 * std::max(0.0, room));
  return {std::min(command.v_mps, limit), command.omega_radps};
}

}  // namespace protean::controllers
