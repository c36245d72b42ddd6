#include "sim/engine/robot_world.hpp"

#include "sim/robot/robot_description.hpp"
#include "sim/world/workspace_walls.hpp"

namespace protean::sim {

RobotWorld::RobotWorld(const Scenario& scenario)
    : physics_(std::make_unique<PhysicsWorld>(scenario.physics, scenario.ground,
                                              solid_obstacles(scenario.workspace, scenario.obstacles))),
      robot_(std::make_unique<DiffDriveRobot>(*physics_, load_robot_description(scenario.robot), scenario.robot)),
      sensor_(std::make_unique<RangeSensor>(scenario.sensor,
                                            static_cast<std::uint64_t>(scenario.seed) ^ kSensorNoiseStream)) {}

void RobotWorld::step() {
  robot_->apply_motor_torques(physics_->dt_s());
  physics_->step();
  robot_->update_after_step();
}

void RobotWorld::step_with_torques(double left_nm, double right_nm) {
  robot_->apply_wheel_torques(left_nm, right_nm);
  physics_->step();
  robot_->update_after_step();
}

void RobotWorld::sense(controllers::RangeScan& scan) {
  sensor_->scan(physics_->bullet(), robot_->chassis_transform(), time_s(), scan);
}

}  // namespace protean::sim
