#include "sim/robot/wheel_motor.hpp"

#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "sim/robot/motor_design.hpp"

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

namespace {

/// The largest |error| over the last of `steps` steps of the PI loop on a free wheel of
/// inertia `inertia` (no ground: the plant a slipping wheel is), from a 1 rad/s step.
double free_wheel_error(double kp, double ki, double inertia, int steps) {
  constexpr double kDt = 1.0 / 240.0;
  WheelMotor motor({kp, ki, 1e9, 1e9});
  motor.set_target(1.0);
  double speed = 0.0;
  double worst = 0.0;
  for (int i = 0; i < steps; ++i) {
    speed += motor.torque(speed, kDt) / inertia * kDt;
    if (i >= steps - 50) worst = std::max(worst, std::abs(1.0 - speed));
  }
  return worst;
}

}  // namespace

TEST_CASE("the stability bound is where the discrete loop on a slipping wheel turns unstable", "[sim][motor]") {
  constexpr double kDt = 1.0 / 240.0;
  for (const double inertia : {2.5e-4, 1.55e-5}) {
    for (const double ki_share : {0.0, 0.5}) {
      // ki as a share of what would by itself make the loop unstable (b = 4).
      const double ki = ki_share * 4.0 * inertia / (kDt * kDt) / 10.0;
      const double limit = max_stable_kp(ki, inertia, kDt);
      INFO("inertia " << inertia << ", ki " << ki << ", kp limit " << limit);
      CHECK(speed_loop_stable(0.97 * limit, ki, inertia, kDt));
      CHECK_FALSE(speed_loop_stable(1.03 * limit, ki, inertia, kDt));
      CHECK(free_wheel_error(0.97 * limit, ki, inertia, 4000) < 1e-3);
      CHECK(free_wheel_error(1.03 * limit, ki, inertia, 4000) > 1.0);
    }
  }
}

TEST_CASE("designed gains: the bandwidth on the ground, never more than a slipping wheel allows", "[sim][motor]") {
  constexpr double kDt = 1.0 / 240.0;
  // patrol_bot: the 2.5 Hz design holds (kp = J_loaded 2 pi f is below J_wheel / dt).
  const WheelInertia patrol{2.5e-4, 2.5e-4 + 0.5 * 2.45 * 0.05 * 0.05};
  const MotorGains p = design_motor_gains(2.5, std::nullopt, std::nullopt, patrol, kDt);
  CHECK_FALSE(p.lowered);
  CHECK(p.kp_nm_per_radps == Approx(patrol.loaded_kgm2 * 2.0 * M_PI * 2.5));
  CHECK(p.crossover_hz == Approx(2.5));
  CHECK(p.ki_nm_per_rad == Approx(p.kp_nm_per_radps * 2.0 * M_PI * 2.5 / 2.0));
  // burger_bot's 16x lighter wheel: lowered to J_wheel / dt, where a slipping wheel
  // reaches its target in one step without overshoot.
  const WheelInertia burger{1.5518e-5, 1.5518e-5 + 0.5 * 1.002 * 0.033 * 0.033};
  const MotorGains b = design_motor_gains(2.5, std::nullopt, std::nullopt, burger, kDt);
  CHECK(b.lowered);
  CHECK(b.kp_nm_per_radps == Approx(burger.axle_kgm2 / kDt));
  CHECK(b.crossover_hz < 2.5);
  CHECK(speed_loop_stable(b.kp_nm_per_radps, b.ki_nm_per_rad, burger.axle_kgm2, kDt));
  WheelMotor motor({b.kp_nm_per_radps, 0.0, 1e9, 1e9});
  motor.set_target(2.0);
  CHECK(0.0 + motor.torque(0.0, kDt) / burger.axle_kgm2 * kDt == Approx(2.0));
  // An explicit gain replaces its designed value; a missing ki follows from it.
  const MotorGains e = design_motor_gains(2.5, 0.01, std::nullopt, patrol, kDt);
  CHECK(e.kp_nm_per_radps == 0.01);
  CHECK(e.ki_nm_per_rad == Approx(0.01 * (0.01 / patrol.loaded_kgm2) / 2.0));
}

TEST_CASE("a wheel far above its target with the torque saturated is counted as running away", "[sim][motor]") {
  constexpr double kDt = 1.0 / 240.0;
  WheelMotor motor({0.05, 0.2, 0.1, 20.0});
  motor.set_target(0.44);
  for (int i = 0; i < 120; ++i) motor.torque(32.0, kDt);  // a runaway: 32 rad/s against 0.44
  CHECK(motor.runaway_s() == Approx(0.5));
  motor.torque(0.44, kDt);  // back at its target: the count starts again
  CHECK(motor.runaway_s() == 0.0);
  // A stalled wheel (below its target, saturated) is not running away: it is blocked.
  motor.set_target(10.0);
  for (int i = 0; i < 240; ++i) motor.torque(0.0, kDt);
  CHECK(motor.runaway_s() == 0.0);
}
