#include "controllers/avoiders/speed_guard.hpp"

#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "tests/support/kinematic_world.hpp"

using namespace protean;
using controllers::DriveCommand;
using controllers::Pose2;
using controllers::SpeedGuard;
using test::box;

namespace {
// The guard TangentBug uses: clearance 0.3 m, so the reflex is within 0.23 m of a hit.
SpeedGuard guard() { return SpeedGuard(controllers::speed_guard_for(0.3)); }

constexpr double kCreepMps = 0.05;
}  // namespace

TEST_CASE("the reflex creeps the way the avoider drives, past a corner beside the robot", "[controllers][guard]") {
  // A box ahead on the left whose corner is 0.21 m beside the robot, a little ahead.
  const Pose2 pose{0, 0, 0};
  const auto points = test::scan_points(pose, {box(0.28, 0.41, 0.5, 0.4)});
  // Told nothing (standing), it backs off the corner: backing leaves it farther.
  auto standing = guard();
  const DriveCommand off = standing.straight({0.0, 0.0}, pose, points);
  CHECK(off.v_mps == Approx(-kCreepMps));
  // Driving on, it creeps on past the corner (the body clears it): backing off would
  // only put the robot where the avoider drives it in again.
  auto driving = guard();
  const DriveCommand on = driving.straight({0.25, 0.0}, pose, points);
  CHECK(on.v_mps == Approx(kCreepMps));
  CHECK(driving.creep_sign() == 1);
}

TEST_CASE("the reflex keeps the way it creeps while that way stays usable", "[controllers][guard]") {
  // A wall 0.2 m to the right along the robot's heading: too close, both ways open.
  const Pose2 pose{0, 0, 0};
  const test::Polygon wall = box(0, -0.25, 4, 0.1);
  auto g = guard();
  const DriveCommand first = g.straight({0.0, 0.0}, pose, test::scan_points(pose, {wall}));
  REQUIRE(first.v_mps != 0.0);
  const int way = first.v_mps > 0.0 ? 1 : -1;
  // Something 0.4 m along that way: less room there than the other way, still enough.
  // Chosen afresh by room the creep would turn round (and, as the far thing comes and
  // goes at the range's edge, rock to and fro on the spot): it keeps its way.
  const test::Polygon across = box(way * 0.45, 0, 0.1, 0.6);
  const DriveCommand kept = g.straight({0.0, 0.0}, pose, test::scan_points(pose, {wall, across}));
  CHECK(kept.v_mps == Approx(way * kCreepMps));
  // Only when that way runs out of room does it turn round.
  const test::Polygon near = box(way * 0.29, 0, 0.1, 0.6);
  const DriveCommand back = g.straight({0.0, 0.0}, pose, test::scan_points(pose, {wall, near}));
  CHECK(back.v_mps == Approx(-way * kCreepMps));
  g.reset();
  CHECK(g.creep_sign() == 0);
}

TEST_CASE("creeping, a turn that would swing a corner into a hit is made gently or dropped, not reversed",
          "[controllers][guard]") {
  // A wall 0.2 m to the right that ends beside the robot: a left turn about the axle
  // swings the rear right corner within the margin of it; a right turn would be free
  // (the front is past the wall's end) but is against what the avoider asks.
  const Pose2 pose{0, 0, 0};
  const auto points = test::scan_points(pose, {box(-0.49, -0.25, 1.02, 0.1)});
  // Creeping on, the left turn is made only on an arc gentle enough to keep the margin
  // (a twentieth of the creep's rate limit or less), never reversed.
  auto g = guard();
  const DriveCommand c = g.straight({0.25, 1.0}, pose, points);
  CHECK(c.v_mps == Approx(kCreepMps));
  CHECK(c.omega_radps >= 0.0);
  CHECK(c.omega_radps <= 0.4 / 8 + 1e-12);
  // The turn the other way swings nothing nearer: asked for, it is taken, slowly.
  auto other = guard();
  const DriveCommand right = other.straight({0.25, -1.0}, pose, points);
  CHECK(right.v_mps == Approx(kCreepMps));
  CHECK(right.omega_radps == Approx(-0.4));
}

TEST_CASE("creeping along a wall a little too close, the robot may turn off it down to the margin",
          "[controllers][guard]") {
  // The wall 0.215 m to the right: 6 cm beside the body, inside the reflex distance.
  // Turning left swings the rear toward the wall, by less than the 3 cm margin allows.
  const Pose2 pose{0, 0, 0};
  const auto points = test::scan_points(pose, {box(0, -0.265, 4, 0.1)});
  auto g = guard();
  const DriveCommand c = g.straight({0.25, 1.0}, pose, points);
  CHECK(c.v_mps == Approx(kCreepMps));
  CHECK(c.omega_radps == Approx(0.4));
}

TEST_CASE("hemmed in ahead and behind, the reflex turns as asked while the footprint keeps a margin",
          "[controllers][guard]") {
  // Walls 0.24 m ahead and 0.24 m behind the pose point, with the sides open: no room to
  // creep either way, room to turn.
  const Pose2 pose{0, 0, 0};
  const auto points =
      test::scan_points(pose, {box(0.29, 0, 0.1, 1.0), box(-0.29, 0, 0.1, 1.0), box(0, 0.22, 0.1, 0.02)});
  auto g = guard();
  const DriveCommand c = g.straight({0.0, 1.5}, pose, points);
  CHECK(c.v_mps == 0.0);
  CHECK(c.omega_radps == Approx(0.4));
}

