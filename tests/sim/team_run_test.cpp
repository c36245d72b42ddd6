// Teams: where the robots start, robots that see and touch each other, and a team's run
// (sim/run/team_layout.hpp, sim/run/team_run.hpp).
#include "sim/run/team_run.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <utility>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "controllers/team/agmon_model.hpp"
#include "sim/engine/bullet_engine.hpp"
#include "sim/engine/kinematic_engine.hpp"
#include "sim/metrics/agmon_watch.hpp"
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

/// A team's whole run of `scenario`, its folders in `dir`.
sim::TeamResult run_team(const sim::Scenario& scenario, const test::TempDir& dir) {
  sim::TeamRun team(scenario);
  sim::RunOptions options;
  options.out_dir = dir.path();
  return team.run(options);
}

/// The team completed, each of its `robots` robots did its `laps` laps, and nothing touched.
void check_laps_done(const sim::TeamResult& result, std::size_t robots, std::int64_t laps) {
  INFO(result.message);
  CHECK(result.status == sim::RunStatus::completed);
  CHECK(result.collisions == 0);
  REQUIRE(result.robots.size() == robots);
  for (const auto& robot : result.robots) CHECK(robot.laps_completed == laps);
}

}  // namespace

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

TEST_CASE("a team's ambusher pools the robots' crossings at the sections they share", "[team]") {
  // A cyclic team of 3 on paper_empty: every robot drives the same loop from another
  // corner, so the team's ambusher has robot 0's sections, not three sets. Each section's
  // round hit (any robot within the spot) is at least its passage hit (one robot-lap).
  test::TempDir dir;
  auto scenario = test::scenario_from("physics: {engine: kinematic}\nteam: {size: 3}\nmission: {laps: 4}\n");
  const auto result = run_team(scenario, dir);
  REQUIRE(result.status == sim::RunStatus::completed);
  const auto json = nlohmann::json::parse(std::ifstream(fs::path(dir.path()) / "team.json"));
  const auto robot0 = nlohmann::json::parse(std::ifstream(fs::path(dir.path()) / "robot0" / "summary.json"));
  const auto& pooled = json["ambush_pooled"];
  CHECK(pooled["sections"] == robot0["metrics"]["ambush_sections"]);
  for (const char* part : {"in_sample", "out_of_sample"}) {
    INFO(part);
    REQUIRE(pooled[part].is_object());
    const double round = pooled[part]["weakest_round_hit"].get<double>();
    const double passage = pooled[part]["weakest_passage_hit"].get<double>();
    CHECK(round >= passage);
    CHECK((passage > 0.0 && round <= 1.0));
    CHECK(pooled[part]["median_round_hit"].get<double>() <= round);
  }
}

