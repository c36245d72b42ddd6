// The kinematic engine: the paper's idealised robot behind the same interface as the
// Bullet robot. Its own motion and rays, and how closely it agrees with Bullet.
#include "sim/engine/kinematic_engine.hpp"

#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "controllers/core/angles.hpp"
#include "sim/engine/bullet_engine.hpp"
#include "sim/engine/footprint_world.hpp"
#include "sim/run/simulation.hpp"
#include "sim/world/obstacle_footprint.hpp"
#include "sim/world/workspace_walls.hpp"
#include "tests/support/run_simulation.hpp"
#include "tests/support/tiny_world.hpp"

using namespace protean;
using Catch::Matchers::WithinAbs;

namespace {

/// Drives `engine` for `duration_s` with `request` through the scenario's command limiter
/// at its control rate, as a run does.
void drive_limited(sim::Engine& engine, const sim::Scenario& scenario, const controllers::DriveCommand& request,
                   double duration_s) {
  const auto& c = scenario.controller;
  controllers::CommandLimiter limiter({c.cruise_speed_mps, controllers::deg_to_rad(c.max_yaw_rate_degps),
                                       c.max_accel_mps2, controllers::deg_to_rad(c.max_yaw_accel_degps2)});
  const std::int64_t control_every = engine.step_hz() / c.rate_hz;
  const double control_dt = 1.0 / static_cast<double>(c.rate_hz);
  const auto steps = static_cast<std::int64_t>(std::llround(duration_s * static_cast<double>(engine.step_hz())));
  for (std::int64_t k = 0; k < steps; ++k) {
    if (k % control_every == 0) {
      engine.set_wheel_targets(
          controllers::wheel_speeds_for(limiter.limit(request, control_dt), engine.drive_geometry()));
    }
    engine.step();
  }
}

/// `polygon` grown outward by `d_m` (each vertex moved along its corner's miter).
std::vector<Eigen::Vector2d> grow(const std::vector<Eigen::Vector2d>& polygon, double d_m) {
  double area2 = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto& a = polygon[i];
    const auto& b = polygon[(i + 1) % polygon.size()];
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  const double outward = area2 > 0 ? 1.0 : -1.0;  // counter-clockwise: outward is to the right
  std::vector<Eigen::Vector2d> result;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto& prev = polygon[(i + polygon.size() - 1) % polygon.size()];
    const auto& p = polygon[i];
    const auto& next = polygon[(i + 1) % polygon.size()];
    const Eigen::Vector2d e0 = (p - prev).normalized(), e1 = (next - p).normalized();
    const Eigen::Vector2d n0(outward * e0.y(), -outward * e0.x()), n1(outward * e1.y(), -outward * e1.x());
    result.push_back(p + d_m * (n0 + n1) / (1.0 + n0.dot(n1)));
  }
  return result;
}

}  // namespace

