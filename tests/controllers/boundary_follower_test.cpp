#include "controllers/avoiders/boundary_follower.hpp"

#include <numbers>

#include <catch2/catch.hpp>

#include "tests/support/kinematic_world.hpp"

using namespace protean;
using controllers::BoundaryFollower;
using controllers::Pose2;
using test::box;

namespace {
BoundaryFollower follower() {
  controllers::BoundaryFollowerConfig config;
  config.steering.max_yaw_rate_radps = std::numbers::pi / 2;
  return BoundaryFollower(config);
}
}  // namespace

TEST_CASE("along a straight wall at the clearance: full speed, no turn", "[controllers][follow]") {
  auto f = follower();
  // A wall on the robot's left at 0.3 m, the robot heading +x.
  const std::vector<test::Polygon> wall{box(0, 0.325, 4, 0.05)};
  const auto step = f.step({0, 0, 0}, test::scan_points({0, 0, 0}, wall), +1);
  REQUIRE(step);
  CHECK(step->ray);
  CHECK_FALSE(step->corner);
  CHECK(step->command.v_mps == Approx(0.25).margin(0.01));
  CHECK(std::abs(step->command.omega_radps) < 0.05);
}

TEST_CASE("at a thin wall's end the follower turns round it, obstacle on the same side", "[controllers][follow]") {
  // The wall ends at x = 0; the robot has just passed its end, the end on its left.
  auto f = follower();
  const std::vector<test::Polygon> wall{box(-1, 0.31, 2, 0.02)};
  const Pose2 pose{0.05, 0, 0};
  const auto points = test::scan_points(pose, wall);
  REQUIRE(f.step({-0.2, 0, 0}, test::scan_points({-0.2, 0, 0}, wall), +1));  // following it
  const auto step = f.step(pose, points, +1);
  REQUIRE(step);
  CHECK(step->corner);
  CHECK(step->command.omega_radps > 0.3);  // turning left, round the end
  CHECK(step->command.v_mps > 0.1);        // on the move
  // Out of view, the end is remembered: still turning left toward it.
  const Pose2 far{0.3, -0.15, 0};  // 0.54 m from the end: beyond the sensor's range
  const auto blind = f.step(far, test::scan_points(far, {}), +1);
  REQUIRE(blind);
  CHECK_FALSE(blind->ray);
  CHECK(blind->command.omega_radps > 0.0);
}

TEST_CASE("a followed obstacle that vanishes ends following, unless a wall is left beside", "[controllers][follow]") {
  const Pose2 pose{0, 0, 0};
  const std::vector<test::Polygon> fictive{box(0, 0.32, 1, 0.02)};
  {
    auto f = follower();
    REQUIRE(f.step(pose, test::scan_points(pose, fictive), +1));
    CHECK_FALSE(f.step(pose, test::scan_points(pose, {}), +1));
  }
  {
    // The fictive segment stood against a real wall just beyond it.
    auto f = follower();
    const std::vector<test::Polygon> real{box(0, 0.42, 1, 0.05)};  // 8.5 cm beyond it
    std::vector<test::Polygon> both = real;
    both.push_back(fictive.front());
    REQUIRE(f.step(pose, test::scan_points(pose, both), +1));
    const auto step = f.step(pose, test::scan_points(pose, real), +1);
    REQUIRE(step);
    CHECK(step->vanished);
    CHECK(step->boundary_m.y() > 0.39);  // now on the real wall
  }
}

TEST_CASE("in a concave corner the follower turns out of it", "[controllers][follow]") {
  auto f = follower();
  // Wall on the left along +x, another across the way 0.35 m ahead.
  const std::vector<test::Polygon> corner{box(0, 0.325, 2, 0.05), box(0.375, 0, 0.05, 2)};
  const auto step = f.step({0, 0, 0}, test::scan_points({0, 0, 0}, corner), +1);
  REQUIRE(step);
  CHECK(step->command.omega_radps < -0.5);  // right, away from the wall on the left
}
