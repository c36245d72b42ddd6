#pragma once
// How the robot is built and driven: its URDF, start pose, motor and contact settings.
// Optional values left empty are taken from the URDF.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace protean::sim {

/// The wheel speed loops. By default their gains follow from `bandwidth_hz`, the wheel's
/// inertia and the physics step (sim/robot/motor_design.hpp); explicit gains replace
/// that, and are refused when the discrete loop would be unstable.
struct MotorConfig {
  std::optional<double> torque_limit_nm;        ///< saturation (N m); empty: URDF effort
  std::optional<double> max_wheel_speed_radps;  ///< target clamp (rad/s); empty: URDF velocity
  double bandwidth_hz = 2.5;                    ///< speed-loop crossover with the wheel on the ground (Hz)
  std::optional<double> kp_nm_per_radps;        ///< PI proportional gain (N m per rad/s); empty: designed
  std::optional<double> ki_nm_per_rad;          ///< PI integral gain (N m per rad); empty: designed
  double runaway_window_s = 0.5;  ///< a wheel far above its target this long, torque saturated: motor_error
};

/// Contact coefficients of the robot's parts; the effective coefficient of a contact is
/// the product with the ground's (Bullet's combination rule).
struct RobotContactConfig {
  double wheel_longitudinal_friction = 1.0;  ///< along the rolling direction
  double wheel_lateral_friction = 1.0;       ///< along the axle: decides how a turn slides
  double wheel_rolling_friction = 0.0;
  double caster_friction = 0.02;  ///< passive caster, near frictionless
};

struct RobotConfig {
  std::string urdf_file;  ///< absolute once resolved
  Eigen::Vector2d start_position_m{1.0, 1.0};
  double start_yaw_deg = 90.0;
  MotorConfig motor;
  RobotContactConfig contact;
  std::optional<double> chassis_mass_kg;                ///< empty: URDF mass
  Eigen::Vector3d chassis_com_offset_m{0.0, 0.0, 0.0};  ///< added to the URDF inertial origin
  std::optional<double> wheel_radius_m;                 ///< empty: URDF cylinder radius
  std::string left_wheel_joint;                         ///< empty: found by joint type and axle direction
  std::string right_wheel_joint;
  std::vector<std::string> package_paths;  ///< folders that package:// mesh URIs resolve in
};

}  // namespace protean::sim
