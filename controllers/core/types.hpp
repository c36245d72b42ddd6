#pragma once
// What a controller sees and says: a pose, a range scan, a drive command. Plain data in
// SI units; the simulator fills them, the controllers never see the physics engine.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace protean::controllers {

/// Planar pose of the robot's chassis in the world frame.
struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;  ///< heading, 0 along +x, counter-clockwise positive

  Eigen::Vector2d position_m() const { return {x_m, y_m}; }
  Eigen::Vector2d heading() const;  ///< unit vector along the robot's x axis
};

/// One sweep of the range sensor. Angles are in the robot frame (0 ahead, + to the left).
struct RangeScan {
  double t_s = 0.0;
  double max_range_m = 0.5;
  double min_range_m = 0.02;
  Eigen::Vector2d origin_R{0.0, 0.0};  ///< sensor origin in the robot frame (m)
  double mount_yaw_rad = 0.0;          ///< sensor x axis relative to the robot's
  std::vector<double> angle_rad;       ///< ray directions in the robot frame
  std::vector<double> range_m;         ///< measured range; max_range_m where nothing is hit

  bool hit(std::size_t i) const { return range_m[i] < max_range_m; }
};

/// Where the sensor of `scan` is in the world, the robot at `pose`.
Eigen::Vector2d sensor_origin_W(const Pose2& pose, const RangeScan& scan);

/// Body-frame velocity command of a differential-drive robot.
struct DriveCommand {
  double v_mps = 0.0;        ///< forward speed
  double omega_radps = 0.0;  ///< yaw rate, counter-clockwise positive
};

/// Wrap an angle to (-pi, pi].
double wrap_angle(double angle_rad);

}  // namespace protean::controllers