TEST_CASE("a partition team of two: each robot its own half of the loop, there and back, 0.6 m between", "[team]") {
  // The gap is patrol_bot's length (0.3 m) plus 0.3 m. Robot 0's stretch runs from 0.3 m
  // to 19.7 m along the 40 m loop: up the left side from (1, 1.3), past the corner (1, 11),
  // to (10.7, 11). Robot 1's from 20.3 m to 39.7 m: down the right side from (11, 10.7),
  // past (11, 1), to (1.3, 1).
  const auto robots = sim::team_robot_scenarios(test::scenario_from("team: {size: 2, strategy: partition}\n"), kBody);
  REQUIRE(robots.size() == 2);
  const auto near = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return (a - b).norm() < 1e-9; };
  CHECK(near(robots[0].robot.start_position_m, {1, 1.3}));
  CHECK_THAT(robots[0].robot.start_yaw_deg, WithinAbs(90.0, 1e-9));
  REQUIRE(robots[0].mission.waypoints_m.size() == 4);
  CHECK(near(robots[0].mission.waypoints_m[0], {1, 11}));
  CHECK(near(robots[0].mission.waypoints_m[1], {10.7, 11}));
  CHECK(near(robots[0].mission.waypoints_m[2], {1, 11}));
  CHECK(near(robots[0].mission.waypoints_m[3], {1, 1.3}));
  CHECK(near(robots[1].robot.start_position_m, {11, 10.7}));
  CHECK_THAT(robots[1].robot.start_yaw_deg, WithinAbs(-90.0, 1e-9));
  REQUIRE(robots[1].mission.waypoints_m.size() == 4);
  CHECK(near(robots[1].mission.waypoints_m[0], {11, 1}));
  CHECK(near(robots[1].mission.waypoints_m[1], {1.3, 1}));
  CHECK(near(robots[1].mission.waypoints_m[2], {11, 1}));
  CHECK(near(robots[1].mission.waypoints_m[3], {11, 10.7}));
  CHECK(robots[0].name == "unnamed");
  CHECK(robots[1].seed == robots[0].seed + 1);
  // Stretches shorter than twice the gap are refused: 4 robots on a 4 m loop get 1 m each.
  CHECK_THROWS_AS(
      sim::team_robot_scenarios(test::scenario_from("team: {size: 4, strategy: partition}\n"
                                                    "mission: {waypoints_m: [[1, 1], [1, 2], [2, 2], [2, 1]]}\n"),
                                kBody),
      sim::ScenarioError);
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
  // One robot's run of a team scenario would quietly drop the others: refused.
  CHECK_THROWS_WITH(sim::Simulation(test::scenario_from("team: {size: 2}\nphysics: {engine: kinematic}\n")),
                    Catch::Contains("team.size: expected 1 for one robot's run"));
}

TEST_CASE("the team's long form gives a robot its own start, patrol, avoider and FTOs, or is refused by key",
          "[team]") {
  // Robot 1 of three from (11, 1), facing its first waypoint, the loop the other way
  // round; robot 2 from the short form's place with its own avoider, FTOs off and a seed.
  const auto robots = sim::team_robot_scenarios(
      test::scenario_from("team:\n  size: 3\n  robots:\n    - {}\n"
                          "    - {start_position_m: [[11, 1]], waypoints_m: [[1, 1], [1, 11], [11, 11], [11, 1]]}\n"
                          "    - {avoider: bug2, fto: off, fto_seed_xy: [[0.25, 0.5]]}\n"),
      kBody);
  REQUIRE(robots.size() == 3);
  CHECK(robots[0].robot.start_position_m == Eigen::Vector2d(1, 1));
  CHECK(robots[1].robot.start_position_m == Eigen::Vector2d(11, 1));
  CHECK_THAT(robots[1].robot.start_yaw_deg, WithinAbs(180.0, 1e-9));  // toward (1, 1)
  CHECK(robots[1].mission.waypoints_m.front() == Eigen::Vector2d(1, 1));
  CHECK(robots[1].mission.waypoints_m[1] == Eigen::Vector2d(1, 11));
  CHECK_THAT(robots[2].robot.start_position_m.x(), WithinAbs(11.0, 1e-9));  // 26.67 m along, as the short form
  CHECK_THAT(robots[2].robot.start_position_m.y(), WithinAbs(11.0 - 20.0 / 3.0, 1e-9));
  CHECK(robots[2].controller.avoider == "bug2");
  CHECK_FALSE(robots[2].fto.enabled);
  CHECK(robots[2].fto.seed_xy == Eigen::Vector2d(0.25, 0.5));
  CHECK(robots[0].controller.avoider == "tangent_bug");
  for (const auto& r : robots) CHECK(r.team.robots.empty());
  // A start on another robot, more entries than robots, a one-point patrol: refused, by key.
  CHECK_THROWS_WITH(
      sim::team_robot_scenarios(
          test::scenario_from("team: {size: 2, robots: [{}, {start_position_m: [[1.1, 1.05]]}]}\n"), kBody),
      Catch::Contains("team.robots[1].start_position_m") && Catch::Contains("overlaps another robot"));
  CHECK_THROWS_WITH(test::scenario_from("team: {size: 1, robots: [{}, {}]}\n"),
                    Catch::Contains("team.robots") && Catch::Contains("at most team.size (1) entries"));
  CHECK_THROWS_WITH(test::scenario_from("team: {size: 2, robots: [{}, {waypoints_m: [[1, 1]]}]}\n"),
                    Catch::Contains("team.robots[1].waypoints_m") && Catch::Contains("one waypoint"));
}

