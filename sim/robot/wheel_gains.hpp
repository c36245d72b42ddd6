#pragma once
// The wheel speed loop of a described robot: gains designed for its wheels at a physics
// step (motor_design.hpp), and the motor settings they make with its limits.

#include "sim/robot/motor_design.hpp"
#include "sim/robot/robot_config.hpp"
#include "sim/robot/robot_description.hpp"
#include "sim/robot/wheel_motor.hpp"

namespace protean::sim {

/// The speed loop's gains for this robot at this physics step: designed from the
/// bandwidth, or the scenario's, which are refused (ScenarioError) where a slipping
/// wheel would make the discrete loop unstable. Both wheels get the gains of the one
/// whose loop is tighter.
MotorGains design_wheel_gains(const RobotDescription& robot, const RobotConfig& config, double dt_s);

/// The motor of each wheel: these gains, the robot's torque and speed limits.
WheelMotorConfig wheel_motor_config(const RobotDescription& robot, const MotorGains& gains);

}  // namespace protean::sim
