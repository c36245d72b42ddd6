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
  // Closed loop on a wheel against a constant load: I dw/dt = torque - load, at 240 Hz.
  auto final_error = [](double ki) {
    constexpr double kInertia = 2.5e-4;  // kg m^2: a patrol_bot wheel
    constexpr double kLoad = 0.05;       // N m: rolling resistance, a slope
    constexpr double kDt = 1.0 / 240.0;
    WheelMotor motor({0.08, ki, 0.5, 20.0});
    motor.set_target(5.0);
    double speed = 0.0;
    for (int i = 0; i < 240 * 5; ++i) speed += (motor.torque(speed, kDt) - kLoad) / kInertia * kDt;
    return 5.0 - speed;
  };
  // Proportional alone leaves the error that makes the torque for the load: 0.05 / 0.08.
  CHECK(final_error(0.0) == Approx(0.05 / 0.08).epsilon(0.01));
  // With the integral it goes.
  CHECK(std::abs(final_error(1.0)) < 1e-3);
}
