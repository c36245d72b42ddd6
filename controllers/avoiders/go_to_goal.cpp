#include "controllers/avoiders/go_to_goal.hpp"

#include <algorithm>
#include <cmath>

namespace protean::controllers {

DriveCommand steer_toward(const Pose2& pose, const Eigen::Vector2d& target_m, const GoToGoalConfig& config,
                          double speed_scale) {
  const Eigen::Vector2d to_target = target_m - pose.position_m();
  const double distance_m = to_target.norm();
  const double error_rad = wrap_angle(std::atan2(to_target.y(), to_target.x()) - pose.yaw_rad);
  DriveCommand command;
  command.omega_radps = std::clamp(config.heading_gain * error_rad, -config.max_yaw_rate_radps,
                                   config.max_yaw_rate_radps);
  if (std::abs(error_rad) < config.turn_in_place_rad) {
    // Slow down while the heading error is large and when the target is close.
    const double alignment = std::cos(error_rad);
    const double approach = std::clamp(distance_m / config.slow_down_distance_m, 0.2, 1.0);
    command.v_mps = config.cruise_speed_mps * speed_scale * alignment * alignment * approach;
  }
  return command;
}

DriveCommand GoToGoal::step(const Pose2& pose, const RangeScan&, const Eigen::Vector2d& goal_m, double) {
  return steer_toward(pose, goal_m, config_);
}

}  // namespace protean::controllers
