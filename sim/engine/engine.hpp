#pragma once
// The one interface the run loop talks to: the world, the robot in it and its range
// sensor, advanced one fixed step at a time. Two engines stand behind it:
//
//   bullet     the physical robot: a Bullet multibody on wheel torques, friction, slip
//              (sim/engine/bullet_engine.hpp);
//   kinematic  the paper's idealised robot: a unicycle that does exactly what the
//              limited command asks, 2D rays against the obstacles' footprints
//              (sim/engine/kinematic_engine.hpp).
//
// Controllers, the FTO injector, the mission and the metrics only see what this
// interface gives: they never learn which engine runs.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "controllers/core/diff_drive_kinematics.hpp"
#include "controllers/core/types.hpp"
#include "sim/robot/motor_design.hpp"
#include "sim/robot/robot_description.hpp"
#include "sim/robot/robot_state.hpp"

namespace protean::sim {

/// Why an engine cannot go on: a blow-up (the run ends physics_error) or a runaway wheel
/// loop (motor_error).
enum class EngineFaultKind { physics_blow_up, runaway_motor };

struct EngineFault {
  EngineFaultKind kind = EngineFaultKind::physics_blow_up;
  std::string message;
};

/// Another robot of a team as this robot's world holds it: its footprint's corners now.
struct OtherRobot {
  std::array<Eigen::Vector2d, 4> corners_W;
};

class Engine {
 public:
  virtual ~Engine() = default;

  /// The scenario's name for it: "bullet" or "kinematic".
  virtual const char* name() const = 0;

  /// The wheel speeds the command asks for (forward-positive rad/s), in force from the
  /// next step on.
  virtual void set_wheel_targets(const controllers::WheelSpeeds& targets) = 0;
  /// The rate the run loop steps this engine at (Hz): every tick of the run (sensing,
  /// control, trajectory rows, frames) falls on one of its steps.
  virtual std::int64_t step_hz() const = 0;
  /// Advances one step of 1 / step_hz().
  virtual void step() = 0;
  /// The range sensor's scan at the current pose.
  virtual void sense(controllers::RangeScan& scan) = 0;
  virtual double time_s() const = 0;

  virtual controllers::Pose2 pose() const = 0;
  virtual BodyVelocity body_velocity() const = 0;
  /// X_W_chassis (the URDF base_link frame) and each link's, in description order: what
  /// images draw.
  virtual Eigen::Isometry3d chassis_transform() const = 0;
  virtual Eigen::Isometry3d link_transform(int link_index) const = 0;
  /// A driven wheel's state after the last step, or none for an engine without wheels.
  virtual std::optional<WheelState> wheel(WheelSide side) const = 0;
  /// Whether the robot's body touches a real obstacle after the last step.
  virtual bool touches_obstacle() const = 0;
  /// After a step: a state the run must end on (blow-up, runaway motor), or none.
  virtual std::optional<EngineFault> fault() const = 0;
  /// Largest joint pivot mismatch after the last step, or none without joints (m).
  virtual std::optional<double> joint_offset_error_m() const = 0;

  virtual const RobotDescription& description() const = 0;
  /// The wheels' speed-loop gains as designed for this robot, or none for an engine
  /// without motors.
  virtual std::optional<MotorGains> motor_gains() const = 0;
  /// The team's other robots where they are now: obstacles to this robot's rays (at every
  /// height) and body from the next step on, in place of the last ones set.
  virtual void set_other_robots(std::span<const OtherRobot> others) = 0;
  virtual controllers::DiffDriveGeometry drive_geometry() const {
    return {description().wheel_radius_m, description().track_width_m};
  }
};

}  // namespace protean::sim
