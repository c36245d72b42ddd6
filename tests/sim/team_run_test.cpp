// Teams: where the robots start, robots that see and touch each other, and a team's run
// (sim/run/team_layout.hpp, sim/run/team_run.hpp).
#include "sim/run/team_run.hpp"

#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "sim/engine/kinematic_engine.hpp"
#include "sim/metrics/perimeter_watch.hpp"
#include "sim/run/team_layout.hpp"
#include "sim/run/trajectory_columns.hpp"
#include "sim/text/scenario_error.hpp"
#include "tests/support/run_process.hpp"
#include "tests/support/tiny_world.hpp"

using namespace protean;
using Catch::Matchers::WithinAbs;
namespace fs = std::filesystem;

namespace {
const controllers::BodyFootprint kBody{};  // patrol_bot's: 0.3 m long, 0.31 m wide
}

TEST_CASE("a team of three on the paper's square: a third of the loop apart, each from the waypoint ahead", "[team]") {
  // The loop (1,1) (1,11) (11,11) (11,1) is 40 m long; robot 0 starts on its first
  // waypoint, so robot 1 stands 13.33 m along, 3.33 m into the top side, robot 2 26.67 m
  // along, 6.67 m down the right side.
  const auto robots = sim::team_robot_scenarios(test::scenario_from("team: {size: 3}\n"), kBody);
  REQUIRE(robots.size() == 3);
  CHECK(robots[0].robot.start_position_m == Eigen::Vector2d(1, 1));
  CHECK_THAT(robots[1].robot.start_position_m.x(), WithinAbs(1.0 + 10.0 / 3.0, 1e-9));
  CHECK_THAT(robots[1].robot.start_position_m.y(), WithinAbs(11.0, 1e-9));
  CHECK_THAT(robots[1].robot.start_yaw_deg, WithinAbs(0.0, 1e-9));
  CHECK_THAT(robots[2].robot.start_position_m.x(), WithinAbs(11.0, 1e-9));
  CHECK_THAT(robots[2].robot.start_position_m.y(), WithinAbs(11.0 - 20.0 / 3.0, 1e-9));
  CHECK_THAT(robots[2].robot.start_yaw_deg, WithinAbs(-90.0, 1e-9));
  CHECK(robots[1].mission.waypoints_m.front() == Eigen::Vector2d(11, 11));
  CHECK(robots[2].mission.waypoints_m.front() == Eigen::Vector2d(11, 1));
  CHECK(robots[1].mission.waypoints_m.size() == 4);
  CHECK(robots[0].seed + 2 == robots[2].seed);
  CHECK(robots[1].fto.seed_xy != robots[0].fto.seed_xy);
  for (const auto& r : robots) CHECK(r.team.size == 1);
}

TEST_CASE("a team's robot is moved on along the loop off an obstacle, or the team is refused", "[team]") {
  // Robot 1 of two would stand on (11, 11) facing -y, its body reaching x 11.155 m: a box
  // from x 11.15 m beside the corner moves it 0.35 m on, clear of the box's y 10.85 m.
  const auto moved = sim::team_robot_scenarios(
      test::scenario_from(
          "team: {size: 2}\nobstacles: [{type: box, position_m: [11.3, 11], size_m: [0.3, 0.3, 0.5]}]\n"),
      kBody);
  CHECK_THAT(moved[1].robot.start_position_m.x(), WithinAbs(11.0, 1e-9));
  CHECK_THAT(moved[1].robot.start_position_m.y(), WithinAbs(10.65, 1e-9));
  CHECK(moved[1].mission.waypoints_m.front() == Eigen::Vector2d(11, 1));
  // A wall beside the whole right side: no clear place within half the spacing.
  CHECK_THROWS_WITH(
      sim::team_robot_scenarios(
          test::scenario_from(
              "team: {size: 2}\nobstacles: [{type: box, position_m: [11.1, 6], size_m: [0.1, 10, 0.5]}]\n"),
          kBody),
      Catch::Contains("team.size") && Catch::Contains("no place for robot 1"));
  CHECK_THROWS_AS(sim::team_robot_scenarios(test::scenario_from("team: {size: 2}\nmission: {loop: false}\n"), kBody),
                  sim::ScenarioError);
  // Bullet cannot hold a team yet: refused, naming the key.
  CHECK_THROWS_WITH(sim::TeamRun(test::scenario_from("team: {size: 2}\n")),
                    Catch::Contains("team.size") && Catch::Contains("kinematic"));
}