TEST_CASE("parallel to a wall and too near it to turn, the creep drives off it on an arc the way the avoider turns",
          "[controllers][guard]") {
  // The wall's face 0.2 m to the right: inside the reflex distance, and too near for
  // the turn on the spot the avoider asks for (left, away from the wall: the rear swings
  // onto it). The creep was backing along the wall; backing while turning left also
  // brings the rear onto it. Creeping straight on, the robot would stay beside the wall
  // for ever (a generated world's run went 115 s that way, 5 m along a wall).
  const Pose2 pose{0, 0, 0};
  const auto points = test::scan_points(pose, {box(0, -0.25, 4, 0.1)});
  auto g = guard();
  const DriveCommand backing = g.straight({-0.25, 0.0}, pose, points);
  REQUIRE(backing.v_mps == Approx(-kCreepMps));
  const DriveCommand off = g.straight({0.0, 1.571}, pose, points);
  CHECK(off.v_mps == Approx(kCreepMps));
  CHECK(off.omega_radps > 0.0);
  CHECK(g.creep_sign() == 1);
  // The arc it drives keeps the turn's margin: over a second's creep the body's rectangle
  // stays at least 3 cm off the wall (the face at y = -0.2; the body's right side is
  // at -0.155 when parallel), checked on the unicycle's exact arc about the axle.
  const controllers::BodyFootprint body;
  for (int k = 1; k <= 20; ++k) {
    const double t = 0.05 * k;
    const double yaw = off.omega_radps * t;
    const double r = off.v_mps / off.omega_radps;
    const Eigen::Vector2d axle(body.turn_centre_x_m + r * std::sin(yaw), r * (1.0 - std::cos(yaw)));
    const Eigen::Vector2d heading(std::cos(yaw), std::sin(yaw));
    const Eigen::Vector2d left(-heading.y(), heading.x());
    const Eigen::Vector2d centre = axle - body.turn_centre_x_m * heading;
    double lowest = 1e9;
    for (const double along : {body.front_m, -body.back_m}) {
      for (const double across : {body.half_width_m, -body.half_width_m}) {
        lowest = std::min(lowest, (centre + along * heading + across * left).y());
      }
    }
    CHECK(lowest - (-0.2) >= 0.03 - 1e-9);
  }
}

TEST_CASE(
    "a turn on the spot beside a wall, outside the reflex, does not swing a rear corner into it, and is still made",
    "[controllers][guard]") {
  // The wall's face 0.24 m to the right, parallel to the heading: beyond the reflex's
  // 0.23 m, 8.5 cm from the body's side. Turning left on the spot about the axle (6 cm
  // ahead of the centre) swings the rear right corner, 0.261 m from the axle, down to
  // y = -0.261 at 53.6 deg: 2.1 cm into the wall (worked by hand). Checked only once the
  // centre, which swings round the axle too, comes within the reflex's 0.23 m, the turn
  // came to 1.1 cm of the wall here, and a generated world's run left its walled border
  // so. Driven at 20 Hz exactly as the guard commands, asked all along for 1.57 rad/s on
  // the spot, the robot keeps the 3 cm margin (less a hair between the sensor's rays) and
  // still turns the quarter turn it is asked (standing, the turn dropped, it would stay).
  const test::Polygon wall = box(0, -0.29, 4, 0.1);
  const controllers::BodyFootprint body;
  auto g = guard();
  Pose2 pose{0, 0, 0};
  double lowest_m = 1e9;
  for (int k = 0; k < 400 && pose.yaw_rad < std::numbers::pi / 2; ++k) {
    const DriveCommand c = g.straight({0.0, 1.571}, pose, test::scan_points(pose, {wall}));
    // The unicycle about the axle, one tick (exact on the circle).
    Eigen::Vector2d axle = pose.position_m() + body.turn_centre_x_m * pose.heading();
    const double dyaw = c.omega_radps * 0.05;
    const double chord = std::abs(dyaw) > 1e-12 ? 2.0 * c.v_mps / c.omega_radps * std::sin(0.5 * dyaw) : c.v_mps * 0.05;
    axle += chord * Eigen::Vector2d(std::cos(pose.yaw_rad + 0.5 * dyaw), std::sin(pose.yaw_rad + 0.5 * dyaw));
    pose.yaw_rad += dyaw;
    pose.x_m = axle.x() - body.turn_centre_x_m * std::cos(pose.yaw_rad);
    pose.y_m = axle.y() - body.turn_centre_x_m * std::sin(pose.yaw_rad);
    const Eigen::Vector2d heading = pose.heading();
    const Eigen::Vector2d left(-heading.y(), heading.x());
    for (const double along : {body.front_m, -body.back_m}) {
      for (const double across : {body.half_width_m, -body.half_width_m}) {
        lowest_m = std::min(lowest_m, (pose.position_m() + along * heading + across * left).y() - (-0.24));
      }
    }
  }
  INFO("lowest " << lowest_m << " yaw " << pose.yaw_rad);
  CHECK(lowest_m >= 0.025);
  CHECK(pose.yaw_rad >= std::numbers::pi / 2);
}
