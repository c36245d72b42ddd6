// The robot on real physics: it moves only through wheel torques and friction, so these
// tests drive it through the motors (or raw torques) and measure what Bullet does.
#include "sim/robot/diff_drive_robot.hpp"

#include <cmath>
#include <optional>

#include <catch2/catch.hpp>

#include "sim/text/scenario_error.hpp"
#include "tests/support/tiny_world.hpp"

using namespace protean;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

/// Drives with the pipeline's own command limiter (as a run does) toward `command`.
void drive_limited(sim::RobotWorld& world, const controllers::DriveCommand& command, double duration_s) {
  controllers::CommandLimiter limiter({1.0, 3.0, 0.5, 6.0});
  const double control_dt_s = 0.05;
  for (double t = 0.0; t < duration_s - 1e-9; t += control_dt_s) {
    test::drive(world, limiter.limit(command, control_dt_s), control_dt_s);
  }
}

double mean_yaw_rate(sim::RobotWorld& world, const controllers::DriveCommand& command, double duration_s) {
  double sum = 0.0;
  int n = 0;
  test::drive(world, command, duration_s, [&] {
    sum += world.robot().body_velocity().yaw_rate_radps;
    ++n;
  });
  return sum / n;
}

}  // namespace

TEST_CASE("driving straight at 0.25 m/s on friction 0.8 holds speed and line", "[sim][robot]") {
  sim::RobotWorld world(test::scenario_from("robot: {start: {position_m: [0.5, 1], yaw_deg: 0}}"));
  drive_limited(world, {0.25, 0.0}, 2.0);
  const double speed_mps = world.robot().body_velocity().forward_mps;
  // Bounds about 10x what was measured: speed 6.5e-7 relative, distance 3.1e-7 m off 10 m,
  // drift 0.0125 mm (a wheel radius 1 % off in the controllers' model drives 0.1 m short).
  CHECK_THAT(speed_mps, WithinRel(0.25, 1e-5));
  const controllers::Pose2 start = world.robot().pose();
  test::drive(world, {0.25, 0.0}, 40.0);  // 10 m
  const controllers::Pose2 end = world.robot().pose();
  CHECK_THAT(end.x_m - start.x_m, WithinAbs(10.0, 5e-6));
  CHECK(std::abs(end.y_m - start.y_m) < 1.5e-4);
  // The measured figures (the README quotes them).
  WARN("speed after 2 s " << speed_mps << " m/s (" << 100.0 * (speed_mps / 0.25 - 1.0) << " %); lateral drift over "
                          << end.x_m - start.x_m << " m: " << 1000.0 * std::abs(end.y_m - start.y_m) << " mm");
}

TEST_CASE("the wheel speed loop on the ground has its designed bandwidth", "[sim][robot][motor]") {
  // The loop is designed (sim/robot/motor_design.hpp) as kp = J w, ki = kp w / 2 on the
  // wheel's inertia with the robot's mass on it, J, for a crossover w = 2 pi 2.5 Hz
  // (robot.motor.bandwidth_hz). Closed, on an ideal wheel, a speed step of size 1 gives
  //   y(t) = 1 - exp(-a t) (cos(a t) - sin(a t)),  a = w / 2,
  // (poles a(-1 +- i), the PI's zero at -a): 63 % at a t = 0.3906 (49.8 ms), the peak
  // 1 + exp(-pi/2) = 1.208 at a t = pi/2. Driven from rest by a step of 0.1 m/s (within the
  // torque limit), the robot rises to 63 % in 58.3 ms, 17 % later than the ideal wheel (its
  // tyres and chassis are not rigid, the loop runs at 240 Hz), and peaks at 1.198. A loop
  // designed 30 % slower rises in 79 ms.
  sim::RobotWorld world(test::scenario_from("robot: {start: {position_m: [2, 2], yaw_deg: 0}}"));
  const double step_mps = 0.1;
  std::optional<double> rise_s;
  double peak_mps = 0.0;
  test::drive(world, {step_mps, 0.0}, 1.0, [&] {
    const double v = world.robot().body_velocity().forward_mps;
    if (!rise_s && v >= (1.0 - std::exp(-1.0)) * step_mps) rise_s = world.time_s();
    peak_mps = std::max(peak_mps, v);
  });
  REQUIRE(rise_s);
  // The ideal 63 % time, by bisection on the closed form (not by the code under test).
  const double a = 0.5 * 2.0 * M_PI * 2.5;
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 60; ++k) {
    const double x = 0.5 * (lo + hi);
    (1.0 - std::exp(-x) * (std::cos(x) - std::sin(x)) < 1.0 - std::exp(-1.0) ? lo : hi) = x;
  }
  const double ideal_rise_s = lo / a;
  CHECK(ideal_rise_s == Approx(0.0498).margin(0.0001));
  INFO("63 % after " << *rise_s << " s (ideal wheel " << ideal_rise_s << " s); peak " << peak_mps / step_mps
                     << " of the step");
  CHECK(*rise_s > 0.9 * ideal_rise_s);
  CHECK(*rise_s < 1.3 * ideal_rise_s);
  CHECK_THAT(peak_mps / step_mps, WithinAbs(1.0 + std::exp(-M_PI / 2.0), 0.03));
  WARN("wheel loop: 63 % of a 0.1 m/s step after " << *rise_s << " s (ideal wheel " << ideal_rise_s << " s), peak "
                                                   << peak_mps / step_mps << " of the step (ideal "
                                                   << 1.0 + std::exp(-M_PI / 2.0) << ")");
}

