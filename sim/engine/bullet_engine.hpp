#pragma once
// The physical engine: the Bullet world, the multibody robot on its wheel motors and
// the ray-cast sensor (RobotWorld), behind the engine interface. A team's other robots
// stand in its world as boxes over their footprints (OtherRobotBodies).

#include <array>
#include <memory>
#include <vector>

#include "sim/engine/engine.hpp"
#include "sim/engine/robot_world.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/world/other_robot_bodies.hpp"

namespace protean::sim {

class BulletEngine final : public Engine {
 public:
  explicit BulletEngine(const Scenario& scenario);

  const char* name() const override { return "bullet"; }
  void set_wheel_targets(const controllers::WheelSpeeds& targets) override {
    world_.robot().set_wheel_targets(targets);
  }
  /// Bullet steps at the scenario's physics rate.
  std::int64_t step_hz() const override { return static_cast<std::int64_t>(physics_hz_); }
  void step() override { world_.step(); }
  void sense(controllers::RangeScan& scan) override { world_.sense(scan); }
  double time_s() const override { return world_.time_s(); }

  controllers::Pose2 pose() const override { return world_.robot().pose(); }
  BodyVelocity body_velocity() const override { return world_.robot().body_velocity(); }
  Eigen::Isometry3d chassis_transform() const override { return world_.robot().chassis_transform(); }
  Eigen::Isometry3d link_transform(int link_index) const override { return world_.robot().link_transform(link_index); }
  std::optional<WheelState> wheel(WheelSide side) const override { return world_.robot().wheel(side); }
  bool touches_obstacle() const override { return world_.physics().contacts().robot_touches_obstacle(); }
  std::optional<EngineFault> fault() const override;
  std::optional<double> joint_offset_error_m() const override { return world_.robot().joint_offset_error_m(); }
  const RobotDescription& description() const override { return world_.robot().description(); }
  std::optional<MotorGains> motor_gains() const override { return world_.robot().motor_gains(); }
  void set_other_robots(std::span<const OtherRobot> others) override;

 private:
  RobotWorld world_;
  OtherRobotBodies others_{world_.physics()};                     ///< after world_: out of its world before it goes
  std::vector<std::array<Eigen::Vector2d, 4>> others_corners_W_;  ///< scratch, kept for its storage
  double physics_hz_;
  double max_speed_mps_;
  double runaway_window_s_;
};

}  // namespace protean::sim