TEST_CASE("the kinematic robot drives exact straight lines and circles about its axle", "[kinematic]") {
  const sim::Scenario scenario = test::scenario_from("robot: {start: {position_m: [2, 3], yaw_deg: 30}}\n");
  sim::KinematicEngine engine(scenario);
  const double d = engine.description().footprint().turn_centre_x_m;
  const auto start = engine.pose();
  CHECK_THAT(start.x_m, WithinAbs(2.0, 1e-12));
  CHECK_THAT(start.y_m, WithinAbs(3.0, 1e-12));

  // The run's ticks are all at 20 Hz (sensing, control, rows) or 10 Hz (frames): the
  // engine steps at 20 Hz, whatever physics_hz says.
  REQUIRE(engine.step_hz() == 20);
  engine.set_wheel_targets(controllers::wheel_speeds_for({0.25, 0.0}, engine.drive_geometry()));
  for (int k = 0; k < 200; ++k) engine.step();  // 10 s
  const auto line = engine.pose();
  CHECK_THAT(line.x_m, WithinAbs(2.0 + 2.5 * std::cos(controllers::deg_to_rad(30)), 1e-9));
  CHECK_THAT(line.y_m, WithinAbs(3.0 + 2.5 * std::sin(controllers::deg_to_rad(30)), 1e-9));
  CHECK_THAT(engine.time_s(), WithinAbs(10.0, 1e-12));
  CHECK(engine.body_velocity().forward_mps == 0.25);

  // One full turn in 10 s: the axle comes back to where it was, and so does the pose.
  const double w = 2.0 * std::numbers::pi / 10.0;
  engine.set_wheel_targets(controllers::wheel_speeds_for({0.25, w}, engine.drive_geometry()));
  for (int k = 0; k < 100; ++k) engine.step();
  // Half a turn: the axle is a diameter (2 v / w) across, the heading reversed.
  const auto half = engine.pose();
  const Eigen::Vector2d axle_start =
      line.position_m() + d * Eigen::Vector2d(std::cos(line.yaw_rad), std::sin(line.yaw_rad));
  const Eigen::Vector2d axle_half =
      half.position_m() + d * Eigen::Vector2d(std::cos(half.yaw_rad), std::sin(half.yaw_rad));
  CHECK_THAT((axle_half - axle_start).norm(), WithinAbs(2.0 * 0.25 / w, 1e-9));
  CHECK_THAT(std::abs(std::remainder(half.yaw_rad - line.yaw_rad, 2 * std::numbers::pi)),
             WithinAbs(std::numbers::pi, 1e-9));
  CHECK_THAT(engine.body_velocity().lateral_mps, WithinAbs(-d * w, 1e-12));
  for (int k = 0; k < 100; ++k) engine.step();
  const auto full = engine.pose();
  CHECK_THAT(full.x_m, WithinAbs(line.x_m, 1e-9));
  CHECK_THAT(full.y_m, WithinAbs(line.y_m, 1e-9));

  // The wheels' top speed bounds it as the motors bound the Bullet robot.
  engine.set_wheel_targets({100.0, 100.0});
  CHECK_THAT(engine.body_velocity().forward_mps,
             WithinAbs(engine.description().max_wheel_speed_radps * engine.description().wheel_radius_m, 1e-12));
  CHECK_FALSE(engine.wheel(sim::WheelSide::left).has_value());
  CHECK_FALSE(engine.fault().has_value());
  CHECK_FALSE(engine.joint_offset_error_m().has_value());
}

TEST_CASE("the kinematic robot's body touches an obstacle when its footprint overlaps the obstacle's", "[kinematic]") {
  // patrol_bot reaches 0.15 m ahead of its chassis frame.
  auto at = [](double x) {
    return test::scenario_from(
        "robot: {start: {position_m: [" + std::to_string(x) +
        ", 0], yaw_deg: 0}}\nobstacles:\n  - {type: box, position_m: [1.0, 0], size_m: [0.2, 0.2, 0.3]}\n");
  };
  CHECK(sim::KinematicEngine(at(0.75)).touches_obstacle());  // front at 0.90 = the box's face
  CHECK(sim::KinematicEngine(at(1.0)).touches_obstacle());   // inside
  CHECK_FALSE(sim::KinematicEngine(at(0.70)).touches_obstacle());
  // Driving into it: touching from the step in which the front reaches the face, and on
  // through it. It reaches it at 1.0 s, the end of the 20th step: the 20th or the 21st.
  sim::KinematicEngine engine(at(0.5));
  engine.set_wheel_targets(controllers::wheel_speeds_for({0.25, 0.0}, engine.drive_geometry()));
  int first_touch = -1;
  for (int k = 0; k < 40 && first_touch < 0; ++k) {
    engine.step();
    if (engine.touches_obstacle()) first_touch = k + 1;
  }
  CHECK(first_touch >= 20);
  CHECK(first_touch <= 21);
}

