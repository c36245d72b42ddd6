#include "sim/sensor/range_sensor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <catch2/catch.hpp>

#include "sim/run/simulation.hpp"
#include "tests/support/run_simulation.hpp"
#include "tests/support/tiny_world.hpp"

using namespace protean;
using Catch::Matchers::WithinAbs;

namespace {

/// The scan ray closest to `angle_rad` (robot frame).
std::size_t ray_near(const controllers::RangeScan& scan, double angle_rad) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < scan.angle_rad.size(); ++i) {
    if (std::abs(controllers::wrap_angle(scan.angle_rad[i] - angle_rad)) <
        std::abs(controllers::wrap_angle(scan.angle_rad[best] - angle_rad))) {
      best = i;
    }
  }
  return best;
}

}  // namespace

TEST_CASE("ray angles spread evenly over the field of view", "[sim][sensor]") {
  const auto full = sim::ray_angles_rad(72, 360.0);
  REQUIRE(full.size() == 72);
  CHECK_THAT(full[0], WithinAbs(-std::numbers::pi, 1e-12));
  CHECK_THAT(full[36], WithinAbs(0.0, 1e-12));
  CHECK_THAT(full[1] - full[0], WithinAbs(2 * std::numbers::pi / 72, 1e-12));
  const auto fan = sim::ray_angles_rad(5, 90.0);
  CHECK_THAT(fan.front(), WithinAbs(-std::numbers::pi / 4, 1e-12));
  CHECK_THAT(fan.back(), WithinAbs(std::numbers::pi / 4, 1e-12));
  CHECK(sim::ray_angles_rad(1, 90.0) == std::vector<double>{0.0});
}

TEST_CASE("a ray against a box at a known distance reads it within 1 mm", "[sim][sensor]") {
  // Robot at (1, 1) facing +x; the box's near face is at x = 1.3, its left face at y = 1.25.
  sim::RobotWorld world(
      test::scenario_from("robot: {start: {position_m: [1, 1], yaw_deg: 0}}\n"
                          "obstacles: [{type: box, position_m: [1.4, 1], size_m: [0.2, 0.2, 0.5]},\n"
                          "            {type: box, position_m: [1, 1.35], yaw_deg: 90, size_m: [0.1, 2, 0.5]}]"));
  test::push(world, 0, 0, 0.2);
  controllers::RangeScan scan;
  world.sense(scan);
  const Eigen::Vector3d origin = world.robot().chassis_transform() * world.sensor().config().mount_position_m;
  const double yaw = world.robot().pose().yaw_rad;
  const std::size_t ahead = ray_near(scan, 0.0);
  CHECK_THAT(scan.range_m[ahead], WithinAbs((1.3 - origin.x()) / std::cos(yaw + scan.angle_rad[ahead]), 1e-3));
  const std::size_t left = ray_near(scan, std::numbers::pi / 2);
  CHECK_THAT(scan.range_m[left], WithinAbs((1.3 - origin.y()) / std::sin(yaw + scan.angle_rad[left]), 1e-3));
  const std::size_t behind = ray_near(scan, std::numbers::pi);
  CHECK(scan.range_m[behind] == scan.max_range_m);
  CHECK_FALSE(scan.hit(behind));
}

TEST_CASE("rays never hit the robot's own bodies or the ground", "[sim][sensor]") {
  // Mount the sensor inside the chassis, level with the wheels and the caster.
  for (const double z : {0.0, -0.03, -0.05}) {
    INFO("mount z = " << z);
    sim::RobotWorld world(test::scenario_from("sensor: {mount_position_m: [0, 0, " + std::to_string(z) + "]}"));
    test::push(world, 0, 0, 0.2);
    controllers::RangeScan scan;
    world.sense(scan);
    for (std::size_t i = 0; i < scan.range_m.size(); ++i) CHECK(scan.range_m[i] == scan.max_range_m);
  }
}

TEST_CASE("a ray passing beside a box reads max range, never a phantom hit on the face's plane", "[sim][sensor]") {
  // Bullet's default ray-versus-convex test (subsimplex) reported this ray as hitting the
  // plane of the box's face x = 0.7, 0.29 m beyond the box's corner (found by the culling
  // test below); the sensor uses the GJK ray cast.
  sim::RobotWorld world(test::scenario_from("obstacles: [{type: box, position_m: [1, 6], size_m: [0.6, 0.6, 0.5]}]"));
  const Eigen::Vector3d from(0.5789, 5.8365, 0.128);
  const double reads = world.sensor().cast(world.physics().bullet(), from, {std::cos(-1.2046), std::sin(-1.2046), 0.0});
  CHECK(reads == world.sensor().config().max_range_m);
  // And the face itself, straight on and at a slant, where it is.
  CHECK_THAT(world.sensor().cast(world.physics().bullet(), {0.5, 6.1, 0.1}, {1, 0, 0}), WithinAbs(0.2, 1e-3));
  const Eigen::Vector3d slant(std::cos(-0.5), std::sin(-0.5), 0.0);
  CHECK_THAT(world.sensor().cast(world.physics().bullet(), {0.5, 6.1, 0.1}, slant), WithinAbs(0.2 / slant.x(), 1e-3));
}

