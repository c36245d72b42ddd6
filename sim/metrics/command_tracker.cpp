#include "sim/metrics/command_tracker.hpp"

#include <cmath>

namespace protean::sim::metrics {

void CommandTracker::advance(const controllers::Pose2& real, const controllers::DriveCommand& command, double dt_s) {
  if (!started_) {
    kinematic_ = real;
    started_ = true;
    return;
  }
  // A constant (v, omega) over dt is an exact arc (a line when omega is 0).
  const double v = command.v_mps, w = command.omega_radps;
  const double yaw = kinematic_.yaw_rad;
  if (std::abs(w) < 1e-9) {
    kinematic_.x_m += v * dt_s * std::cos(yaw);
    kinematic_.y_m += v * dt_s * std::sin(yaw);
  } else {
    kinematic_.x_m += v / w * (std::sin(yaw + w * dt_s) - std::sin(yaw));
    kinematic_.y_m -= v / w * (std::cos(yaw + w * dt_s) - std::cos(yaw));
  }
  kinematic_.yaw_rad = yaw + w * dt_s;
  current_error_m_ = std::hypot(kinematic_.x_m - real.x_m, kinematic_.y_m - real.y_m);
  in_window_s_ += dt_s;
  if (in_window_s_ >= window_s_ - 1e-9) {
    window_errors_m_.push_back(current_error_m_);
    kinematic_ = real;
    in_window_s_ = 0.0;
  }
}

}  // namespace protean::sim::metrics
