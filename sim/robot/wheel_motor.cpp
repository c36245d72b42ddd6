#include "sim/robot/wheel_motor.hpp"

#include <algorithm>
#include <cmath>

namespace protean::sim {

void WheelMotor::set_target(double speed_radps) {
  target_radps_ = std::clamp(speed_radps, -config_.max_speed_radps, config_.max_speed_radps);
}

double WheelMotor::torque(double measured_radps, double dt_s) {
  const double error = target_radps_ - measured_radps;
  const double limit = config_.torque_limit_nm;
  const double candidate_integral = integral_nm_ + config_.ki_nm_per_rad * error * dt_s;
  const double unsaturated = config_.kp_nm_per_radps * error + candidate_integral;
  const double torque = std::clamp(unsaturated, -limit, limit);
  // Conditional integration: keep integrating only while it does not push further into
  // saturation, so the loop recovers at once when traction returns.
  if (unsaturated == torque || (unsaturated > limit && error < 0) || (unsaturated < -limit && error > 0)) {
    integral_nm_ = std::clamp(candidate_integral, -limit, limit);
  }
  last_torque_nm_ = torque;
  const bool far_above =
      std::abs(measured_radps) - std::abs(target_radps_) > std::max(kRunawayExcessRadps, std::abs(target_radps_));
  runaway_s_ = far_above && std::abs(torque) >= limit ? runaway_s_ + dt_s : 0.0;
  return torque;
}

}  // namespace protean::sim
