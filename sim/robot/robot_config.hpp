#pragma once
// How the robot is built and driven: its URDF, start pose, motor and contact settings.
// Optional values left empty are taken from the URDF.

#include <Eigen/Core>
#include <optional>
#include <string>

namespace protean::sim {

struct MotorConfig {
  std::optional<double> torque_limit_nm;        ///< saturation (N m); empty: URDF effort
  std::optional<double> max_wheel_speed_radps;  ///< target clamp (rad/s); empty: URDF velocity
  double kp_nm_per_radps = 0.08;                ///< PI proportional gain (N m per rad/s)
  double ki_nm_per_rad = 1.0;                    ///< PI integral gain (N m per rad)
};

/// Contact coefficients of the robot's parts; the effective coefficient of a contact is
/// the product with the ground's (Bullet's combination rule).
struct RobotContactConfig {
  double wheel_longitudinal_friction = 1.0;  ///< along the rolling direction
  double wheel_lateral_friction = 1.0;       ///< along the axle: decides how a turn slides
  double wheel_rolling_friction = 0.0;
  double caster_friction = 0.02;             ///< passive caster, near frictionless
};

struct RobotConfig {
  std::string urdf_file;                    ///< absolute once resolved
  Eigen::Vector2d start_position_m{1.0, 1.0};
  double start_yaw_deg = 90.0;
  MotorConfig motor;
  RobotContactConfig contact;
  std::optional<double> chassis_mass_kg;    ///< empty: URDF mass
  Eigen::Vector3d chassis_com_offset_m{0.0, 0.0, 0.0};  ///< added to the URDF inertial origin
  std::optional<double> wheel_radius_m;     ///< empty: URDF cylinder radius
};

}  // namespace protean::sim
