#include "sim/robot/wheel_motor.hpp"

#include <catch2/catch.hpp>

using namespace protean::sim;

TEST_CASE("the PI motor saturates and does not wind up", "[sim][motor]") {
  WheelMotor motor({0.1, 1.0, 0.3, 20.0});
  motor.set_target(50.0);
  CHECK(motor.target_radps() == 20.0);
  for (int i = 0; i < 1000; ++i) CHECK(motor.torque(0.0, 0.01) == 0.3);  // stalled: saturated
  // Traction returns at the target speed: the torque leaves saturation at once.
  CHECK(motor.torque(20.0, 0.01) < 0.3);
}

TEST_CASE("the PI motor removes a steady error with its integral", "[sim][motor]") {
  WheelMotor motor({0.1, 1.0, 1.0, 20.0});
  motor.set_target(5.0);
  double torque = 0.0;
  for (int i = 0; i < 100; ++i) torque = motor.torque(4.9, 0.01);
  CHECK(torque == Approx(0.1 * 0.1 + 1.0 * 0.1 * 1.0));
}
