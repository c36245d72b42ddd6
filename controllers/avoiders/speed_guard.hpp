#pragma once
// The last word before a command leaves an avoider: forward speed limited by the free
// distance ahead in a body-wide corridor, so a turn that cuts a corner slows and turns
// instead of touching; and a reflex when an obstacle is already closer than the body
// plus a margin on any side (a corner passed diagonally): creep away from it, turning
// slowly, since an in-place turn would sweep the chassis into it.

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
};

/// The free distance along the robot's heading inside the corridor (max range if free).
double free_distance_ahead(const Pose2& pose, const ScanPoints& points, double half_width_m);

DriveCommand guard_speed(const DriveCommand& command, const Pose2& pose, const ScanPoints& points,
                         const SpeedGuardConfig& config);

}  // namespace protean::controllers