TEST_CASE("the kinematic robot's footprint is swept along each step: no touch between steps is missed", "[kinematic]") {
  // One step a second, turning in place at 1 rad/s: the front-left corner sweeps a
  // radian about the axle each step. A 4 mm pillar just inside the corner's circle, half
  // way along the sweep, lies outside the body at both ends of the step: only the sweep
  // meets it.
  const std::string rates =
      "sensor: {rate_hz: 1}\ncontroller: {rate_hz: 1}\noutput: {trajectory_rate_hz: 1, frame_rate_hz: 1}\n";
  const sim::Scenario bare = test::scenario_from("robot: {start: {position_m: [0, 0], yaw_deg: 0}}\n" + rates);
  const controllers::BodyFootprint f = sim::KinematicEngine(bare).description().footprint();
  const Eigen::Vector2d corner_A(f.front_m - f.turn_centre_x_m, f.half_width_m);  // from the axle's middle
  const double corner_angle = std::atan2(corner_A.y(), corner_A.x());
  auto world = [&](double radius_m, double yaw_deg) {
    const double a = corner_angle + 0.5;
    const Eigen::Vector2d axle(6.0, 6.0);  // it stays there
    const Eigen::Vector2d pillar = axle + radius_m * Eigen::Vector2d(std::cos(a), std::sin(a));
    // The pose point sits turn_centre_x_m behind the axle.
    const Eigen::Vector2d start =
        axle - f.turn_centre_x_m * Eigen::Vector2d(std::cos(controllers::deg_to_rad(yaw_deg)),
                                                   std::sin(controllers::deg_to_rad(yaw_deg)));
    return test::scenario_from("robot: {start: {position_m: [" + std::to_string(start.x()) + ", " +
                               std::to_string(start.y()) + "], yaw_deg: " + std::to_string(yaw_deg) + "}}\n" + rates +
                               "obstacles:\n  - {type: box, position_m: [" + std::to_string(pillar.x()) + ", " +
                               std::to_string(pillar.y()) + "], size_m: [0.004, 0.004, 0.3]}\n");
  };
  const double inside_m = corner_A.norm() - 0.004;
  const double end_yaw_deg = controllers::rad_to_deg(1.0);
  INFO("footprint front " << f.front_m << ", back " << f.back_m << ", half width " << f.half_width_m << ", axle at "
                          << f.turn_centre_x_m << "; corner at " << corner_angle << " rad, " << corner_A.norm()
                          << " m");
  CHECK_FALSE(sim::KinematicEngine(world(inside_m, 0.0)).touches_obstacle());
  CHECK_FALSE(sim::KinematicEngine(world(inside_m, end_yaw_deg)).touches_obstacle());
  sim::KinematicEngine turning(world(inside_m, 0.0));
  REQUIRE(turning.step_hz() == 1);
  turning.set_wheel_targets(controllers::wheel_speeds_for({0.0, 1.0}, turning.drive_geometry()));
  turning.step();
  CHECK_THAT(turning.pose().yaw_rad, WithinAbs(1.0, 1e-9));
  CHECK(turning.touches_obstacle());
  turning.step();  // the next radian sweeps clear of it
  CHECK_FALSE(turning.touches_obstacle());
  // Just outside the corner's circle, the sweep never meets it.
  sim::KinematicEngine clear(world(corner_A.norm() + 0.004, 0.0));
  clear.set_wheel_targets(controllers::wheel_speeds_for({0.0, 1.0}, clear.drive_geometry()));
  clear.step();
  CHECK_FALSE(clear.touches_obstacle());
}

