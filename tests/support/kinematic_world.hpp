#pragma once
// A world of 2D polygons for controller tests, without physics: an ideal 72-ray range
// sensor (the default's: 360 deg, 0.5 m) and a unicycle that drives the limited command
// exactly. Fast and deterministic, for testing decisions; the physics tests are elsewhere.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "controllers/avoiders/scan_geometry.hpp"
#include "controllers/core/avoider.hpp"
#include "controllers/core/diff_drive_kinematics.hpp"
#include "controllers/geometry/ray_cast.hpp"

namespace protean::test {

using Polygon = std::vector<Eigen::Vector2d>;

/// An axis-aligned box centred at (cx, cy) of size sx x sy.
inline Polygon box(double cx, double cy, double sx, double sy) {
  return {
      {cx - sx / 2, cy - sy / 2}, {cx + sx / 2, cy - sy / 2}, {cx + sx / 2, cy + sy / 2}, {cx - sx / 2, cy + sy / 2}};
}

/// A box centred at (cx, cy) of size sx x sy, turned `yaw_rad` about its centre.
inline Polygon rotated_box(double cx, double cy, double sx, double sy, double yaw_rad) {
  const Eigen::Vector2d centre(cx, cy);
  const Eigen::Vector2d u(std::cos(yaw_rad), std::sin(yaw_rad));
  const Eigen::Vector2d v(-u.y(), u.x());
  Polygon polygon;
  for (const auto& [a, b] : {std::pair{-0.5, -0.5}, std::pair{0.5, -0.5}, std::pair{0.5, 0.5}, std::pair{-0.5, 0.5}}) {
    polygon.push_back(centre + a * sx * u + b * sy * v);
  }
  return polygon;
}

/// The scan an ideal sensor at the robot's centre reads among `polygons`.
inline controllers::RangeScan synthetic_scan(const controllers::Pose2& pose, const std::vector<Polygon>& polygons,
                                             int rays = 72, double max_range_m = 0.5) {
  controllers::RangeScan scan;
  scan.max_range_m = max_range_m;
  for (int i = 0; i < rays; ++i) {
    const double angle = -std::numbers::pi + 2.0 * std::numbers::pi * i / rays;
    const Eigen::Vector2d direction(std::cos(pose.yaw_rad + angle), std::sin(pose.yaw_rad + angle));
    double range = max_range_m;
    for (const auto& polygon : polygons) {
      range = std::min(range,
                       controllers::geometry::ray_polygon_distance(pose.position_m(), direction, polygon, max_range_m));
    }
    scan.angle_rad.push_back(angle);
    scan.range_m.push_back(range);
  }
  return scan;
}

/// That scan as the avoiders see it: hit points in the world frame.
inline controllers::ScanPoints scan_points(const controllers::Pose2& pose, const std::vector<Polygon>& polygons) {
  controllers::ScanPoints points;
  controllers::to_world(pose, synthetic_scan(pose, polygons), points);
  return points;
}

/// The least distance from `p` to the outlines of `polygons` (0 inside one).
inline double distance_to_polygons(const Eigen::Vector2d& p, const std::vector<Polygon>& polygons) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& polygon : polygons) {
    if (controllers::geometry::point_in_polygon(p, polygon)) return 0.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Eigen::Vector2d a = polygon[i];
      const Eigen::Vector2d d = polygon[(i + 1) % polygon.size()] - a;
      const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (p - (a + t * d)).norm());
    }
  }
  return best;
}

struct KinematicOutcome {
  bool reached = false;
  std::optional<controllers::UnreachableGoal> unreachable;
  double t_s = 0.0;
  double min_distance_m = std::numeric_limits<double>::infinity();  ///< robot centre to the polygons
  std::vector<controllers::Pose2> path;                             ///< a pose per control tick
};

/// Drives `avoider` from `start` to `goal_m` among `polygons` at 20 Hz, through the
/// default command limits, until the goal is within 0.15 m, the avoider finds it
/// unreachable, or `max_s` passes. `world_at(t)` may change the polygons over time. The
/// unicycle turns about a point `turn_centre_x_m` ahead of the pose point (the robot's
/// axle; 0: about the pose point).
template <class WorldAt>
KinematicOutcome drive_kinematic(controllers::Avoider& avoider, controllers::Pose2 start, const Eigen::Vector2d& goal_m,
                                 double max_s, WorldAt&& world_at, double turn_centre_x_m = 0.0) {
  constexpr double kDt = 0.05;
  controllers::CommandLimiter limiter({0.25, std::numbers::pi / 2, 0.5, 2 * std::numbers::pi});
  KinematicOutcome outcome;
  controllers::Pose2 pose = start;
  for (double t = 0.0; t < max_s; t += kDt) {
    const std::vector<Polygon>& polygons = world_at(t);
    outcome.t_s = t;
    outcome.path.push_back(pose);
    outcome.min_distance_m = std::min(outcome.min_distance_m, distance_to_polygons(pose.position_m(), polygons));
    if ((pose.position_m() - goal_m).norm() < 0.15) {
      outcome.reached = true;
      return outcome;
    }
    const auto command = limiter.limit(avoider.step(pose, synthetic_scan(pose, polygons), goal_m, t), kDt);
    if ((outcome.unreachable = avoider.unreachable())) return outcome;
    for (int k = 0; k < 10; ++k) {  // exact enough: 5 ms substeps
      const Eigen::Vector2d axle = pose.position_m() + (turn_centre_x_m + command.v_mps * kDt / 10) * pose.heading();
      pose.yaw_rad = controllers::wrap_angle(pose.yaw_rad + command.omega_radps * kDt / 10);
      pose.x_m = axle.x() - turn_centre_x_m * std::cos(pose.yaw_rad);
      pose.y_m = axle.y() - turn_centre_x_m * std::sin(pose.yaw_rad);
    }
  }
  return outcome;
}

inline KinematicOutcome drive_kinematic(controllers::Avoider& avoider, controllers::Pose2 start,
                                        const Eigen::Vector2d& goal_m, double max_s,
                                        const std::vector<Polygon>& polygons, double turn_centre_x_m = 0.0) {
  return drive_kinematic(
      avoider, start, goal_m, max_s, [&](double) -> const std::vector<Polygon>& { return polygons; }, turn_centre_x_m);
}

}  // namespace protean::test