TEST_CASE("two robots meeting head-on in the 1.2 m ring corridor get past each other on both engines", "[team]") {
  // worlds/team_corridor_headon.yaml: robot 1 goes the other way round the ring, so the two
  // meet face to face twice a lap. Every lap is done, nothing is touched, and they did meet:
  // their centres came within 1 m of each other while facing apart by more than 150 degrees
  // (the following guard stops a robot 0.2 m short of another's body).
  for (const auto engine : {sim::EngineKind::kinematic, sim::EngineKind::bullet}) {
    INFO((engine == sim::EngineKind::bullet ? "bullet" : "kinematic"));
    test::TempDir dir;
    auto scenario = sim::scenario::load_scenario_file(sim::scenario::worlds_dir() / "team_corridor_headon.yaml");
    scenario.physics.engine = engine;
    scenario.mission.laps = 2;
    check_laps_done(run_team(scenario, dir), 2, 2);
    std::vector<std::vector<std::vector<double>>> tracks;
    for (int k = 0; k < 2; ++k)
      tracks.push_back(sim::read_csv_columns(fs::path(dir.path()) / ("robot" + std::to_string(k)) / "trajectory.csv",
                                             {"x_m", "y_m", "yaw_rad"}));
    int meetings = 0;
    bool apart = true;
    const std::size_t rows = std::min(tracks[0][0].size(), tracks[1][0].size());
    for (std::size_t i = 0; i < rows; ++i) {
      const double d = std::hypot(tracks[0][0][i] - tracks[1][0][i], tracks[0][1][i] - tracks[1][1][i]);
      const double facing = std::abs(std::remainder(tracks[0][2][i] - tracks[1][2][i], 2.0 * M_PI));
      const bool met = d < 1.0 && facing > 150.0 * M_PI / 180.0;
      if (met && apart) {
        ++meetings;
        apart = false;
      }
      if (d > 1.5) apart = true;
    }
    CHECK(meetings >= 2);
  }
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

TEST_CASE("the Bullet engine's rays hit another robot where the kinematic engine's do, and its body touches one",
          "[team]") {
  const std::string yaml = "fto: {enabled: false}\n";
  sim::BulletEngine bullet(test::scenario_from(yaml));
  sim::KinematicEngine kinematic(test::scenario_from("physics: {engine: kinematic}\n" + yaml));
  // The robot at (1, 1) facing +y, its sensor on the chassis origin; another robot at
  // (1, 1.6) facing +x: its box spans y from 1.6 - 0.155 = 1.445, so the ray straight
  // ahead reads 0.445 m.
  const std::vector<sim::OtherRobot> others{{controllers::footprint_corners_W(kBody, {1.0, 1.6, 0.0})}};
  controllers::RangeScan alone, seen, expected, gone;
  bullet.sense(alone);
  for (const double r : alone.range_m) CHECK(r == alone.max_range_m);  // the empty square
  bullet.set_other_robots(others);
  kinematic.set_other_robots(others);
  bullet.sense(seen);
  kinematic.sense(expected);
  REQUIRE(seen.range_m.size() == expected.range_m.size());
  int hits = 0;
  for (std::size_t i = 0; i < seen.range_m.size(); ++i) {
    INFO("ray " << i << " at " << seen.angle_rad[i] << " rad");
    CHECK_THAT(seen.range_m[i], WithinAbs(expected.range_m[i], 1e-3));
    if (std::abs(seen.angle_rad[i]) < 1e-9) CHECK_THAT(seen.range_m[i], WithinAbs(0.445, 1e-3));
    hits += seen.range_m[i] < seen.max_range_m ? 1 : 0;
  }
  CHECK(hits >= 3);
  // Taken out again: the square is empty.
  bullet.set_other_robots({});
  bullet.sense(gone);
  for (const double r : gone.range_m) CHECK(r == gone.max_range_m);
  // Driving at it on the wheels: the bodies meet within two seconds (0.3 m apart).
  bullet.set_other_robots(others);
  bool touched = false;
  bullet.set_wheel_targets(controllers::wheel_speeds_for({0.5, 0.0}, bullet.drive_geometry()));
  for (int i = 0; i < 2 * bullet.step_hz() && !touched; ++i) {
    bullet.step();
    touched = bullet.touches_obstacle();
  }
  CHECK(touched);
}

TEST_CASE("Bullet teams: three robots with FTOs on the paper's square, and agmon turn-backs in the corridor ring",
          "[team][heavy]") {
  for (const std::string world : {"paper_empty.yaml", "team_corridor_ring.yaml"}) {
    INFO(world);
    test::TempDir dir;
    auto scenario = sim::scenario::load_scenario_file(sim::scenario::worlds_dir() / world);
    scenario.physics.engine = sim::EngineKind::bullet;
    scenario.team.size = 3;
    scenario.mission.laps = 2;
    if (world == "team_corridor_ring.yaml") {
      scenario.team.strategy = "agmon";
      scenario.team.agmon_intruder_s = 30.0;
    }
    check_laps_done(run_team(scenario, dir), 3, 2);
    const auto json = nlohmann::json::parse(std::ifstream(fs::path(dir.path()) / "team.json"));
    CHECK(json["engine"] == "bullet");
    if (world == "team_corridor_ring.yaml") CHECK(json["agmon"]["turns"].get<int>() > 0);
    // Every robot faced the single-robot adversaries; the team's figure is one robot's.
    bool sniper = false;
    for (const auto& entry : json["adversaries"]) {
      if (entry["figure"] != "firing_fraction_cv") continue;
      sniper = true;
      const int k = entry["robot"].get<int>();
      REQUIRE((k >= 0 && k < 3));
      const auto robot =
          nlohmann::json::parse(std::ifstream(fs::path(dir.path()) / ("robot" + std::to_string(k)) / "summary.json"));
      CHECK(entry["value"] == robot["metrics"]["firing_fraction_cv"]);
    }
    CHECK(sniper);
  }
}

namespace {

/// A team's run on paper_empty (kinematic) and its idleness: the worst of any section, and
/// the robots' mean lap over N.
struct TeamIdleness {
  sim::TeamResult result;
  double worst_s = 0.0;
  double lap_over_n_s = 0.0;
};

TeamIdleness team_idleness(const std::string& yaml, int n) {
  test::TempDir dir;
  const auto scenario = test::scenario_from("physics: {engine: kinematic}\n" + yaml);
  sim::TeamRun team(scenario);
  sim::RunOptions options;
  options.out_dir = dir.path();
  TeamIdleness out;
  out.result = team.run(options);
  std::vector<sim::metrics::RobotTrack> tracks;
  double laps_s = 0.0, a_s = 0.0, b_s = std::numeric_limits<double>::infinity();
  int laps = 0;
  for (int k = 0; k < n; ++k) {
    const fs::path robot = fs::path(dir.path()) / ("robot" + std::to_string(k));
    const auto c = sim::read_csv_columns(robot / "trajectory.csv", {"t_s", "x_m", "y_m"});
    auto& track = tracks.emplace_back();
    for (std::size_t i = 0; i < c[0].size(); ++i) track.push_back({c[0][i], {c[1][i], c[2][i]}});
    b_s = std::min(b_s, track.back().t_s);  // while every robot is on duty
    const auto lap_columns = sim::read_csv_columns(robot / "laps.csv", {"duration_s"});
    for (const double d : lap_columns[0]) {
      laps_s += d;
      ++laps;
    }
  }
  out.lap_over_n_s = laps_s / laps / n;
  const auto watch = sim::metrics::perimeter_watch(scenario.mission.waypoints_m, 0.5, tracks, 0.5, 30.0, a_s, b_s);
  REQUIRE(watch.idleness_worst_s);
  out.worst_s = *watch.idleness_worst_s;
  return out;
}

}  // namespace

TEST_CASE("cyclic teams of 2 and 3 keep their spacing: every section's worst idleness is lap / N within 5 %",
          "[team]") {
  for (const int n : {2, 3}) {
    const auto t =
        team_idleness("fto: {enabled: false}\nteam: {size: " + std::to_string(n) + "}\nmission: {laps: 3}\n", n);
    INFO("team of " << n << ": " << t.result.message);
    REQUIRE(t.result.status == sim::RunStatus::completed);
    CHECK(t.result.collisions == 0);
    CHECK(t.worst_s <= 1.05 * t.lap_over_n_s);
    CHECK(t.worst_s >= 0.95 * t.lap_over_n_s);
  }
}

TEST_CASE("partition teams of 2 and 4: a section waits a round trip of its stretch, twice cyclic's lap / N", "[team]") {
  // Worked by hand: a stretch is l = L / N - g long (L = 40 m, g = 0.6 m); a section near
  // a stretch's end is passed going out and again coming back, 2 (l - x) / v apart for a
  // section x from that end, so the worst idleness is about 2 l / v at v = 0.25 m/s:
  // 155.2 s for 2 robots, 75.2 s for 4 (the turns add a little, the sections' distance
  // from the ends takes a little off).
  for (const int n : {2, 4}) {
    const auto t = team_idleness(
        "fto: {enabled: false}\nteam: {size: " + std::to_string(n) + ", strategy: partition}\nmission: {laps: 3}\n", n);
    const double stretch_m = 40.0 / n - 0.6;
    const double round_trip_s = 2.0 * stretch_m / 0.25;
    INFO("partition team of " << n << ": worst idleness " << t.worst_s << " s, 2 l / v " << round_trip_s << " s");
    REQUIRE(t.result.status == sim::RunStatus::completed);
    CHECK(t.result.collisions == 0);
    CHECK(t.worst_s <= 1.10 * round_trip_s);
    CHECK(t.worst_s >= 0.90 * round_trip_s);
  }
}

TEST_CASE("with FTOs, the spacing strategy keeps a team of 4 within 15 % of lap / N, and beats cyclic at 4 and 6",
          "[team][heavy]") {
  // Measured with `protean run worlds/paper_empty.yaml` at the commit that built it (one
  // seed, 5 laps, kinematic): worst idleness over lap / N 1.11 (spacing) against 1.30
  // (cyclic) for 4 robots, 1.20 against 1.48 for 6.
  for (const int n : {4, 6}) {
    const std::string team = "team: {size: " + std::to_string(n) + ", strategy: ";
    const auto spacing = team_idleness(team + "spacing}\nmission: {laps: 5}\n", n);
    const auto cyclic = team_idleness(team + "cyclic}\nmission: {laps: 5}\n", n);
    INFO("team of " << n << ": spacing " << spacing.worst_s << " s, cyclic " << cyclic.worst_s << " s, lap / N "
                    << spacing.lap_over_n_s << " s");
    REQUIRE(spacing.result.status == sim::RunStatus::completed);
    REQUIRE(cyclic.result.status == sim::RunStatus::completed);
    CHECK(spacing.result.collisions == 0);
    CHECK(cyclic.result.collisions == 0);
    CHECK(spacing.worst_s < cyclic.worst_s);
    if (n == 4) CHECK(spacing.worst_s <= 1.15 * spacing.lap_over_n_s);
  }
}

TEST_CASE("with FTOs and slack (team.spacing_pace 0.75), spacing keeps teams of 2 to 6 within 15 % of lap / N",
          "[team][heavy]") {
  // Measured with `protean run worlds/paper_empty.yaml` at the commit that built it (5
  // laps, kinematic, team.spacing_gain 1, docs/controllers.md "Teams"): over 8 FTO seeds
  // each, the worst run's worst idleness over lap / N was 1.076, 1.111, 1.101 and 1.150
  // (16 seeds) for N = 2, 3, 4 and 6, against 1.158, 1.201, 1.257 and 1.341 at the default
  // pace 1, for laps 29 % longer (231 s against 180 s at N = 6). At N = 5 one of the 8
  // seeds (not this one) drives a robot 2.1 m inside the loop in a burst of FTOs, and a
  // section there waits 2.0 lap / N at either pace.
  for (const int n : {2, 3, 4, 5, 6}) {
    const auto t = team_idleness("team: {size: " + std::to_string(n) +
                                     ", strategy: spacing, spacing_pace: 0.75, spacing_gain: 1}\nmission: {laps: 5}\n",
                                 n);
    INFO("team of " << n << ": worst idleness " << t.worst_s << " s, lap / N " << t.lap_over_n_s << " s");
    REQUIRE(t.result.status == sim::RunStatus::completed);
    CHECK(t.result.collisions == 0);
    CHECK(t.worst_s <= 1.15 * t.lap_over_n_s);
  }
}

TEST_CASE("the spacing strategy's slack: FTO-free, even robots go at the pace, a lap of L / (pace v)", "[team]") {
  // Worked by hand: 40 m at 0.75 x 0.25 m/s is 213.3 s; the four corners' turns, at the
  // pace too, add about 1.4 / 0.75 s (a cyclic lap is 161.4 s against 160 s).
  for (const double pace : {0.75, 1.0}) {
    test::TempDir dir;
    const auto scenario = test::scenario_from(
        "physics: {engine: kinematic}\nfto: {enabled: false}\nmission: {laps: 2}\nteam: {size: 3, strategy: spacing, "
        "spacing_pace: " +
        std::to_string(pace) + "}\n");
    sim::TeamRun team(scenario);
    sim::RunOptions options;
    options.out_dir = dir.path();
    const auto result = team.run(options);
    REQUIRE(result.status == sim::RunStatus::completed);
    std::ifstream in(fs::path(dir.path()) / "team.json");
    const double lap_s = nlohmann::json::parse(in).at("metrics").at("lap_mean_s").get<double>();
    INFO("pace " << pace << ": lap " << lap_s << " s");
    CHECK_THAT(lap_s, Catch::Matchers::WithinRel(40.0 / (pace * 0.25) + 1.4 / pace, 0.01));
  }
}

TEST_CASE("the shipped team worlds: every robot completes its laps with no collision", "[team][heavy]") {
  for (const char* name : {"team_paper.yaml", "team_corridor_ring.yaml", "team_yard.yaml"}) {
    test::TempDir dir;
    const auto scenario = sim::scenario::load_scenario_file(sim::scenario::worlds_dir() / name);
    sim::TeamRun team(scenario);
    sim::RunOptions options;
    options.out_dir = dir.path();
    const auto result = team.run(options);
    INFO(name << ": " << result.message);
    CHECK(result.status == sim::RunStatus::completed);
    CHECK(result.collisions == 0);
    CHECK(result.robots.size() == static_cast<std::size_t>(scenario.team.size));
  }
}

namespace {

/// An agmon team's run on paper_empty (kinematic, FTO-free unless `yaml` says), and its
/// detection in the model's terms against the model's.
struct AgmonRun {
  sim::TeamResult result;
  nlohmann::json team;
  sim::metrics::AgmonMeasured measured;
  std::vector<double> model;
};

AgmonRun agmon_run(const std::string& yaml, int n) {
  test::TempDir dir;
  const auto scenario = test::scenario_from("physics: {engine: kinematic}\nfto: {enabled: false}\n" + yaml);
  sim::TeamRun team(scenario);
  sim::RunOptions options;
  options.out_dir = dir.path();
  AgmonRun out;
  out.result = team.run(options);
  std::ifstream in(fs::path(dir.path()) / "team.json");
  out.team = nlohmann::json::parse(in);
  const auto& a = out.team.at("agmon");
  std::vector<sim::metrics::RobotTrack> tracks;
  double b_s = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    const auto c = sim::read_csv_columns(fs::path(dir.path()) / ("robot" + std::to_string(k)) / "trajectory.csv",
                                         {"t_s", "x_m", "y_m"});
    auto& track = tracks.emplace_back();
    for (std::size_t i = 0; i < c[0].size(); ++i) track.push_back({c[0][i], {c[1][i], c[2][i]}});
    b_s = std::min(b_s, track.back().t_s);
  }
  const auto d = sim::read_csv_columns(fs::path(dir.path()) / "decisions.csv", {"t_s", "direction"});
  std::vector<int> after;
  for (const double v : d[1]) after.push_back(v < 0 ? -1 : 1);
  const sim::metrics::AgmonGrid grid{a.at("segment_m").get<double>(), a.at("step_s").get<double>(),
                                     a.at("segments").get<int>(), a.at("intruder_steps").get<int>()};
  out.measured = sim::metrics::agmon_measured_ppd(scenario.mission.waypoints_m, tracks,
                                                  sim::metrics::moments_of(d[0], after), grid, 0.0, b_s);
  out.model = controllers::team::penetration_detection({grid.d_segments, grid.t_steps, a.at("turn_steps").get<int>()},
                                                       a.at("p").get<double>());
  return out;
}

}  // namespace

