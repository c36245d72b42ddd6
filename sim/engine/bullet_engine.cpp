#include "sim/engine/bullet_engine.hpp"

#include <cmath>

#include "sim/text/number_format.hpp"

namespace protean::sim {

namespace {

/// `value` rounded to `digits` significant digits.
double round_to(double value, int digits) {
  if (value == 0.0 || !std::isfinite(value)) return value;
  const double scale = std::pow(10.0, digits - 1 - static_cast<int>(std::floor(std::log10(std::abs(value)))));
  return std::round(value * scale) / scale;
}

}  // namespace

BulletEngine::BulletEngine(const Scenario& scenario)
    : world_(scenario),
      physics_hz_(static_cast<double>(scenario.physics.physics_hz)),
      max_speed_mps_(scenario.physics.max_speed_mps),
      runaway_window_s_(scenario.robot.motor.runaway_window_s) {}

void BulletEngine::set_other_robots(std::span<const OtherRobot> others) {
  others_corners_W_.clear();
  for (const auto& other : others) others_corners_W_.push_back(other.corners_W);
  others_.set(others_corners_W_);
}

std::optional<EngineFault> BulletEngine::fault() const {
  const DiffDriveRobot& robot = world_.robot();
  // The run's clock, counted the way the run loop counts it.
  const double t_s = static_cast<double>(world_.physics().steps()) / physics_hz_;
  std::string what;
  if (robot.state_is_invalid(max_speed_mps_, &what)) {
    return EngineFault{EngineFaultKind::physics_blow_up,
                       "physics blow-up at t = " + sim::format_number(t_s) + " s: " + what};
  }
  if (const auto runaway = robot.runaway_wheel(runaway_window_s_)) {
    const WheelState& wheel = robot.wheel(*runaway);
    const auto& description = robot.description();
    const auto& link =
        description.links[*runaway == WheelSide::left ? description.left_wheel : description.right_wheel];
    return EngineFault{
        EngineFaultKind::runaway_motor,
        std::string(*runaway == WheelSide::left ? "left" : "right") + " wheel ('" + link.joint_name +
            "') ran away at t = " + sim::format_number(std::round(t_s * 100) / 100) +
            " s: " + sim::format_number(std::round(wheel.speed_radps * 100) / 100) + " rad/s against a target of " +
            sim::format_number(std::round(wheel.target_radps * 100) / 100) + " rad/s, torque saturated at " +
            sim::format_number(description.torque_limit_nm) + " N m for " + sim::format_number(runaway_window_s_) +
            " s: the speed loop (kp " + sim::format_number(round_to(robot.motor_gains().kp_nm_per_radps, 3)) + ", ki " +
            sim::format_number(round_to(robot.motor_gains().ki_nm_per_rad, 3)) +
            ") cannot hold it: gains too stiff for the wheel (lower robot.motor.bandwidth_hz or the "
            "explicit gains) or too little torque for the robot (robot.motor.torque_limit_nm)"};
  }
  return std::nullopt;
}

}  // namespace protean::sim
