#include "sim/robot/motor_design.hpp"

#include <algorithm>
#include <numbers>

namespace protean::sim {

MotorGains design_motor_gains(double bandwidth_hz, std::optional<double> kp_nm_per_radps,
                              std::optional<double> ki_nm_per_rad, const WheelInertia& wheel, double dt_s) {
  MotorGains gains;
  if (kp_nm_per_radps) {
    gains.kp_nm_per_radps = *kp_nm_per_radps;
  } else {
    const double wanted = wheel.loaded_kgm2 * 2.0 * std::numbers::pi * bandwidth_hz;
    const double slipping_limit = wheel.axle_kgm2 / dt_s;
    gains.kp_nm_per_radps = std::min(wanted, slipping_limit);
    gains.lowered = wanted > slipping_limit;
  }
  const double crossover_radps = gains.kp_nm_per_radps / wheel.loaded_kgm2;
  gains.crossover_hz = crossover_radps / (2.0 * std::numbers::pi);
  gains.ki_nm_per_rad = ki_nm_per_rad ? *ki_nm_per_rad : gains.kp_nm_per_radps * crossover_radps / 2.0;
  return gains;
}

double max_stable_kp(double ki_nm_per_rad, double axle_kgm2, double dt_s) {
  const double b = ki_nm_per_rad * dt_s * dt_s / axle_kgm2;
  return (2.0 - 0.5 * b) * axle_kgm2 / dt_s;
}

bool speed_loop_stable(double kp_nm_per_radps, double ki_nm_per_rad, double axle_kgm2, double dt_s) {
  return kp_nm_per_radps > 0.0 && ki_nm_per_rad >= 0.0 &&
         kp_nm_per_radps < max_stable_kp(ki_nm_per_rad, axle_kgm2, dt_s);
}

}  // namespace protean::sim
