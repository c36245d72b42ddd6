#include "controllers/core/diff_drive_kinematics.hpp"

#include <algorithm>

namespace protean::controllers {

WheelSpeeds wheel_speeds_for(const DriveCommand& command, const DiffDriveGeometry& geometry) {
  const double half_track = 0.5 * geometry.track_width_m;
  return {(command.v_mps - command.omega_radps * half_track) / geometry.wheel_radius_m,
          (command.v_mps + command.omega_radps * half_track) / geometry.wheel_radius_m};
}

DriveCommand command_from(const WheelSpeeds& speeds, const DiffDriveGeometry& geometry) {
  const double left_mps = speeds.left_radps * geometry.wheel_radius_m;
  const double right_mps = speeds.right_radps * geometry.wheel_radius_m;
  return {0.5 * (left_mps + right_mps), (right_mps - left_mps) / geometry.track_width_m};
}

DriveCommand CommandLimiter::limit(const DriveCommand& request, double dt_s) {
  const double v = std::clamp(request.v_mps, -limits_.max_speed_mps, limits_.max_speed_mps);
  const double w = std::clamp(request.omega_radps, -limits_.max_yaw_rate_radps, limits_.max_yaw_rate_radps);
  const double dv = limits_.max_accel_mps2 * dt_s;
  const double dw = limits_.max_yaw_accel_radps2 * dt_s;
  last_.v_mps = std::clamp(v, last_.v_mps - dv, last_.v_mps + dv);
  last_.omega_radps = std::clamp(w, last_.omega_radps - dw, last_.omega_radps + dw);
  return last_;
}

}  // namespace protean::controllers