TEST_CASE("kinematic rays read what Bullet's rays read against boxes, prisms, meshes and walls", "[kinematic]") {
  const sim::Scenario scenario = test::world_file("paper_obstacles.yaml", {"duration_s=120"});
  // Poses the Bullet robot passed through, near the obstacles and far from them.
  std::vector<Eigen::Isometry3d> poses;
  {
    sim::Simulation simulation(scenario);
    test::TempDir dir;
    sim::RunOptions options;
    options.out_dir = dir.path();
    options.on_frame = [&poses](const sim::Simulation& s, double) { poses.push_back(s.engine().chassis_transform()); };
    simulation.run(options);
  }
  REQUIRE(poses.size() > 1000);
  sim::RobotWorld bullet(scenario);
  sim::RangeSensor sensor(scenario.sensor, 1);
  const auto solids = sim::solid_obstacles(scenario.workspace, scenario.obstacles);
  const sim::FootprintWorld outlines(solids);
  // Bullet's hulls and meshes carry a 1 mm margin: a ray that runs along a face within
  // it hits early. The outlines grown by 2 mm bound Bullet's reading from below.
  std::vector<sim::ObstacleConfig> grown;
  for (std::size_t i = 0; i < solids.size(); ++i) {
    const sim::ObstacleOutline outline = sim::obstacle_outline(solids[i], i);
    sim::ObstacleConfig o;
    o.type = sim::ObstacleType::prism;
    o.polygon_m = grow(outline.polygon_m, 0.002);
    o.height_m = outline.top_m;
    grown.push_back(o);
  }
  const sim::FootprintWorld grown_outlines(grown);
  // Bullet rounds a box's vertical edges by its collision margin (0.04 m, Bullet's default
  // for boxes, which sim/world/obstacle_shapes keeps): rays that meet a box within that
  // of an edge are compared apart.
  std::vector<Eigen::Vector2d> box_corners;
  for (const auto& o : sim::solid_obstacles(scenario.workspace, scenario.obstacles)) {
    if (o.type != sim::ObstacleType::box) continue;
    for (const auto& p : sim::obstacle_footprint(o, 0)) box_corners.push_back(p);
  }
  auto near_box_edge = [&](const Eigen::Vector2d& p) {
    for (const auto& c : box_corners) {
      if ((p - c).norm() < 0.045) return true;
    }
    return false;
  };
  controllers::RangeScan scan;
  double worst = 0.0, worst_near_edges = 0.0;
  int hits = 0, near_edges = 0, grazing = 0;
  for (const auto& X : poses) {
    sensor.scan(bullet.physics().bullet(), X, 0.0, scan);
    const Eigen::Vector3d origin = X * scenario.sensor.mount_position_m;
    const double yaw = std::atan2(X.linear()(1, 0), X.linear()(0, 0));
    for (std::size_t i = 0; i < scan.range_m.size(); ++i) {
      const double a = yaw + scan.angle_rad[i];
      const Eigen::Vector2d direction(std::cos(a), std::sin(a));
      const double max_range = scenario.sensor.max_range_m;
      const double min_range = scenario.sensor.min_range_m;
      double range = outlines.cast(origin.head<2>(), direction, origin.z(), max_range);
      if (range < max_range) range = std::max(range, min_range);
      double early = grown_outlines.cast(origin.head<2>(), direction, origin.z(), max_range);
      if (early < max_range) early = std::max(early, min_range);
      // How far Bullet's reading lies outside [early, range].
      const double difference = std::max({0.0, early - scan.range_m[i], scan.range_m[i] - range});
      const bool hit = std::min(range, scan.range_m[i]) < scenario.sensor.max_range_m;
      hits += hit;
      if (hit && near_box_edge(origin.head<2>() + std::min(range, scan.range_m[i]) * direction)) {
        ++near_edges;
        // A ray that grazes the rounded edge misses it and reads max range; any other
        // reading near an edge lies within the rounding of it.
        if (scan.range_m[i] >= scenario.sensor.max_range_m) {
          ++grazing;
        } else {
          worst_near_edges = std::max(worst_near_edges, difference);
        }
      } else {
        worst = std::max(worst, difference);
      }
    }
  }
  INFO("worst reading outside the bounds " << worst << " m over " << hits - near_edges << " hits; " << worst_near_edges
                                           << " m over " << near_edges - grazing << " hits near a box edge, and "
                                           << grazing << " that graze one and read max range");
  CHECK(hits > 1000);
  CHECK(hits - near_edges > 1000);  // enough readings away from box edges for the check below
  // Elsewhere Bullet reads between the outline and the outline grown by 2 mm (to 0.1 mm).
  CHECK(worst < 0.0001);
  // Near an edge a reading may lie beyond the sharp outline by no more than the rounding's
  // radius, the 0.04 m margin (measured: 0.0143 m over 203 hits); and few rays graze the
  // rounded edge and miss it (measured: 12 of 215).
  CHECK(near_edges - grazing > 100);
  CHECK(worst_near_edges < 0.04);
  CHECK(grazing < 0.15 * near_edges);
}

