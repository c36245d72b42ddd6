#pragma once
// Straight at the goal, no avoidance: turn toward it while driving on, on the spot only
// when it is behind.

#include "controllers/core/avoider.hpp"

namespace protean::controllers {

struct GoToGoalConfig {
  double cruise_speed_mps = 0.25;
  double heading_gain = 2.0;  ///< yaw rate per rad of heading error (1/s)
  double max_yaw_rate_radps = 1.57;
  double turn_in_place_rad = 1.5707963267948966;  ///< above this heading error (the target behind), turn on the spot
  double slow_down_distance_m = 0.3;              ///< approach speed ramps down inside this
  double max_accel_mps2 = 0.5;                    ///< the acceleration limit: what braking can count on (m/s^2)
};

class GoToGoal final : public Avoider {
 public:
  explicit GoToGoal(GoToGoalConfig config) : config_(config) {}
  DriveCommand step(const Pose2& pose, const RangeScan& scan, const Eigen::Vector2d& goal_m, double t_s) override;
  std::string_view mode() const override { return "to_goal"; }

 private:
  GoToGoalConfig config_;
};

/// The motion-to-goal law shared by the avoiders: heading control toward `target_m`.
DriveCommand steer_toward(const Pose2& pose, const Eigen::Vector2d& target_m, const GoToGoalConfig& config,
                          double speed_scale = 1.0);

}  // namespace protean::controllers