TEST_CASE("the caster drags with Coulomb friction: its coefficient times the load it carries", "[sim][robot]") {
  // Driving straight at constant speed, the wheels' traction balances the caster's
  // friction (rolling resistance is off), and with every force at ground level the
  // caster carries the share of the weight the lever rule gives it.
  auto traction_n = [](double caster_friction) {
    sim::RobotWorld world(
        test::scenario_from("robot: {start: {position_m: [0.5, 1], yaw_deg: 0}, contact: {caster_friction: " +
                            std::to_string(caster_friction) + "}}"));
    drive_limited(world, {0.25, 0.0}, 3.0);
    double sum_nm = 0.0;
    int n = 0;
    test::drive(world, {0.25, 0.0}, 2.0, [&] {
      sum_nm +=
          world.robot().wheel(sim::WheelSide::left).torque_nm + world.robot().wheel(sim::WheelSide::right).torque_nm;
      ++n;
    });
    return sum_nm / n / world.robot().description().wheel_radius_m;
  };
  sim::RobotWorld world(test::scenario_from(""));
  const sim::RobotDescription& robot = world.robot().description();
  double mass_kg = 0.0, moment_kgm = 0.0, caster_x_m = 0.0;
  for (const auto& link : robot.links) {
    const Eigen::Isometry3d X_C_L = &link == &robot.links.front() ? Eigen::Isometry3d::Identity() : link.X_CJ;
    mass_kg += link.mass_kg;
    moment_kgm += link.mass_kg * (X_C_L * link.X_LI).translation().x();
    if (link.role == sim::LinkRole::caster) caster_x_m = (X_C_L * link.shapes.front().X_LS).translation().x();
  }
  const double axle_x_m = robot.links[robot.left_wheel].X_CJ.translation().x();
  const double caster_load_n = mass_kg * 9.81 * (moment_kgm / mass_kg - axle_x_m) / (caster_x_m - axle_x_m);
  const double ground_friction = 0.8;
  const double low = traction_n(0.02);
  const double high = traction_n(0.3);
  CHECK_THAT(high - low, WithinRel((0.3 - 0.02) * ground_friction * caster_load_n, 0.03));
  CHECK_THAT(low, WithinRel(0.02 * ground_friction * caster_load_n, 0.1));
  WARN("caster load " << caster_load_n << " N; traction at caster friction 0.02: " << low << " N, at 0.3: " << high
                      << " N (Coulomb: " << 0.02 * ground_friction * caster_load_n << " and "
                      << 0.3 * ground_friction * caster_load_n << ")");
}

