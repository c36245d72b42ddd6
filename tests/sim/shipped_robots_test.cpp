// Every robot shipped in worlds/robots drives as the physics tests demand of patrol_bot:
// straight at its cruise speed within 2 % after 2 s with under 1 mm of drift per metre,
// and on an arc at the commanded yaw rate. Each drives with the wheel-loop gains designed
// for it (none of them sets gains), so this is also the test of that design.
#include <cmath>
#include <string>

#include <catch2/catch.hpp>

#include "tests/support/tiny_world.hpp"

using namespace protean;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

struct ShippedRobot {
  std::string urdf;
  double cruise_mps;  ///< as its world drives it
  int physics_hz;     ///< the default rate, or the lower one its worlds run at
  // Bounds, about 10x what each robot measured at this commit (measured in brackets below):
  double speed_rel;    ///< speed 2 s after a start from rest, relative to the command
  double distance_m;   ///< distance driven in 10 m at the commanded speed, off 10 m
  double drift_m;      ///< lateral drift over those 10 m
  double yaw_rel;      ///< mean yaw rate over a quarter turn on a 1 m arc, relative
  double forward_rel;  ///< mean forward speed on that arc, relative
};

// patrol_bot twice: at the default rate and at the 120 Hz of the paper's worlds
// (worlds/paper_empty.yaml, paper_obstacles.yaml). Measured: patrol_bot at 240 Hz speed
// 6.5e-7, distance 3.1e-7 m, drift 1.25e-5 m, yaw 6.9e-4, forward 2.0e-3; at 120 Hz 2.1e-4,
// 1.35e-5 m, 2.5e-5 m, 1.6e-3, 4.0e-3; burger_bot 3.1e-3, 2.3e-5 m, 2.24e-3 m, 2.27e-2,
// 3.3e-3; cargo_bot 6.4e-7, 2.9e-7 m, 7.1e-6 m, 7.0e-4, 1.5e-3. burger_bot's drift and yaw
// bounds are 4.5x and 2.2x: its light wheels' contacts are solved along two fixed world
// axes, so its yaw rate swings with its heading (see the arc test below).
const ShippedRobot kRobots[] = {{"robots/patrol_bot.urdf", 0.25, 240, 1e-5, 5e-6, 1.5e-4, 7e-3, 2e-2},
                                {"robots/patrol_bot.urdf", 0.25, 120, 2e-3, 1.5e-4, 3e-4, 1.5e-2, 4e-2},
                                {"robots/burger_bot.urdf", 0.2, 240, 2e-2, 2.5e-4, 1e-2, 5e-2, 3e-2},
                                {"robots/cargo_bot.urdf", 0.25, 240, 1e-5, 5e-6, 1e-4, 7e-3, 1.5e-2}};

std::string robot_at(const ShippedRobot& robot, double x, double y) {
  return "physics: {physics_hz: " + std::to_string(robot.physics_hz) + "}\nrobot: {urdf: " + robot.urdf +
         ", start: {position_m: [" + std::to_string(x) + ", " + std::to_string(y) + "], yaw_deg: 0}}";
}

}  // namespace

TEST_CASE("every shipped robot drives straight within the physics tolerances", "[sim][robot][robots]") {
  for (const auto& robot : kRobots) {
    INFO(robot.urdf << " at " << robot.physics_hz << " Hz");
    sim::RobotWorld world(test::scenario_from(robot_at(robot, 0.5, 1.0)));
    controllers::CommandLimiter limiter({1.0, 3.0, 0.5, 6.0});
    for (double t = 0.0; t < 2.0 - 1e-9; t += 0.05)
      test::drive(world, limiter.limit({robot.cruise_mps, 0.0}, 0.05), 0.05);
    const double speed_mps = world.robot().body_velocity().forward_mps;
    CHECK_THAT(speed_mps, WithinRel(robot.cruise_mps, robot.speed_rel));
    const controllers::Pose2 start = world.robot().pose();
    test::drive(world, {robot.cruise_mps, 0.0}, 10.0 / robot.cruise_mps);  // 10 m
    const controllers::Pose2 end = world.robot().pose();
    CHECK_THAT(end.x_m - start.x_m, WithinAbs(10.0, robot.distance_m));
    CHECK(std::abs(end.y_m - start.y_m) < robot.drift_m);
    WARN(robot.urdf << " at " << robot.physics_hz << " Hz: speed after 2 s " << speed_mps
                    << " m/s; lateral drift over 10 m " << 1000.0 * std::abs(end.y_m - start.y_m)
                    << " mm; wheel-loop kp " << world.robot().motor_gains().kp_nm_per_radps << ", crossover "
                    << world.robot().motor_gains().crossover_hz << " Hz");
  }
}