TEST_CASE("a scan cast at once reads what each of its rays cast alone reads, bit for bit", "[kinematic]") {
  const sim::Scenario scenario = test::world_file("paper_obstacles.yaml", {});
  sim::FootprintWorld world(sim::solid_obstacles(scenario.workspace, scenario.obstacles));
  // Two other robots as movers, one across the crate at (1, 6).
  const std::vector<sim::FootprintWorld::Mover> movers{{{{0.8, 5.2}, {1.2, 5.2}, {1.2, 5.5}, {0.8, 5.5}}, -1.0, 1.0},
                                                       {{{3.0, 3.0}, {3.3, 3.1}, {3.2, 3.4}, {2.9, 3.3}}, -1.0, 1.0}};
  world.set_movers(movers);
  std::vector<Eigen::Vector2d> directions;
  for (int i = 0; i < 72; ++i) directions.emplace_back(std::cos(i * M_PI / 36.0), std::sin(i * M_PI / 36.0));
  std::vector<double> ranges(directions.size());
  int hits = 0, misses = 0;
  for (const double max_range_m : {0.5, 3.0}) {
    for (double x = 0.05; x < 12.0; x += 0.37) {
      for (double y = 0.05; y < 12.0; y += 0.41) {
        const Eigen::Vector2d origin(x, y);
        world.cast_scan(origin, directions, 0.1, max_range_m, ranges);
        for (std::size_t i = 0; i < directions.size(); ++i) {
          const double alone = world.cast(origin, directions[i], 0.1, max_range_m);
          if (ranges[i] != alone)
            FAIL("at (" << x << ", " << y << ") ray " << i << ": " << ranges[i] << " against " << alone);
          (alone < max_range_m ? hits : misses) += 1;
        }
      }
    }
  }
  // Both kinds were met (the walls, the obstacles and the movers hit; open floor missed).
  CHECK(hits > 5000);
  CHECK(misses > 10000);
}

TEST_CASE("on a straight line and on arcs at the default limits the kinematic and Bullet robots agree", "[kinematic]") {
  const sim::Scenario scenario = test::scenario_from("robot: {start: {position_m: [0, 0], yaw_deg: 0}}\n");
  struct Case {
    controllers::DriveCommand request;
    double duration_s;
  };
  for (const Case c :
       {Case{{0.25, 0.0}, 20.0}, Case{{0.25, 0.25}, 20.0}, Case{{0.25, -0.5}, 10.0}, Case{{0.1, 0.5}, 10.0}}) {
    INFO("v " << c.request.v_mps << " m/s, omega " << c.request.omega_radps << " rad/s");
    sim::BulletEngine bullet(scenario);
    sim::KinematicEngine kinematic(scenario);
    drive_limited(bullet, scenario, c.request, c.duration_s);
    drive_limited(kinematic, scenario, c.request, c.duration_s);
    const auto a = bullet.pose();
    const auto b = kinematic.pose();
    INFO("Bullet (" << a.x_m << ", " << a.y_m << ", " << a.yaw_rad << "), kinematic (" << b.x_m << ", " << b.y_m << ", "
                    << b.yaw_rad << ")");
    // The Bullet robot's wheel loops lag the command and its tyres scrub in turns.
    // Measured: after 5 m straight 0.5 mm and 7e-5 deg apart; after turning 5 rad on arcs
    // of 0.2-1 m radius 3.0-10.5 mm and 0.28-0.94 deg apart; forward speeds within
    // 5.9e-5 m/s. Bounds: straight 5 mm and 0.001 deg (10x); on the arcs 3 cm and 1.5 deg
    // (3x and 1.6x: what the scrubbing tyres really make, not worth a closer bound);
    // speeds 6e-4 m/s (10x).
    const bool straight = c.request.omega_radps == 0.0;
    CHECK((a.position_m() - b.position_m()).norm() < (straight ? 0.005 : 0.03));
    CHECK(std::abs(std::remainder(a.yaw_rad - b.yaw_rad, 2 * std::numbers::pi)) <
          controllers::deg_to_rad(straight ? 0.001 : 1.5));
    CHECK_THAT(bullet.body_velocity().forward_mps, WithinAbs(kinematic.body_velocity().forward_mps, 6e-4));
  }
}