TEST_CASE("turning in place and on an arc follows the commanded yaw rate", "[sim][robot]") {
  // A turn on the spot pivots about the middle of the axle, 0.06 m ahead of the chassis
  // centre (patrol_bot's URDF): that point stays put, the centre circles round it.
  constexpr double kAxleAheadM = 0.06;
  for (const double omega : {0.5, 1.0, 2.0}) {
    INFO("in place, omega = " << omega);
    sim::RobotWorld world(test::scenario_from("robot: {start: {position_m: [6, 6], yaw_deg: 0}}"));
    auto axle = [&] {
      const auto p = world.robot().pose();
      return Eigen::Vector2d(p.x_m + kAxleAheadM * std::cos(p.yaw_rad), p.y_m + kAxleAheadM * std::sin(p.yaw_rad));
    };
    const Eigen::Vector2d axle_start = axle();
    double axle_drift_m = 0.0;
    test::drive(world, {0.0, omega}, 3.0, [&] { axle_drift_m = std::max(axle_drift_m, (axle() - axle_start).norm()); });
    // Measured: yaw rate 0.06, 0.27 and 0.14 % off; the axle's middle drifts 0.8, 1.2 and 3.2 mm.
    CHECK_THAT(mean_yaw_rate(world, {0.0, omega}, 1.0), WithinRel(omega, 0.01));
    CHECK(axle_drift_m < 0.01);
    CHECK((world.robot().pose().position_m() - Eigen::Vector2d(6.0, 6.0)).norm() < 2 * kAxleAheadM + 0.01);
  }
  for (const auto& [v, omega] : {std::pair{0.2, 0.5}, std::pair{0.25, -1.0}}) {
    INFO("arc, v = " << v << ", omega = " << omega);
    sim::RobotWorld world(test::scenario_from("robot: {start: {position_m: [6, 6], yaw_deg: 0}}"));
    test::drive(world, {v, omega}, 4.0);
    // Measured: yaw rate 0.035 and 0.17 % off, forward speed 0.36 and 0.11 %.
    CHECK_THAT(mean_yaw_rate(world, {v, omega}, 1.0), WithinRel(omega, 0.01));
    CHECK_THAT(world.robot().body_velocity().forward_mps, WithinRel(v, 0.01));
  }
}

TEST_CASE("wheel slip is real: the same torque step slips on ice, not on friction 0.8", "[sim][robot][slip]") {
  auto max_slip_after_step = [](double friction) {
    sim::RobotWorld world(test::scenario_from("ground: {friction: " + std::to_string(friction) +
                                              "}\nrobot: {start: {position_m: [1, 6], yaw_deg: 0}}"));
    test::push(world, 0.0, 0.0, 0.5);  // settle on the ground first
    double worst = 0.0;
    test::push(world, 0.2, 0.2, 0.5, [&] {
      worst = std::max({worst, std::abs(world.robot().wheel(sim::WheelSide::left).slip_ratio),
                        std::abs(world.robot().wheel(sim::WheelSide::right).slip_ratio)});
    });
    return worst;
  };
  CHECK(max_slip_after_step(0.8) < 0.05);
  CHECK(max_slip_after_step(0.05) > 0.2);
}

TEST_CASE("a friction patch changes slip when the robot crosses it", "[sim][robot][slip]") {
  sim::RobotWorld world(test::scenario_from(
      "ground: {friction: 0.8, patches: [{name: ice, min_m: [2, 0], max_m: [4, 12], friction: 0.03}]}\n"
      "robot: {start: {position_m: [1, 6], yaw_deg: 0}}"));
  test::push(world, 0.0, 0.0, 0.5);
  double before = 0.0;
  double on_patch = 0.0;
  test::push(world, 0.06, 0.06, 4.0, [&] {
    const double slip = std::abs(world.robot().wheel(sim::WheelSide::left).slip_ratio);
    const double wheel_x = world.robot().pose().x_m + 0.06;
    if (wheel_x < 1.9) before = std::max(before, slip);
    if (wheel_x > 2.1 && wheel_x < 4.0) on_patch = std::max(on_patch, slip);
  });
  INFO("robot reached x = " << world.robot().pose().x_m);
  REQUIRE(world.robot().pose().x_m > 2.2);
  CHECK(before < 0.05);
  CHECK(on_patch > 0.2);
}

TEST_CASE("lateral wheel friction decides how a fast turn slides", "[sim][robot][slip]") {
  auto mean_lateral_slip = [](double lateral) {
    sim::RobotWorld world(
        test::scenario_from("robot: {start: {position_m: [6, 6], yaw_deg: 0}, contact: "
                            "{wheel_lateral_friction: " +
                            std::to_string(lateral) + "}}"));
    test::drive(world, {0.5, 2.0}, 3.0);
    double sum = 0.0;
    int n = 0;
    test::drive(world, {0.5, 2.0}, 2.0, [&] {
      sum += std::abs(world.robot().wheel(sim::WheelSide::left).lateral_slip_mps);
      ++n;
    });
    return sum / n;
  };
  const double grippy = mean_lateral_slip(1.0);
  const double slippery = mean_lateral_slip(0.05);
  CHECK(grippy < 0.02);
  CHECK(slippery > 10.0 * grippy);
}

