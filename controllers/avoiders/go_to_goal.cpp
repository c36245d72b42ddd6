#include "controllers/avoiders/go_to_goal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace protean::controllers {

DriveCommand steer_toward(const Pose2& pose, const Eigen::Vector2d& target_m, const GoToGoalConfig& config,
                          double speed_scale) {
  const Eigen::Vector2d to_target = target_m - pose.position_m();
  const double distance_m = to_target.norm();
  const double error_rad = wrap_angle(std::atan2(to_target.y(), to_target.x()) - pose.yaw_rad);
  DriveCommand command;
  command.omega_radps =
      std::clamp(config.heading_gain * error_rad, -config.max_yaw_rate_radps, config.max_yaw_rate_radps);
  if (std::abs(error_rad) < config.turn_in_place_rad) {
    // Turn while driving: the forward arc through the target (tangent to the heading) has
    // radius d / (2 sin|e|); at up to the cruise speed the robot can drive it as long as
    // its turn rate allows, v <= omega_max R. Only a target behind is turned to on the spot.
    const double sine = std::abs(std::sin(error_rad));
    const double arc_speed =
        sine > 1e-9 ? config.max_yaw_rate_radps * distance_m / (2.0 * sine) : std::numeric_limits<double>::infinity();
    const double approach = std::clamp(distance_m / config.slow_down_distance_m, 0.2, 1.0);
    command.v_mps = std::min(config.cruise_speed_mps * speed_scale * approach, arc_speed);
  }
  return command;
}

DriveCommand GoToGoal::step(const Pose2& pose, const RangeScan&, const Eigen::Vector2d& goal_m, double) {
  return steer_toward(pose, goal_m, config_);
}

}  // namespace protean::controllers
