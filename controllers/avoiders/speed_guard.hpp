#pragma once
// The last word before a command leaves an avoider: forward speed limited by the free
// distance ahead in a body-wide corridor, so a turn that cuts a corner slows and turns
// instead of touching; and a reflex when an obstacle is already closer than the body
// plus a margin on any side (a corner passed diagonally): creep the way with room,
// turning slowly, and only the way the body's corners do not sweep into a hit.

#include "controllers/avoiders/scan_geometry.hpp"
#include "controllers/core/types.hpp"

namespace protean::controllers {

struct SpeedGuardConfig {
  double half_width_m = 0.2;  ///< body half-width plus margin (m)
  double stop_m = 0.2;        ///< free distance (from the centre) at which v drops to 0 (m)
  double slow_m = 0.35;       ///< free distance below which v is scaled down (m)
  double too_close_m = 0.23;  ///< any hit nearer than this (from the centre) triggers the reflex (m)
  double creep_mps = 0.05;    ///< the reflex's speed away from the obstacle (m/s)
  double creep_yaw_rate_radps = 0.4;  ///< the reflex's yaw-rate limit (rad/s)
  /// The body's footprint as a rectangle in the robot frame (x forward from the pose
  /// point), and the point it turns about on the spot (the axle's middle): patrol_bot's.
  double body_front_m = 0.15;
  double body_back_m = 0.15;
  double body_half_width_m = 0.155;
  double turn_centre_x_m = 0.06;
};

/// The guard of an avoider that keeps `clearance_m`: a body-wide corridor (0.7 x the
/// clearance), stopping 2 cm inside the clearance, slowing from 0.1 m beyond it.
SpeedGuardConfig speed_guard_for(double clearance_m);

/// The free distance along the robot's heading inside the corridor (max range if free).
double free_distance_ahead(const Pose2& pose, const ScanPoints& points, double half_width_m);

DriveCommand guard_speed(const DriveCommand& command, const Pose2& pose, const ScanPoints& points,
                         const SpeedGuardConfig& config);

}  // namespace protean::controllers