TEST_CASE("the motors saturate at the torque limit", "[sim][robot]") {
  sim::RobotWorld world(test::scenario_from("robot: {motor: {torque_limit_nm: 0.1}}"));
  world.robot().set_wheel_targets({15.0, 15.0});
  world.step();
  CHECK(world.robot().wheel(sim::WheelSide::left).torque_nm == 0.1);
  world.robot().apply_wheel_torques(5.0, -5.0);
  CHECK(world.robot().wheel(sim::WheelSide::right).torque_nm == -0.1);
}

TEST_CASE("wheel joints stay together while driving", "[sim][robot]") {
  sim::RobotWorld world(test::scenario_from("robot: {start: {position_m: [2, 2], yaw_deg: 0}}"));
  double worst = 0.0;
  test::drive(world, {0.25, 0.6}, 60.0, [&] { worst = std::max(worst, world.robot().joint_offset_error_m()); });
  CHECK(worst < 1e-13);  // measured: 0 (the pivots agree to the last bit)
}

TEST_CASE("joints do not drift apart in a two-hour run", "[sim][robot][slow][.slow]") {
  sim::RobotWorld world(test::scenario_from("robot: {start: {position_m: [6, 6], yaw_deg: 0}}"));
  double worst = 0.0;
  for (int segment = 0; segment < 720; ++segment) {  // 2 h in 10 s arcs, alternating turns
    test::drive(world, {0.25, segment % 2 == 0 ? 0.5 : -0.5}, 10.0);
    worst = std::max(worst, world.robot().joint_offset_error_m());
  }
  CHECK(world.time_s() >= 7200.0);
  CHECK(worst < 1e-13);  // measured: 7.1e-15 m
  WARN("worst joint pivot mismatch over " << world.time_s() << " s: " << worst << " m");
}

TEST_CASE("wheel-loop gains that a slipping wheel would make unstable are refused", "[sim][robot][motor]") {
  // patrol_bot's wheel: J = 2.5e-4 kg m^2 about its axle, dt = 1/240 s; with ki = 1 the
  // discrete loop is stable for kp dt / J < 2 - ki dt^2 / (2 J), kp < 0.1179.
  const auto refusal = [](const std::string& motor) -> std::string {
    try {
      sim::RobotWorld world(test::scenario_from("robot: {motor: " + motor + "}"));
    } catch (const sim::ScenarioError& e) {
      return e.what();
    }
    return "accepted";
  };
  CHECK(refusal("{kp_nm_per_radps: 0.117, ki_nm_per_rad: 1.0}") == "accepted");
  const std::string refused = refusal("{kp_nm_per_radps: 0.119, ki_nm_per_rad: 1.0}");
  CHECK_THAT(refused, Catch::Contains("robot.motor.kp_nm_per_radps") && Catch::Contains("kp below 0.118") &&
                          Catch::Contains("left_wheel"));
  CHECK_THAT(refusal("{kp_nm_per_radps: 1e4}"), Catch::Contains("stable when wheel"));
  // The gains as they were before they were designed (0.08, 1.0) are still accepted.
  CHECK(refusal("{kp_nm_per_radps: 0.08, ki_nm_per_rad: 1.0}") == "accepted");
}

TEST_CASE("an absurd wheel torque is caught as a physics blow-up", "[sim][robot]") {
  sim::RobotWorld world(test::scenario_from("robot: {motor: {torque_limit_nm: 1e6}}"));
  std::string what;
  bool blew_up = false;
  for (int k = 0; k < 240 && !blew_up; ++k) {
    world.step_with_torques(1e6, -1e6);
    blew_up = world.robot().state_is_invalid(5.0, &what);
  }
  CHECK(blew_up);
  CHECK_FALSE(what.empty());
}

TEST_CASE("obstacles are solid: the robot is stopped by a box and the contact is seen", "[sim][robot]") {
  sim::RobotWorld world(
      test::scenario_from("robot: {start: {position_m: [1, 6], yaw_deg: 0}}\n"
                          "obstacles: [{type: box, position_m: [2, 6], size_m: [0.4, 2, 0.5]}]"));
  bool touched = false;
  test::drive(world, {0.25, 0.0}, 8.0,
              [&] { touched = touched || world.physics().contacts().robot_touches_obstacle(); });
  CHECK(touched);
  // The chassis front (0.15 m ahead of its centre) stops at the box face x = 1.8.
  CHECK(world.robot().pose().x_m < 1.8 - 0.15 + 0.01);
  CHECK(world.robot().pose().x_m > 1.5);
}
