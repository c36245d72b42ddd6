#include "sim/robot/wheel_gains.hpp"

#include <cmath>
#include <string>

#include "sim/text/number_format.hpp"
#include "sim/text/scenario_error.hpp"

namespace protean::sim {

namespace {

std::string three_digits(double value) { return sim::format_significant(value, 3); }

}  // namespace

MotorGains design_wheel_gains(const RobotDescription& robot, const RobotConfig& config, double dt_s) {
  const MotorConfig& motor = config.motor;
  MotorGains gains;
  for (const int index : {robot.left_wheel, robot.right_wheel}) {
    const LinkDescription& wheel = robot.links[index];
    WheelInertia inertia;
    inertia.axle_kgm2 = wheel.axle_inertia_kgm2();
    inertia.loaded_kgm2 = inertia.axle_kgm2 + 0.5 * robot.total_mass_kg() * robot.wheel_radius_m * robot.wheel_radius_m;
    const MotorGains side =
        design_motor_gains(motor.bandwidth_hz, motor.kp_nm_per_radps, motor.ki_nm_per_rad, inertia, dt_s);
    if (!speed_loop_stable(side.kp_nm_per_radps, side.ki_nm_per_rad, inertia.axle_kgm2, dt_s)) {
      const bool kp_given = motor.kp_nm_per_radps.has_value();
      const double limit = max_stable_kp(side.ki_nm_per_rad, inertia.axle_kgm2, dt_s);
      const std::string hint = limit > 0.0 ? "; with this ki, kp below " + three_digits(limit) : "";
      throw sim::ScenarioError(
          {config.urdf_file, 0, 0}, kp_given ? "robot.motor.kp_nm_per_radps" : "robot.motor.ki_nm_per_rad",
          "wheel-loop gains stable when wheel '" + wheel.name + "' slips: kp dt / J < 2 - ki dt^2 / (2 J) with J = " +
              three_digits(inertia.axle_kgm2) + " kg m^2 (its axle inertia) and dt = 1/" +
              three_digits(std::round(1.0 / dt_s)) + " s" + hint + " (docs/physics.md, \"Motor gains\")",
          "kp " + three_digits(side.kp_nm_per_radps) + " N m s/rad, ki " + three_digits(side.ki_nm_per_rad) +
              " N m/rad (kp dt / J = " + three_digits(side.kp_nm_per_radps * dt_s / inertia.axle_kgm2) + ")");
    }
    // Both wheels get the gains of the one whose loop is tighter (they are twins in any
    // robot that drives straight).
    if (gains.kp_nm_per_radps == 0.0 || side.kp_nm_per_radps < gains.kp_nm_per_radps) gains = side;
  }
  return gains;
}

WheelMotorConfig wheel_motor_config(const RobotDescription& robot, const MotorGains& gains) {
  WheelMotorConfig motor;
  motor.kp_nm_per_radps = gains.kp_nm_per_radps;
  motor.ki_nm_per_rad = gains.ki_nm_per_rad;
  motor.torque_limit_nm = robot.torque_limit_nm;
  motor.max_speed_radps = robot.max_wheel_speed_radps;
  return motor;
}

}  // namespace protean::sim
