#pragma once
// The robot as read from its URDF (urdfdom), checked and with the scenario's overrides
// applied. URDFs as ROS ships them are accepted: every link rigidly attached to the root
// (fixed joints, and any joint but the two driven wheels', locked at zero) is merged into
// the chassis, massless frames (base_footprint, imu_link) adding frames only; links that
// reach down to the ground beside the wheels stay separate as casters (their own
// friction). Plain data; the Bullet multibody is built from it.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "controllers/core/body_footprint.hpp"
#include "sim/robot/robot_config.hpp"

namespace protean::sim {

struct ShapeDescription {
  enum class Kind { box, cylinder, sphere, mesh };
  Kind kind = Kind::box;
  Eigen::Vector3d box_size_m{0, 0, 0};        ///< full extents (box)
  double radius_m = 0.0;                      ///< cylinder, sphere
  double length_m = 0.0;                      ///< cylinder, along its z axis
  std::vector<Eigen::Vector3d> vertices_m;    ///< mesh, in the shape frame, scaled (its convex hull collides)
  std::vector<std::array<int, 3>> triangles;  ///< mesh, for drawing
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();  ///< shape frame in the link frame
};

/// The lowest z of `shape` placed at X_CS (shape frame in some upright frame C).
double lowest_point_z(const ShapeDescription& shape, const Eigen::Isometry3d& X_CS);

enum class LinkRole { chassis, left_wheel, right_wheel, caster, other };

struct LinkDescription {
  std::string name;
  std::vector<std::string> merged_links;  ///< URDF links merged into this one (itself first)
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
  /// Moment of inertia about the joint axis through the link frame's origin (kg m^2).
  double axle_inertia_kgm2() const;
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
  /// What the loader did that a user may not expect (links merged, joints locked,
  /// visual meshes not drawn), one sentence each.
  std::vector<std::string> notes;
  double total_mass_kg() const;
  /// The plan view of every collision shape (wheels at zero angle), as the controllers'
  /// footprint: a rectangle about the chassis frame's origin, turning about the axle.
  controllers::BodyFootprint footprint() const;
};

/// The lowest z of any collision shape of `robot` (wheels at zero angle) in the chassis
/// frame: the chassis frame stands -this above a flat floor.
double lowest_point_z(const RobotDescription& robot);

/// Reads `config.urdf_file` and applies the config's overrides (mass, centre of mass,
/// wheel radius, torque and speed limits). Throws ScenarioError naming the file and the
/// link or joint at fault.
RobotDescription load_robot_description(const RobotConfig& config);

/// Same, from URDF text (`origin` names it in errors; relative mesh paths resolve in
/// its folder).
RobotDescription parse_robot_description(const std::string& urdf_xml, const std::string& origin,
                                         const RobotConfig& config);

}  // namespace protean::sim