TEST_CASE("prisms (convex and concave) and meshes are seen by the rays", "[sim][sensor]") {
  // A U-shaped prism opening toward the robot: the ray ahead enters the notch and meets
  // its back wall at x = 1.45, while rays at +-30 deg meet the arms.
  sim::RobotWorld world(test::scenario_from(
      "robot: {start: {position_m: [1, 6], yaw_deg: 0}}\n"
      "obstacles:\n"
      "  - {type: prism, position_m: [1.25, 6], polygon_m: [[0, -0.3], [0.3, -0.3], [0.3, 0.3], [0, 0.3],"
      " [0, 0.1], [0.2, 0.1], [0.2, -0.1], [0, -0.1]], height_m: 0.4}\n"
      "  - {type: mesh, file: meshes/unit_cube.obj, position_m: [0.5, 5.9], scale: 0.2}\n"));
  test::push(world, 0, 0, 0.2);
  controllers::RangeScan scan;
  world.sense(scan);
  const Eigen::Vector3d origin = world.robot().chassis_transform() * world.sensor().config().mount_position_m;
  CHECK_THAT(scan.range_m[ray_near(scan, 0.0)], WithinAbs(1.45 - origin.x(), 2e-3));
  CHECK(scan.range_m[ray_near(scan, std::numbers::pi / 6)] < 0.45 / std::cos(std::numbers::pi / 6));
  // The cube mesh spans x in [0.5, 0.7] behind the robot: the ray behind reads its face.
  CHECK_THAT(scan.range_m[ray_near(scan, std::numbers::pi)], WithinAbs(origin.x() - 0.7, 2e-3));
}

TEST_CASE("sensor noise is seeded: same seed same scan, another seed another", "[sim][sensor]") {
  auto scan_with_seed = [](int seed) {
    sim::RobotWorld world(
        test::scenario_from("seed: " + std::to_string(seed) +
                            "\nsensor: {noise_stddev_m: 0.01}\nrobot: {start: {position_m: [1, 1], yaw_deg: 0}}\n"
                            "obstacles: [{type: box, position_m: [1.4, 1], size_m: [0.2, 2, 0.5]}]"));
    controllers::RangeScan scan;
    world.sense(scan);
    return scan.range_m;
  };
  CHECK(scan_with_seed(3) == scan_with_seed(3));
  CHECK(scan_with_seed(3) != scan_with_seed(4));
}

TEST_CASE("the culling sensor reads exactly what casting every ray reads", "[sim][sensor]") {
  // paper_obstacles has a box, a concave prism (compound), a rotated box and a mesh.
  const sim::Scenario scenario = test::world_file("paper_obstacles.yaml", {"duration_s=60", "mission.laps=0"});
  // Poses recorded from a run, at the frame rate (10 a second)...
  std::vector<Eigen::Isometry3d> poses;
  {
    test::TempDir dir;
    sim::Simulation simulation(scenario);
    sim::RunOptions options;
    options.out_dir = dir.path();
    options.on_frame = [&poses](const sim::Simulation& s, double) { poses.push_back(s.engine().chassis_transform()); };
    simulation.run(options);
  }
  REQUIRE(poses.size() >= 600);
  // ...and seeded random ones, tilted a little: over the whole workspace, and around the
  // obstacles (some inside their bounding boxes).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Vector2d low = scenario.workspace.min_m, high = scenario.workspace.max_m;
  for (int i = 0; i < 4000; ++i) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    Eigen::Vector2d xy(low.x() + (high.x() - low.x()) * unit(rng), low.y() + (high.y() - low.y()) * unit(rng));
    if (i % 2 == 0) {  // half of them within 0.8 m of an obstacle
      const auto& o = scenario.obstacles[static_cast<std::size_t>(i / 2) % scenario.obstacles.size()];
      xy = o.position_m + Eigen::Vector2d(1.6 * (unit(rng) - 0.5), 1.6 * (unit(rng) - 0.5));
    }
    X.translation() = Eigen::Vector3d(xy.x(), xy.y(), 0.02 + 0.1 * unit(rng));
    X.linear() = (Eigen::AngleAxisd(2 * std::numbers::pi * unit(rng), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(0.1 * (unit(rng) - 0.5), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(0.1 * (unit(rng) - 0.5), Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    poses.push_back(X);
  }
  sim::RobotWorld world(scenario);
  sim::RangeSensor culling(scenario.sensor, 1);
  sim::RangeSensor naive(scenario.sensor, 1);
  naive.set_culling(false);
  controllers::RangeScan a, b;
  std::size_t differing = 0, with_hits = 0;
  for (const auto& X : poses) {
    culling.scan(world.physics().bullet(), X, 0.0, a);
    naive.scan(world.physics().bullet(), X, 0.0, b);
    if (a.range_m != b.range_m || a.angle_rad != b.angle_rad) {
      ++differing;
      for (std::size_t i = 0; i < a.range_m.size(); ++i) {
        if (a.range_m[i] != b.range_m[i]) {
          UNSCOPED_INFO("pose " << X.translation().transpose() << " ray " << i << ": " << a.range_m[i] << " vs "
                                << b.range_m[i]);
        }
      }
    }
    if (std::any_of(b.range_m.begin(), b.range_m.end(), [&](double r) { return r < b.max_range_m; })) ++with_hits;
  }
  CHECK(differing == 0);
  CHECK(with_hits > 1000);  // the comparison covers plenty of hits
  // And the point of it: far fewer rays reach Bullet.
  CHECK(culling.rays_cast() < naive.rays_cast() / 2);
}
