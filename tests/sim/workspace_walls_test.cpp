#include "sim/world/workspace_walls.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "tests/support/tiny_world.hpp"

using namespace protean;
using Catch::Matchers::WithinAbs;

namespace {
/// The range of the ray nearest straight ahead.
double range_ahead(const controllers::RangeScan& scan) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < scan.angle_rad.size(); ++i) {
    if (std::abs(scan.angle_rad[i]) < std::abs(scan.angle_rad[best])) best = i;
  }
  return scan.range_m[best];
}

const char* kNearWestBorder = "robot: {start: {position_m: [0.45, 6], yaw_deg: 180}}\n";
}  // namespace

TEST_CASE("workspace walls are four boxes just outside the rectangle, none when off", "[sim][world]") {
  sim::WorkspaceConfig workspace;
  CHECK(sim::workspace_walls(workspace).empty());
  workspace.walls = true;
  const auto walls = sim::workspace_walls(workspace);
  REQUIRE(walls.size() == 4);
  for (const auto& wall : walls) {
    // The inner face of each wall lies on the border.
    const double hx = 0.5 * wall.size_m.x();
    const double hy = 0.5 * wall.size_m.y();
    const bool on_border =
        std::abs(wall.position_m.y() + hy - 0.0) < 1e-12 || std::abs(wall.position_m.y() - hy - 12.0) < 1e-12 ||
        std::abs(wall.position_m.x() + hx - 0.0) < 1e-12 || std::abs(wall.position_m.x() - hx - 12.0) < 1e-12;
    CHECK(on_border);
  }
  CHECK(sim::solid_obstacles(workspace, {sim::ObstacleConfig{}}).size() == 5);
}

TEST_CASE("workspace walls are seen by the sensor and stop the robot, an open border does neither", "[sim][world]") {
  for (const bool walls : {true, false}) {
    INFO("walls " << walls);
    sim::RobotWorld world(
        test::scenario_from(std::string(kNearWestBorder) + "workspace: {walls: " + (walls ? "true" : "false") + "}\n"));
    test::push(world, 0, 0, 0.2);
    controllers::RangeScan scan;
    world.sense(scan);
    const Eigen::Vector3d origin = world.robot().chassis_transform() * world.sensor().config().mount_position_m;
    if (walls) {
      CHECK_THAT(range_ahead(scan), WithinAbs(origin.x(), 2e-3));
    } else {
      CHECK(range_ahead(scan) == scan.max_range_m);
    }
    bool touched = false;
    test::drive(world, {0.25, 0.0}, 3.0,
                [&] { touched = touched || world.physics().contacts().robot_touches_obstacle(); });
    const double x = world.robot().pose().x_m;
    if (walls) {
      CHECK(touched);
      CHECK(x > 0.1);  // the chassis (0.15 m ahead of its centre) against the wall at x = 0
    } else {
      CHECK_FALSE(touched);
      CHECK(x < -0.2);
    }
  }
}
