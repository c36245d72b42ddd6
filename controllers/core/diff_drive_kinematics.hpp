#pragma once
// The (v, omega) <-> wheel-speed mapping of a differential drive, and the command
// limiter that keeps requests within speed and acceleration limits.

#include "controllers/core/types.hpp"

namespace protean::controllers {

struct WheelSpeeds {
  double left_radps = 0.0;
  double right_radps = 0.0;
};

struct DiffDriveGeometry {
  double wheel_radius_m = 0.05;
  double track_width_m = 0.285;  ///< distance between the wheel contact centres
};

/// Wheel angular speeds that realise `command` on an ideal (no-slip) drive.
WheelSpeeds wheel_speeds_for(const DriveCommand& command, const DiffDriveGeometry& geometry);

/// The body command an ideal drive makes from `speeds`.
DriveCommand command_from(const WheelSpeeds& speeds, const DiffDriveGeometry& geometry);

struct CommandLimits {
  double max_speed_mps = 0.25;
  double max_yaw_rate_radps = 1.57;
  double max_accel_mps2 = 0.5;
  double max_yaw_accel_radps2 = 6.28;
};

/// Clamps a requested command to the limits, with accelerations measured against the
/// previous output over `dt_s`. Keeps the previous output as state.
class CommandLimiter {
 public:
  explicit CommandLimiter(CommandLimits limits) : limits_(limits) {}
  DriveCommand limit(const DriveCommand& request, double dt_s);
  const DriveCommand& last() const { return last_; }

 private:
  CommandLimits limits_;
  DriveCommand last_{};
};

}  // namespace protean::controllers