TEST_CASE("an agmon team at p = 1, paced at cruise, is the cyclic team row for row", "[team]") {
  const std::string team = "mission: {laps: 1}\nteam: {size: 3, strategy: ";
  test::TempDir cyclic_dir, agmon_dir;
  for (const auto& [dir, strategy] : {std::pair{&cyclic_dir, std::string("cyclic}")},
                                      std::pair{&agmon_dir, std::string("agmon, agmon_p: 1, agmon_pace: 1}")}}) {
    sim::TeamRun run(test::scenario_from("physics: {engine: kinematic}\nfto: {enabled: false}\n" + team + strategy));
    sim::RunOptions options;
    options.out_dir = dir->path();
    REQUIRE(run.run(options).status == sim::RunStatus::completed);
  }
  for (int k = 0; k < 3; ++k) {
    const auto robot = "robot" + std::to_string(k);
    std::ifstream a(fs::path(cyclic_dir.path()) / robot / "trajectory.csv"),
        b(fs::path(agmon_dir.path()) / robot / "trajectory.csv");
    const std::string rows_a((std::istreambuf_iterator<char>(a)), {}), rows_b((std::istreambuf_iterator<char>(b)), {});
    CHECK(rows_a == rows_b);
  }
}

TEST_CASE("an agmon team of 2 at p* detects as Agmon's model: every PPD_i within 0.05, FTO-free", "[team]") {
  // The paper's 40 m loop, 2 robots, d = 8 segments of 2.5 m; at 0.95 x 0.25 m/s a step is
  // 10.53 s, so T = 60 s is t = 6 steps; tau = 1. The model's optimum for (8, 6, 1) is
  // p* = 0.7325, min PPD 0.395 (protean agmon --d 8 --t 6 --tau 1).
  const auto run = agmon_run("mission: {laps: 12}\nteam: {size: 2, strategy: agmon, agmon_intruder_s: 60}\n", 2);
  INFO(run.result.message);
  REQUIRE(run.result.status == sim::RunStatus::completed);
  CHECK(run.result.collisions == 0);
  CHECK(run.team.at("agmon").at("p_optimal").get<bool>());
  CHECK_THAT(run.team.at("agmon").at("p").get<double>(), WithinAbs(0.7325, 0.0005));
  CHECK(run.team.at("agmon").at("turns").get<int>() > 100);
  REQUIRE(run.measured.ppd.size() == 8);
  CHECK(run.measured.samples > 1000);
  for (std::size_t i = 0; i < 8; ++i) {
    INFO("segment " << i + 1);
    CHECK_THAT(run.measured.ppd[i], WithinAbs(run.model[i], 0.05));
  }
  CHECK_THAT(run.measured.weakest_ppd, WithinAbs(*std::min_element(run.model.begin(), run.model.end()), 0.05));
}

