#pragma once
// The robot in the Bullet world: a btMultiBody built from its RobotDescription (reduced
// coordinates, so joints cannot drift apart; links fixed to the chassis, its casters,
// are part of its base), moved only by the wheel motors' torques (applied to the wheel
// joints, reaction on the chassis) and by contact forces.

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "controllers/core/diff_drive_kinematics.hpp"
#include "controllers/core/types.hpp"
#include "sim/robot/motor_design.hpp"
#include "sim/robot/robot_config.hpp"
#include "sim/robot/robot_description.hpp"
#include "sim/robot/robot_state.hpp"
#include "sim/robot/wheel_motor.hpp"
#include "sim/world/physics_world.hpp"

namespace protean::sim {

class DiffDriveRobot {
 public:
  DiffDriveRobot(PhysicsWorld& world, RobotDescription description, const RobotConfig& config);
  ~DiffDriveRobot();
  DiffDriveRobot(const DiffDriveRobot&) = delete;
  DiffDriveRobot& operator=(const DiffDriveRobot&) = delete;

  /// Motor speed targets (forward-positive rad/s), clamped to the motor limit.
  void set_wheel_targets(const controllers::WheelSpeeds& targets);
  /// Runs both motors' PI loops and applies their torques; call once before each step.
  void apply_motor_torques(double dt_s);
  /// Bypasses the PI loops: a constant torque on each wheel (forward-positive), clamped
  /// to the torque limit. Used by tests and the bare-physics benchmark.
  void apply_wheel_torques(double left_nm, double right_nm);
  /// Updates the wheel states from the new physics state; call once after each step.
  void update_after_step();

  controllers::Pose2 pose() const;                         ///< chassis link frame, projected to the plane
  Eigen::Isometry3d chassis_transform() const;             ///< X_W_chassis (URDF base_link frame)
  Eigen::Isometry3d link_transform(int link_index) const;  ///< X_W_link, description order
  BodyVelocity body_velocity() const;
  const WheelState& wheel(WheelSide side) const { return wheels_[static_cast<int>(side)]; }
  /// What the contact solver saw of a link's ground contact in the last step (its one
  /// point, for a wheel or caster), description order.
  const ColliderContact& ground_contact(int link_index) const;
  /// Largest distance between a joint's pivot as placed by the chassis and by the child
  /// link: zero up to rounding for a consistent multibody (m).
  double joint_offset_error_m() const;
  /// Non-finite state, a body faster than `max_speed_mps`, or the chassis far from the ground.
  bool state_is_invalid(double max_speed_mps, std::string* what) const;

  const RobotDescription& description() const { return description_; }
  controllers::DiffDriveGeometry drive_geometry() const;
  bool owns(const btCollisionObject* object) const;
  double max_wheel_speed_radps() const { return description_.max_wheel_speed_radps; }
  /// The wheel speed loops' gains in force (designed or the scenario's).
  const MotorGains& motor_gains() const { return gains_; }
  /// A wheel whose speed loop has run away (far above its target, torque saturated)
  /// for at least `window_s`, or none.
  std::optional<WheelSide> runaway_wheel(double window_s) const;

 private:
  /// The chassis's pose as of a world step.
  struct Chassis {
    std::int64_t step = -1;  ///< the world's step count it was worked out at
    Eigen::Isometry3d X_W_C = Eigen::Isometry3d::Identity();
    controllers::Pose2 pose;
  };
  const Chassis& chassis() const;
  mutable Chassis chassis_;

  /// Where a description link is in the multibody: a jointed link (a wheel) is a Bullet
  /// link with its own collider; a link fixed to the chassis is part of the base.
  struct LinkFrames {
    Eigen::Isometry3d X_LB = Eigen::Isometry3d::Identity();  ///< its Bullet body's (COM, principal) frame in link frame
    Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();  ///< its inverse
    int collider = 0;                                        ///< index into colliders_ (0: the base's)
    int bullet_link = -1;                                    ///< Bullet link index; -1: part of the base
    btVector3 pivot_in_parent_B{0, 0, 0};                    ///< jointed links only
    btVector3 pivot_to_com_B{0, 0, 0};                       ///< jointed links only
  };

  double joint_speed(int link_index) const;
  Eigen::Vector3d point_velocity_W(const Eigen::Vector3d& p_W) const;

  PhysicsWorld& world_;
  RobotDescription description_;
  std::vector<LinkFrames> frames_;  ///< description order
  std::unique_ptr<btMultiBody> body_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  MotorGains gains_;
  std::array<WheelMotor, 2> motors_;
  std::array<WheelState, 2> wheels_{};
  std::array<double, 2> spin_sign_{1.0, 1.0};  ///< joint velocity sign that rolls forward
  std::array<Eigen::Vector3d, 2> axle_C_;      ///< each driven wheel's axle in the chassis frame
};

}  // namespace protean::sim
