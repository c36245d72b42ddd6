#pragma once
// Following an obstacle's boundary at a set distance, obstacle on a chosen side: the
// shared behaviour of TangentBug, Bug0 and Bug2.

#include <optional>

#include "controllers/avoiders/go_to_goal.hpp"
#include "controllers/avoiders/scan_geometry.hpp"

namespace protean::controllers {

struct BoundaryFollowerConfig {
  double clearance_m = 0.3;   ///< distance kept from the boundary (from the robot's centre)
  double follow_gain = 2.0;   ///< heading correction per metre of distance error (rad/m)
  GoToGoalConfig steering;    ///< speed and yaw-rate law
  double body_radius_m() const { return kBodyShare * clearance_m; }
  /// Share of the clearance the robot's body takes (the rest is margin).
  static constexpr double kBodyShare = 0.7;
};

class BoundaryFollower {
 public:
  explicit BoundaryFollower(BoundaryFollowerConfig config) : config_(config) {}

  /// A command that keeps the nearest sensed boundary on `obstacle_side` (+1 left,
  /// -1 right) at the clearance; empty when nothing is sensed on that side (the
  /// obstacle is gone, e.g. an FTO that vanished). The heading is the boundary's
  /// tangent (corrected toward the clearance), turned away from the obstacle until a
  /// body-wide corridor ahead is free: in a concave corner it turns out of the corner.
  std::optional<DriveCommand> step(const Pose2& pose, const ScanPoints& points, int obstacle_side) const;

 private:
  BoundaryFollowerConfig config_;
};

}  // namespace protean::controllers
