#pragma once
// The paper's idealised robot: a unicycle that does exactly what the limited command
// asks, with an ideal range sensor, in the same scenario.
//
// * Motion: the wheel speed targets (clamped to the wheels' top speed, as the motors
//   clamp them) give (v, omega) by the drive geometry; the middle of the axle moves on
//   the exact arc of constant (v, omega) each step, and the pose point (the chassis
//   frame) is carried rigidly with it. No acceleration beyond the command limiter's, no
//   motor lag, no slip: the same limiter as the Bullet robot's, upstream.
// * Steps: the motion is exact over any step, so the engine steps only where the run
//   looks at it: at the least rate that sensing, control, trajectory rows and frames all
//   fall on (20 Hz for the shipped scenarios), not at physics.physics_hz.
// * Body: the plan-view rectangle of the URDF's collision shapes (the footprint the
//   controllers use). It touches an obstacle when, at any moment of a step, it overlaps
//   an obstacle's outline (or comes within kTouchM of it): the footprint is swept along
//   the step's arc by conservative advancement (the distance to the nearest outline,
//   over the fastest a footprint corner moves, is time the body surely stays clear), so
//   no touch between steps is missed. The touch is counted as a collision, and the robot
//   drives on through it.
// * Sensor: the same rays (count, field, mount, ranges, seeded noise on hits) cast in
//   2D against the obstacles' outlines at the sensor's height (FootprintWorld).
// * A team's other robots (set_other_robots): their footprints, set once a tick where
//   they stand, are outlines like the obstacles' (at every height) for the rays and the
//   swept body. They move about 1 cm a tick at cruise speed, far less than a body, so a
//   touch between two robots is not missed between ticks.
// * No wheels, no joints: the wheel states are empty, as are the trajectory columns
//   that need them.

#include <array>
#include <vector>

#include "sim/engine/engine.hpp"
#include "sim/engine/footprint_world.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/sensor/scan_frame.hpp"

namespace protean::sim {

class KinematicEngine final : public Engine {
 public:
  explicit KinematicEngine(const Scenario& scenario);

  /// Within this of an outline, a footprint counts as touching it (m).
  static constexpr double kTouchM = 1e-6;

  const char* name() const override { return "kinematic"; }
  void set_wheel_targets(const controllers::WheelSpeeds& targets) override;
  std::int64_t step_hz() const override { return step_hz_; }
  void step() override;
  void sense(controllers::RangeScan& scan) override;
  double time_s() const override { return static_cast<double>(steps_) / static_cast<double>(step_hz_); }

  controllers::Pose2 pose() const override;
  BodyVelocity body_velocity() const override;
  Eigen::Isometry3d chassis_transform() const override;
  Eigen::Isometry3d link_transform(int link_index) const override;
  std::optional<WheelState> wheel(WheelSide) const override { return std::nullopt; }
  bool touches_obstacle() const override { return touching_; }
  std::optional<EngineFault> fault() const override { return std::nullopt; }
  std::optional<double> joint_offset_error_m() const override { return std::nullopt; }
  const RobotDescription& description() const override { return description_; }
  std::optional<MotorGains> motor_gains() const override { return std::nullopt; }
  void set_other_robots(std::span<const OtherRobot> others) override;

 private:
  /// The footprint's corners with the axle's middle at `axle_m` and heading `yaw_rad`.
  std::array<Eigen::Vector2d, 4> body_outline(const Eigen::Vector2d& axle_m, double yaw_rad) const;
  /// Whether the body touches an outline at any moment of the next `dt_s` at the command
  /// in force, from where it is now.
  bool touches_during(double dt_s) const;

  RobotDescription description_;
  controllers::BodyFootprint footprint_;
  RangeSensorConfig sensor_;
  std::vector<double> ray_angles_rad_;       ///< in the robot frame (the mount's yaw included)
  std::vector<Eigen::Vector2d> ray_dirs_R_;  ///< their unit directions
  std::vector<Eigen::Vector2d> ray_dirs_W_;  ///< scratch of sense: the directions in the world frame
  std::vector<double> ray_ranges_m_;         ///< scratch of sense: the ranges cast
  FootprintWorld world_;
  std::int64_t step_hz_;
  double chassis_height_m_;  ///< the chassis frame's height when every wheel touches the ground
  double reach_m_;           ///< the farthest footprint corner from the axle's middle
  std::int64_t steps_ = 0;
  // The axle's middle and the heading; the command in force.
  Eigen::Vector2d axle_m_{0.0, 0.0};
  double yaw_rad_ = 0.0;
  controllers::DriveCommand command_;
  bool touching_ = false;
  RangeNoise noise_;
  std::vector<FootprintWorld::Mover> others_;  ///< kept for their storage between ticks
};

}  // namespace protean::sim
