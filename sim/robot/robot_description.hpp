#pragma once
// The robot as read from its URDF (urdfdom), checked and with the scenario's overrides
// applied: a chassis (the root link), two driven wheels on continuous joints, passive
// casters on fixed joints. Plain data; the Bullet multibody is built from it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "sim/robot/robot_config.hpp"

namespace protean::sim {

struct ShapeDescription {
  enum class Kind { box, cylinder, sphere };
  Kind kind = Kind::box;
  Eigen::Vector3d box_size_m{0, 0, 0};  ///< full extents (box)
  double radius_m = 0.0;                ///< cylinder, sphere
  double length_m = 0.0;                ///< cylinder, along its z axis
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();  ///< shape frame in the link frame
};

enum class LinkRole { chassis, left_wheel, right_wheel, caster, other };

struct LinkDescription {
  std::string name;
  LinkRole role = LinkRole::other;
  double mass_kg = 0.0;
  Eigen::Isometry3d X_LI = Eigen::Isometry3d::Identity();  ///< inertial frame in the link frame
  Eigen::Matrix3d inertia_I = Eigen::Matrix3d::Zero();     ///< about the COM, inertial frame (kg m^2)
  std::vector<ShapeDescription> shapes;
  // Joint to the chassis (unused for the chassis itself).
  std::string joint_name;
  bool revolute = false;                                   ///< false: fixed
  Eigen::Isometry3d X_CJ = Eigen::Isometry3d::Identity();  ///< this link's frame in the chassis frame at zero angle
  Eigen::Vector3d axis_L{0, 1, 0};                         ///< joint axis in this link's frame (unit)
};

struct RobotDescription {
  std::string name;
  std::vector<LinkDescription> links;  ///< links[0] is the chassis
  int left_wheel = -1;
  int right_wheel = -1;
  double wheel_radius_m = 0.0;
  double track_width_m = 0.0;    ///< distance between the wheel centres (m)
  double torque_limit_nm = 0.0;  ///< per wheel
  double max_wheel_speed_radps = 0.0;
  double total_mass_kg() const;
};

/// Reads `config.urdf_file` and applies the config's overrides (mass, centre of mass,
/// wheel radius, torque and speed limits). Throws ScenarioError naming the file and the
/// link or joint at fault.
RobotDescription load_robot_description(const RobotConfig& config);

/// Same, from URDF text (`origin` names it in errors).
RobotDescription parse_robot_description(const std::string& urdf_xml, const std::string& origin,
                                         const RobotConfig& config);

}  // namespace protean::sim