TEST_CASE("every shipped robot follows the commanded yaw rate on an arc", "[sim][robot][robots]") {
  for (const auto& robot : kRobots) {
    INFO(robot.urdf << " at " << robot.physics_hz << " Hz");
    sim::RobotWorld world(test::scenario_from(robot_at(robot, 6.0, 6.0)));
    // A 1 m radius: tighter, a wide robot's flat tyres scrub (cargo_bot's inner wheel at
    // 0.4 m slips 10 % across its 4 cm width).
    const controllers::DriveCommand arc{0.8 * robot.cruise_mps, 0.8 * robot.cruise_mps / 1.0};
    test::drive(world, arc, 4.0);
    // Averaged over a quarter turn: Bullet solves each ground contact's friction along
    // two fixed world axes, so a light-wheeled robot's yaw rate swings with its heading
    // (burger_bot's between -16 % and +17 %), with a period of a quarter turn.
    const double quarter_turn_s = 0.5 * M_PI / arc.omega_radps;
    double sum = 0.0;
    double forward_sum = 0.0;
    int n = 0;
    test::drive(world, arc, quarter_turn_s, [&] {
      sum += world.robot().body_velocity().yaw_rate_radps;
      forward_sum += world.robot().body_velocity().forward_mps;
      ++n;
    });
    CHECK_THAT(sum / n, WithinRel(arc.omega_radps, robot.yaw_rel));
    CHECK_THAT(forward_sum / n, WithinRel(arc.v_mps, robot.forward_rel));
    WARN(robot.urdf << " at " << robot.physics_hz << " Hz: yaw rate over a quarter turn " << sum / n
                    << " rad/s (commanded " << arc.omega_radps << "), forward speed " << forward_sum / n
                    << " m/s (commanded " << arc.v_mps << ")");
  }
}

TEST_CASE("every shipped robot touches the ground at one point per wheel and caster, on its centre line",
          "[sim][robot][robots]") {
  for (const auto& robot : kRobots) {
    INFO(robot.urdf << " at " << robot.physics_hz << " Hz");
    sim::RobotWorld world(test::scenario_from(robot_at(robot, 6.0, 6.0)));
    const auto& links = world.robot().description().links;
    // On an arc the chassis rolls a little, which is what tipped Bullet's cylinder
    // contacts onto one rim edge or the other.
    const controllers::DriveCommand arc{0.8 * robot.cruise_mps, 0.8 * robot.cruise_mps};
    test::drive(world, arc, 2.0);
    double worst_wheel_m = 0.0, worst_radius_m = 0.0, worst_caster_m = 0.0;
    int wheels_seen = 0, casters_seen = 0;
    test::drive(world, arc, 1.0, [&] {
      const Eigen::Matrix3d R_W_C = world.robot().chassis_transform().linear();
      for (std::size_t i = 0; i < links.size(); ++i) {
        const auto& link = links[i];
        const bool wheel = link.role == sim::LinkRole::left_wheel || link.role == sim::LinkRole::right_wheel;
        if (!wheel && link.role != sim::LinkRole::caster) continue;
        const sim::ColliderContact& contact = world.robot().ground_contact(static_cast<int>(i));
        if (!contact.touches_ground) continue;
        const Eigen::Isometry3d X_W_L = world.robot().link_transform(static_cast<int>(i));
        const Eigen::Vector3d centre_W = X_W_L * Eigen::Vector3d(link.shapes.front().X_LS.translation());
        const Eigen::Vector3d offset_W = contact.point_W - centre_W;
        if (wheel) {
          const Eigen::Vector3d axle_W = (X_W_L.linear() * link.axis_L).normalized();
          worst_wheel_m = std::max(worst_wheel_m, std::abs(axle_W.dot(offset_W)));
          worst_radius_m =
              std::max(worst_radius_m, std::abs(offset_W.norm() - world.robot().description().wheel_radius_m));
          ++wheels_seen;
        } else {
          worst_caster_m = std::max(worst_caster_m, std::abs((R_W_C * Eigen::Vector3d::UnitY()).dot(offset_W)));
          ++casters_seen;
        }
      }
    });
    // The point is placed before each step and the link is read after it: within the step
    // a wheel rolls a few millimetres while its axle turns (under 3 um along the axle at
    // 120 Hz), a caster slides sideways on the arc (under 0.3 mm). The rim edges Bullet
    // reported are half a tread width off (9-20 mm), burger_bot's skid corners 10 mm.
    CHECK(wheels_seen > 0);
    CHECK(worst_wheel_m < 1e-5);   // in the tread's middle plane
    CHECK(worst_radius_m < 2e-3);  // under the axle: the disc's lowest point or the ground below it
    CHECK(worst_caster_m < 1e-3);  // on the caster's centre line
    WARN(robot.urdf << " at " << robot.physics_hz << " Hz: wheel contacts off the middle plane by at most "
                    << worst_wheel_m << " m, off the radius by " << worst_radius_m << " m; " << casters_seen
                    << " caster contacts, off the centre line by " << worst_caster_m << " m");
  }
}