TEST_CASE("without FTOs the kinematic and Bullet robots drive paper_empty's lap alike", "[kinematic]") {
  const std::vector<std::string> sets{"fto.enabled=false", "metrics.compare_with_fto_free=false",
                                      "output.render=false"};
  const auto bullet = test::run_simulation(test::world_file("paper_empty.yaml", sets));
  auto kinematic_sets = sets;
  kinematic_sets.push_back("physics.engine=kinematic");
  const auto kinematic = test::run_simulation(test::world_file("paper_empty.yaml", kinematic_sets));
  REQUIRE(bullet.result.status == sim::RunStatus::completed);
  REQUIRE(kinematic.result.status == sim::RunStatus::completed);
  const double lap_bullet = std::stod(bullet.laps.at(0).at(3));
  const double lap_kinematic = std::stod(kinematic.laps.at(0).at(3));
  INFO("lap " << lap_bullet << " s on Bullet, " << lap_kinematic << " s kinematic");
  // Laps are timed to the 0.05 s control tick; measured: equal (160.9 s both). Within two
  // ticks (0.06 % of the lap).
  CHECK_THAT(lap_kinematic, WithinAbs(lap_bullet, 0.1 + 1e-9));
  // The same path: at every recorded time, the two robots within 2 cm (measured: 11.5 mm
  // at the paper's 120 Hz; the test prints it).
  double worst = 0.0;
  const std::size_t n = std::min(bullet.rows.size(), kinematic.rows.size());
  for (std::size_t i = 0; i < n; ++i) {
    worst = std::max(
        worst, std::hypot(bullet.rows[i].x_m - kinematic.rows[i].x_m, bullet.rows[i].y_m - kinematic.rows[i].y_m));
  }
  INFO("worst distance between the two at equal times " << worst << " m");
  CHECK(worst < 0.02);
  WARN("paper_empty without FTOs: lap " << lap_bullet << " s on Bullet, " << lap_kinematic
                                        << " s kinematic; the paths at most " << worst << " m apart at equal times");
  CHECK(kinematic.result.collisions == 0);
}

TEST_CASE("a kinematic run writes the same files with the wheel columns empty", "[kinematic]") {
  test::TempDir dir;
  const sim::Scenario scenario = test::world_file(
      "paper_obstacles.yaml", {"physics.engine=kinematic", "duration_s=30", "metrics.compare_with_fto_free=false"});
  sim::Simulation simulation(scenario);
  sim::RunOptions options;
  options.out_dir = dir.path();
  const sim::RunResult result = sim::run_scenario(scenario, simulation, options);
  CHECK(result.status == sim::RunStatus::duration_reached);
  CHECK_FALSE(result.max_joint_offset_error_m.has_value());
  const auto rows = test::read_csv(dir.path() + "/trajectory.csv");
  REQUIRE(rows.size() == 600);
  for (const auto& row : rows) {
    REQUIRE(row.size() == 27);
    for (std::size_t c = 7; c <= 18; ++c) CHECK(row[c].empty());
    CHECK_FALSE(row[1].empty());
    CHECK_FALSE(row[19].empty());
  }
  // Same scenario, same seed: the same run.
  test::TempDir again;
  sim::Simulation second(scenario);
  options.out_dir = again.path();
  sim::run_scenario(scenario, second, options);
  std::ifstream a(dir.path() + "/trajectory.csv"), b(again.path() + "/trajectory.csv");
  CHECK(std::string(std::istreambuf_iterator<char>(a), {}) == std::string(std::istreambuf_iterator<char>(b), {}));
}