TEST_CASE("agmon teams of 4 and 6 at p* detect as the model, and the corridor ring's turn-backs touch nothing",
          "[team][heavy]") {
  // 4 robots, d = 8 (segments of 1.25 m, steps of 5.26 s), T = 30 s: t = 6, tau = 1.
  // 6 robots, d = 6 (1.11 m, 4.68 s), T = 17.8 s: t = 4, tau = 2.
  for (const auto& [n, yaml] :
       {std::pair{4, std::string("team: {size: 4, strategy: agmon, agmon_intruder_s: 30}\n")},
        std::pair{6, std::string("team: {size: 6, strategy: agmon, agmon_segments: 6, agmon_turn_steps: 2, "
                                 "agmon_intruder_s: 17.8}\n")}}) {
    const auto run = agmon_run("mission: {laps: 8}\n" + yaml, n);
    INFO("team of " << n << ": " << run.result.message);
    REQUIRE(run.result.status == sim::RunStatus::completed);
    CHECK(run.result.collisions == 0);
    for (std::size_t i = 0; i < run.model.size(); ++i) CHECK_THAT(run.measured.ppd[i], WithinAbs(run.model[i], 0.05));
  }
  // The 1.2 m ring corridor with FTOs: robots that turn back mid-dodge turn beside a wall.
  test::TempDir dir;
  auto scenario = sim::scenario::load_scenario_file(sim::scenario::worlds_dir() / "team_corridor_ring.yaml");
  scenario.team.strategy = "agmon";
  scenario.team.agmon_intruder_s = 30.0;
  scenario.mission.laps = 5;
  const auto result = run_team(scenario, dir);
  INFO(result.message);
  CHECK(result.status == sim::RunStatus::completed);
  CHECK(result.collisions == 0);
}

TEST_CASE("an agmon hold too short for a half turn, or an intruder beyond the model's sizes, is refused by key",
          "[team]") {
  // 6 robots, d = 100: segments of 0.067 m, a step of 0.28 s; a half turn at 90 deg/s
  // takes 2 s.
  const auto refused_key = [](const std::string& yaml) {
    try {
      sim::TeamRun team(test::scenario_from("physics: {engine: kinematic}\n" + yaml));
    } catch (const sim::ScenarioError& e) {
      return e.key_path();
    }
    return std::string("accepted");
  };
  CHECK(refused_key("team: {size: 6, strategy: agmon, agmon_segments: 100}\n") == "team.agmon_turn_steps");
  CHECK(refused_key("team: {size: 6, strategy: agmon, agmon_segments: 100, agmon_turn_steps: 8, agmon_p: 0.8}\n") ==
        "accepted");
  // t = 4000 s / 0.28 s > 500 steps.
  CHECK(refused_key("team: {size: 6, strategy: agmon, agmon_segments: 100, agmon_turn_steps: 8, agmon_intruder_s: "
                    "4000}\n") == "team.agmon_intruder_s");
}
