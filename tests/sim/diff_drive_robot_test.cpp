// The robot on real physics: it moves only through wheel torques and friction, so these
// tests drive it through the motors (or raw torques) and measure what Bullet does.
#include "sim/robot/diff_drive_robot.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "sim/scenario/scenario_error.hpp"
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
  CHECK_THAT(speed_mps, WithinRel(0.25, 0.02));
  const controllers::Pose2 start = world.robot().pose();
  test::drive(world, {0.25, 0.0}, 40.0);  // 10 m
  const controllers::Pose2 end = world.robot().pose();
  CHECK_THAT(end.x_m - start.x_m, WithinAbs(10.0, 0.05));
  CHECK(std::abs(end.y_m - start.y_m) < 0.01);  // under 1 mm per metre
  // The measured figures (the README quotes them).
  WARN("speed after 2 s " << speed_mps << " m/s (" << 100.0 * (speed_mps / 0.25 - 1.0) << " %); lateral drift over "
                          << end.x_m - start.x_m << " m: " << 1000.0 * std::abs(end.y_m - start.y_m) << " mm");
}

TEST_CASE("the caster drags with Coulomb friction: its coefficient times the load it carries", "[sim][robot]") {
  // Driving straight at constant speed, the wheels' traction balances the caster's
  // friction (rolling resistance is off), and with every force at ground level the
  // caster carries the share of the weight the lever rule gives it.
  auto traction_n = [](double caster_friction) {
    sim::RobotWorld world(test::scenario_from("robot: {start: {position_m: [0.5, 1], yaw_deg: 0}, contact: {caster_friction: " +
                                              std::to_string(caster_friction) + "}}"));
    drive_limited(world, {0.25, 0.0}, 3.0);
    double sum_nm = 0.0;
    int n = 0;
    test::drive(world, {0.25, 0.0}, 2.0, [&] {
      sum_nm += world.robot().wheel(sim::WheelSide::left).torque_nm + world.robot().wheel(sim::WheelSide::right).torque_nm;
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
    CHECK_THAT(mean_yaw_rate(world, {0.0, omega}, 1.0), WithinRel(omega, 0.05));
    CHECK(axle_drift_m < 0.025);  // measured: 9, 17 and 10 mm
    CHECK((world.robot().pose().position_m() - Eigen::Vector2d(6.0, 6.0)).norm() < 2 * kAxleAheadM + 0.025);
  }
  for (const auto& [v, omega] : {std::pair{0.2, 0.5}, std::pair{0.25, -1.0}}) {
    INFO("arc, v = " << v << ", omega = " << omega);
    sim::RobotWorld world(test::scenario_from("robot: {start: {position_m: [6, 6], yaw_deg: 0}}"));
    test::drive(world, {v, omega}, 4.0);
    CHECK_THAT(mean_yaw_rate(world, {v, omega}, 1.0), WithinRel(omega, 0.05));
    CHECK_THAT(world.robot().body_velocity().forward_mps, WithinRel(v, 0.05));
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
    sim::RobotWorld world(test::scenario_from("robot: {start: {position_m: [6, 6], yaw_deg: 0}, contact: "
                                              "{wheel_lateral_friction: " + std::to_string(lateral) + "}}"));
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
  CHECK(worst < 1e-6);
}

TEST_CASE("joints do not drift apart in a two-hour run", "[sim][robot][slow][.slow]") {
  sim::RobotWorld world(test::scenario_from("robot: {start: {position_m: [6, 6], yaw_deg: 0}}"));
  double worst = 0.0;
  for (int segment = 0; segment < 720; ++segment) {  // 2 h in 10 s arcs, alternating turns
    test::drive(world, {0.25, segment % 2 == 0 ? 0.5 : -0.5}, 10.0);
    worst = std::max(worst, world.robot().joint_offset_error_m());
  }
  CHECK(world.time_s() >= 7200.0);
  CHECK(worst < 1e-3);
  WARN("worst joint pivot mismatch over " << world.time_s() << " s: " << worst << " m");
}

TEST_CASE("wheel-loop gains that a slipping wheel would make unstable are refused", "[sim][robot][motor]") {
  // patrol_bot's wheel: J = 2.5e-4 kg m^2 about its axle, dt = 1/240 s; with ki = 1 the
  // discrete loop is stable for kp dt / J < 2 - ki dt^2 / (2 J), kp < 0.1179.
  const auto refusal = [](const std::string& motor) -> std::string {
    try {
      sim::RobotWorld world(test::scenario_from("robot: {motor: " + motor + "}"));
    } catch (const sim::scenario::ScenarioError& e) {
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
  sim::RobotWorld world(test::scenario_from(
      "robot: {start: {position_m: [1, 6], yaw_deg: 0}}\n"
      "obstacles: [{type: box, position_m: [2, 6], size_m: [0.4, 2, 0.5]}]"));
  bool touched = false;
  test::drive(world, {0.25, 0.0}, 8.0, [&] { touched = touched || world.physics().contacts().robot_touches_obstacle(); });
  CHECK(touched);
  // The chassis front (0.15 m ahead of its centre) stops at the box face x = 1.8.
  CHECK(world.robot().pose().x_m < 1.8 - 0.15 + 0.01);
  CHECK(world.robot().pose().x_m > 1.5);
}