TEST_CASE("the kinematic engine's rays hit another robot, and its body touches one", "[team]") {
  sim::KinematicEngine engine(test::scenario_from("physics: {engine: kinematic}\nfto: {enabled: false}\n"));
  // The robot at (1, 1) facing +y; a robot's body 0.3 m ahead of its sensor.
  controllers::RangeScan scan;
  engine.sense(scan);
  for (const double r : scan.range_m) CHECK(r == scan.max_range_m);  // the empty square
  const controllers::Pose2 ahead{1.0, 1.6, 0.0};
  const std::vector<sim::OtherRobot> others{{controllers::footprint_corners_W(kBody, ahead)}};
  engine.set_other_robots(others);
  engine.sense(scan);
  double nearest = scan.max_range_m;
  for (const double r : scan.range_m) nearest = std::min(nearest, r);
  CHECK(nearest < scan.max_range_m);
  // Driving at it: the bodies meet within a second (0.3 m apart at 0.5 m/s).
  bool touched = false;
  engine.set_wheel_targets(controllers::wheel_speeds_for({0.5, 0.0}, engine.drive_geometry()));
  for (int i = 0; i < 40 && !touched; ++i) {
    engine.step();
    touched = engine.touches_obstacle();
  }
  CHECK(touched);
}

TEST_CASE("cyclic teams of 2 and 3 keep their spacing: every section's worst idleness is lap / N within 5 %",
          "[team]") {
  for (const int n : {2, 3}) {
    test::TempDir dir;
    const auto scenario =
        test::scenario_from("physics: {engine: kinematic}\nfto: {enabled: false}\nteam: {size: " + std::to_string(n) +
                            "}\nmission: {laps: 3}\n");
    sim::TeamRun team(scenario);
    sim::RunOptions options;
    options.out_dir = dir.path();
    const auto result = team.run(options);
    INFO("team of " << n << ": " << result.message);
    REQUIRE(result.status == sim::RunStatus::completed);
    CHECK(result.collisions == 0);
    std::ifstream in(fs::path(dir.path()) / "team.json");
    const auto json = nlohmann::json::parse(in);
    CHECK(json["size"] == n);
    CHECK(json["robots"].size() == static_cast<std::size_t>(n));
    // Every robot's tracks, one patrol; the lap from robot 0's laps.csv.
    std::vector<sim::metrics::RobotTrack> tracks;
    for (int k = 0; k < n; ++k) {
      const auto c = sim::read_csv_columns(fs::path(dir.path()) / ("robot" + std::to_string(k)) / "trajectory.csv",
                                           {"t_s", "x_m", "y_m"});
      auto& track = tracks.emplace_back();
      for (std::size_t i = 0; i < c[0].size(); ++i) track.push_back({c[0][i], {c[1][i], c[2][i]}});
    }
    const auto laps = sim::read_csv_columns(fs::path(dir.path()) / "robot0" / "laps.csv", {"duration_s"});
    double lap_s = 0.0;
    for (const double d : laps[0]) lap_s += d / static_cast<double>(laps[0].size());
    const auto watch = sim::metrics::perimeter_watch(scenario.mission.waypoints_m, 0.5, tracks, 0.5, 30.0,
                                                     tracks[0].front().t_s, tracks[0].back().t_s);
    REQUIRE(watch.idleness_worst_s);
    CHECK(*watch.idleness_worst_s <= 1.05 * lap_s / n);
    CHECK(*watch.idleness_worst_s >= 0.95 * lap_s / n);
  }
}
