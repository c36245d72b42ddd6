// protean run: the run folder, determinism, how runs end, plugins, the kinematic engine.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "render/image.hpp"
#include "render/trajectory_plot.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "tests/support/run_process.hpp"
#include "tests/tools/cli_support.hpp"

using protean::test::run_protean;
using protean::test::TempDir;
using protean::test::cli::kWorlds;
using protean::test::cli::pixels_near;
using protean::test::cli::read_file;
namespace fs = std::filesystem;

TEST_CASE("run writes the run folder, and its scenario.yaml reads back identically", "[cli]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "run";
  const auto result = run_protean("run '" + kWorlds + "/paper_empty.yaml' --quiet --no-render --duration 5 --out '" +
                                  out.string() + "'");
  INFO(result.output);
  REQUIRE(fs::exists(out / "summary.json"));
  REQUIRE(fs::exists(out / "trajectory.csv"));
  REQUIRE(fs::exists(out / "scenario.yaml"));
  for (const auto& entry : fs::directory_iterator(out)) CHECK(entry.path().extension() != ".part");

  const auto summary = nlohmann::json::parse(read_file(out / "summary.json"));
  for (const char* key : {"status", "sim_time_s", "wall_time_s", "real_time_factor", "versions", "seed"}) {
    INFO(key);
    CHECK(summary.contains(key));
  }
  const std::string header = read_file(out / "trajectory.csv").substr(0, 60);
  CHECK_THAT(header, Catch::StartsWith("t_s,x_m,y_m,yaw_rad"));

  // The resolved scenario is complete: loading it gives the same resolved scenario, and
  // the command-line overrides are in it.
  using namespace protean::sim::scenario;
  const std::string resolved = read_file(out / "scenario.yaml");
  const auto again = load_scenario_file(out / "scenario.yaml");
  CHECK(scenario_to_yaml(again) == resolved);
  CHECK(again.duration_s == 5.0);
  CHECK_FALSE(again.output.render);
}

TEST_CASE("the same scenario twice gives byte-identical trajectories", "[cli][determinism]") {
  TempDir dir;
  std::string files[2];
  for (int i = 0; i < 2; ++i) {
    const fs::path out = fs::path(dir.path()) / ("run" + std::to_string(i));
    const auto result = run_protean("run '" + kWorlds + "/paper_empty.yaml' --quiet --duration 40 --out '" +
                                    out.string() + "' --set sensor.noise_stddev_m=0.005");
    REQUIRE(result.exit_status == 0);
    files[i] = read_file(out / "trajectory.csv");
  }
  CHECK(files[0].size() > 10000);
  CHECK(files[0] == files[1]);
}

TEST_CASE("run --no-trajectory writes every file but trajectory.csv, with the same figures", "[cli]") {
  // What a sweep that keeps only summaries asks of its runs: the rows are not made at
  // all, and nothing else changes (the FTO-free baseline's rows neither).
  TempDir dir;
  const std::string common = "run '" + kWorlds + "/paper_obstacles.yaml' --quiet --duration 40 --set physics.engine=";
  for (const std::string engine : {"kinematic", "bullet"}) {
    INFO(engine);
    const fs::path with = fs::path(dir.path()) / ("with-" + engine),
                   without = fs::path(dir.path()) / ("without-" + engine);
    REQUIRE(run_protean(common + engine + " --no-render --out '" + with.string() + "'").exit_status == 0);
    const auto result = run_protean(common + engine + " --no-trajectory --out '" + without.string() + "'");
    INFO(result.output);
    REQUIRE(result.exit_status == 0);
    CHECK_FALSE(fs::exists(without / "trajectory.csv"));
    CHECK_FALSE(fs::exists(without / "trajectory.png"));  // drawn from the rows: none either
    CHECK_FALSE(fs::exists(without / "baseline" / "trajectory.csv"));
    CHECK(read_file(without / "ftos.csv") == read_file(with / "ftos.csv"));
    CHECK(read_file(without / "laps.csv") == read_file(with / "laps.csv"));
    auto a = nlohmann::json::parse(read_file(with / "summary.json"));
    auto b = nlohmann::json::parse(read_file(without / "summary.json"));
    for (auto* s : {&a, &b}) {
      s->erase("wall_time_s");
      s->erase("real_time_factor");
    }
    CHECK(a == b);
  }
}

TEST_CASE("a lap of the paper's contour completes and is logged", "[cli]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "run";
  const auto result =
      run_protean("run '" + kWorlds + "/paper_empty.yaml' --quiet --laps 1 --out '" + out.string() + "'");
  INFO(result.output);
  REQUIRE(result.exit_status == 0);
  const auto summary = nlohmann::json::parse(read_file(out / "summary.json"));
  CHECK(summary["status"] == "completed");
  CHECK(summary["laps_completed"] == 1);
  CHECK(summary["collisions"] == 0);
  CHECK(summary["max_joint_offset_error_m"].get<double>() < 1e-6);
  const std::string laps = read_file(out / "laps.csv");
  CHECK_THAT(laps, Catch::StartsWith("lap,start_s,end_s,duration_s,crossing_m\n1,0,"));
}

TEST_CASE("a physics blow-up ends the run as physics_error with valid files", "[cli]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "run";
  const auto result = run_protean("run '" + kWorlds + "/paper_empty.yaml' --quiet --out '" + out.string() +
                                  "' --set physics.max_speed_mps=0.1");  // cruise is 0.25: a "blow-up" at once
  CHECK(result.exit_status == 3);
  const auto summary = nlohmann::json::parse(read_file(out / "summary.json"));
  CHECK(summary["status"] == "physics_error");
  CHECK(summary.contains("error_time_s"));
  CHECK_THAT(summary["message"].get<std::string>(), Catch::Contains("blow-up"));
  std::istringstream rows(read_file(out / "trajectory.csv"));
  std::string header;
  std::string last;
  std::getline(rows, header);
  for (std::string line; std::getline(rows, line);) last = line;
  CHECK_FALSE(last.empty());
  const auto columns = [](const std::string& line) { return std::count(line.begin(), line.end(), ','); };
  CHECK(columns(last) == columns(header));
}

TEST_CASE("a wheel motor that cannot hold its wheel ends the run as motor_error, naming it", "[cli][motor]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "run";
  // cargo_bot (4 kg) with 0.02 N m per wheel cannot brake as the command limiter asks:
  // the wheel stays far above its target with the torque saturated.
  const auto result = run_protean("run '" + kWorlds + "/cargo_bot.yaml' --quiet --out '" + out.string() +
                                  "' --set robot.motor.torque_limit_nm=0.02");
  CHECK(result.exit_status == 3);
  const auto summary = nlohmann::json::parse(read_file(out / "summary.json"));
  CHECK(summary["status"] == "motor_error");
  CHECK(summary.contains("error_time_s"));
  CHECK_THAT(summary["message"].get<std::string>(),
             Catch::Contains("wheel_joint') ran away") && Catch::Contains("robot.motor.torque_limit_nm"));
}

TEST_CASE("an avoider from a plugin library drives the robot", "[cli][plugin]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "run";
  const auto result = run_protean("run '" + kWorlds + "/paper_empty.yaml' --quiet --duration 10 --plugin '" +
                                  std::string(PROTEAN_TEST_PLUGIN) + "' --set controller.avoider=test_circle" +
                                  " --set controller.params.speed_mps=0.2 --out '" + out.string() + "'");
  INFO(result.output);
  REQUIRE(result.exit_status == 0);
  const std::string trajectory = read_file(out / "trajectory.csv");
  CHECK_THAT(trajectory, Catch::Contains(",circle,"));
  CHECK_THAT(trajectory, !Catch::Contains(",to_goal,"));

  const auto unknown =
      run_protean("run '" + kWorlds + "/paper_empty.yaml' --quiet --set controller.avoider=test_circle --out '" +
                  (fs::path(dir.path()) / "x").string() + "'");
  CHECK(unknown.exit_status == 2);
  CHECK_THAT(unknown.output, Catch::Contains("controller.avoider"));
  CHECK_THAT(unknown.output, Catch::Contains("tangent_bug"));
  const auto missing = run_protean("run '" + kWorlds + "/paper_empty.yaml' --quiet --plugin /nonexistent.so");
  CHECK(missing.exit_status == 2);
  CHECK_THAT(missing.output, Catch::Contains("--plugin /nonexistent.so"));
}

TEST_CASE("the filter chain comes from the registry: a plugin filter changes what the avoider sees", "[cli][plugin]") {
  // A box straight across the way to the waypoint, FTOs off.
  TempDir dir;
  const std::string common =
      "--quiet --no-render --set fto.enabled=false --set robot.start.position_m=[1,6] "
      "--set robot.start.yaw_deg=0 --set mission.waypoints_m=[[4,6]] --set mission.loop=false "
      "--set mission.stuck_timeout_s=20 --set duration_s=40 "
      "--set 'obstacles=[{type: box, position_m: [2.5, 6], size_m: [0.3, 1.0, 0.5]}]' ";
  const auto seeing =
      run_protean("run '" + kWorlds + "/paper_empty.yaml' " + common + "--out '" + dir.path() + "/seeing'");
  INFO(seeing.output);
  REQUIRE(seeing.exit_status == 0);
  CHECK(nlohmann::json::parse(read_file(fs::path(dir.path()) / "seeing" / "summary.json"))["collisions"] == 0);
  // Blind ahead, the robot drives into the box it cannot see.
  const auto blind = run_protean(
      "run '" + kWorlds + "/paper_empty.yaml' " + common + "--plugin '" + std::string(PROTEAN_TEST_FILTER_PLUGIN) +
      "' --set 'controller.filters=[fto_injector, test_blind_sector]' --out '" + dir.path() + "/blind'");
  INFO(blind.output);
  CHECK(nlohmann::json::parse(read_file(fs::path(dir.path()) / "blind" / "summary.json"))["collisions"].get<int>() > 0);
  // Under strategy none there are no FTOs, whatever fto.enabled says (unless the chain
  // names an FTO filter itself, as above).
  const auto none = run_protean("run '" + kWorlds +
                                "/paper_empty.yaml' --quiet --no-render --duration 30 "
                                "--set strategy.name=none --out '" +
                                dir.path() + "/none'");
  REQUIRE(none.exit_status == 0);
  CHECK(nlohmann::json::parse(read_file(fs::path(dir.path()) / "none" / "summary.json"))["ftos"] == 0);
  const auto with = run_protean("run '" + kWorlds + "/paper_empty.yaml' --quiet --no-render --duration 30 --out '" +
                                dir.path() + "/with'");
  CHECK(nlohmann::json::parse(read_file(fs::path(dir.path()) / "with" / "summary.json"))["ftos"].get<int>() > 0);
  const auto unknown = run_protean("check '" + kWorlds + "/paper_empty.yaml' --set 'controller.filters=[nosuch]'");
  CHECK(unknown.exit_status == 2);
  CHECK_THAT(unknown.output, Catch::Contains("controller.filters[0]"));
  CHECK_THAT(unknown.output, Catch::Contains("fto_injector"));
  const auto no_strategy = run_protean("check '" + kWorlds + "/paper_empty.yaml' --set strategy.name=nosuch");
  CHECK(no_strategy.exit_status == 2);
  CHECK_THAT(no_strategy.output, Catch::Contains("strategy.name") && Catch::Contains("additional_waypoints"));
}

TEST_CASE("SIGINT ends a run as interrupted with every file valid", "[cli][signal]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "run";
  const auto result = protean::test::run_process(
      "timeout --preserve-status -s INT 1.5 '" + std::string(PROTEAN_EXE) + "' run '" + kWorlds +
      "/paper_empty.yaml' --quiet --no-render --laps 50 --out '" + out.string() + "'");
  INFO(result.output);
  CHECK(result.exit_status == 3);
  const auto summary = nlohmann::json::parse(read_file(out / "summary.json"));
  CHECK(summary["status"] == "interrupted");
  CHECK(summary["sim_time_s"].get<double>() > 0.0);
  for (const char* file : {"trajectory.csv", "laps.csv", "ftos.csv", "scenario.yaml"}) CHECK(fs::exists(out / file));
  for (const auto& entry : fs::directory_iterator(out)) CHECK(entry.path().extension() != ".part");
}

TEST_CASE("the kinematic engine is taken by check, run, render and table1", "[cli][kinematic]") {
  TempDir dir;
  const auto check = run_protean("check '" + kWorlds + "/paper_obstacles.yaml' --set physics.engine=kinematic");
  INFO(check.output);
  CHECK(check.exit_status == 0);
  CHECK_THAT(check.output, Catch::Contains("on the kinematic engine"));
  const fs::path run = fs::path(dir.path()) / "run";
  const auto ran = run_protean(
      "run '" + kWorlds + "/paper_obstacles.yaml' --set physics.engine=kinematic --quiet --out '" + run.string() + "'");
  INFO(ran.output);
  REQUIRE(ran.exit_status == 0);
  CHECK(fs::exists(run / "trajectory.png"));
  CHECK(fs::exists(run / "baseline" / "summary.json"));
  const auto summary = nlohmann::json::parse(read_file(run / "summary.json"));
  CHECK(summary["status"] == "completed");
  CHECK(summary["max_joint_offset_error_m"].is_null());
  CHECK(summary["metrics"]["slip_mean"].is_null());
  const auto slip = run_protean("render '" + run.string() + "' --slip --out '" + (run / "slip.png").string() + "'");
  CHECK(slip.exit_status == 0);
  const fs::path table = fs::path(dir.path()) / "t1";
  const auto t1 = run_protean("table1 --engine kinematic --laps 1 --cases 1 --quiet --out '" + table.string() + "'");
  INFO(t1.output);
  REQUIRE(t1.exit_status == 0);
  CHECK_THAT(read_file(table / "table1.md"), Catch::Contains("engine kinematic"));
  CHECK_THAT(read_file(table / "case1" / "scenario.yaml"), Catch::Contains("engine: kinematic"));
  const auto bad = run_protean("check '" + kWorlds + "/paper_empty.yaml' --set physics.engine=mujoco");
  CHECK(bad.exit_status == 2);
  CHECK_THAT(bad.output, Catch::Contains("physics.engine"));
}

TEST_CASE("a robot whose footprint leaves an open workspace ends the run as left_workspace", "[cli][run]") {
  // A fictive wall across a 0.8 m wide strip: any way round it leaves the strip. The
  // fence off, the avoider does not know the border: the safety net ends the run.
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "run";
  const auto result = run_protean("run '" + kWorlds +
                                  "/paper_empty.yaml' --quiet --no-render --set fto.source=scripted "
                                  "--set 'fto.scripted=[{polygon_m: [[0.4, 3], [1.6, 3], [1.6, 3.1], [0.4, 3.1]], "
                                  "start_s: 0, active_s: 100}]' --set 'workspace.min_m=[0.6, 0]' --set "
                                  "'workspace.max_m=[1.4, 12]' --set workspace.fence=false --set "
                                  "'mission.waypoints_m=[[1, 1], [1, 11]]' --out '" +
                                  out.string() + "'");
  INFO(result.output);
  CHECK(result.exit_status == 3);
  const auto summary = nlohmann::json::parse(read_file(out / "summary.json"));
  CHECK(summary["status"] == "left_workspace");
  CHECK_THAT(summary["message"].get<std::string>(), Catch::Contains("the robot's footprint left the workspace by"));
  CHECK(summary["collisions"] == 0);
  // The footprint, not the centre: the centre was still inside when the run ended.
  const auto rows = read_file(out / "trajectory.csv");
  const auto last = rows.substr(rows.rfind('\n', rows.size() - 2) + 1);
  const double x_m = std::stod(last.substr(last.find(',') + 1));
  CHECK(x_m > 0.6);
  CHECK(x_m < 1.4);
}

TEST_CASE("a start whose footprint crosses the border is refused before anything runs", "[cli][run]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "run";
  const auto result = run_protean("run '" + kWorlds +
                                  "/paper_empty.yaml' --quiet --set 'robot.start.position_m=[0.1, 5]' "
                                  "--out '" +
                                  out.string() + "'");
  INFO(result.output);
  CHECK(result.exit_status == 2);
  CHECK_THAT(result.output, Catch::Contains("robot.start.position_m"));
  CHECK_THAT(result.output, Catch::Contains("footprint"));
  CHECK_FALSE(fs::exists(out / "summary.json"));
}

TEST_CASE("an unreachable goal ends the run with status 3 and a message naming the waypoint", "[cli]") {
  TempDir dir;
  const auto result =
      run_protean("run '" + kWorlds + "/traps/closed_ring.yaml' --no-render --out '" + dir.path() + "/r'");
  CHECK(result.exit_status == 3);
  CHECK_THAT(result.output, Catch::Contains("unreachable"));
  const auto summary = nlohmann::json::parse(read_file(fs::path(dir.path()) / "r" / "summary.json"));
  CHECK(summary["status"] == "unreachable");
  CHECK_THAT(summary["message"].get<std::string>(), Catch::Contains("waypoint 0 at (6, 6)"));
  CHECK(summary["path_length_m"].get<double>() > 8.0);
}

TEST_CASE("a lone robot's long form is honoured: it runs as a team of one", "[cli][team]") {
  // team.size 1 with team.robots: robot 0 with bug2 and its FTOs off is a team's run of
  // one (a team's folder), not the scenario as written with the long form dropped.
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "one";
  const auto result = run_protean("run '" + kWorlds +
                                  "/paper_empty.yaml' --set physics.engine=kinematic --laps 1 --no-render --quiet "
                                  "--set 'team.robots=[{avoider: bug2, fto: off}]' --out '" +
                                  out.string() + "'");
  INFO(result.output);
  REQUIRE(result.exit_status == 0);
  REQUIRE(fs::exists(out / "team.json"));
  const std::string scenario = read_file(out / "robot0" / "scenario.yaml");
  CHECK_THAT(scenario, Catch::Contains("avoider: \"bug2\""));
  const auto summary = nlohmann::json::parse(read_file(out / "robot0" / "summary.json"));
  CHECK(summary["ftos"] == 0);
}

TEST_CASE("a team's run: a folder per robot and team.json, on both engines, its perimeter is the team's",
          "[cli][team]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "team";
  const std::string world = "'" + kWorlds + "/paper_empty.yaml' --set team.size=2 --set fto.enabled=false --laps 2";
  const auto bullet =
      run_protean("run " + world + " --no-render --out '" + (fs::path(dir.path()) / "bullet").string() + "'");
  INFO(bullet.output);
  CHECK(bullet.exit_status == 0);
  CHECK_THAT(bullet.output, Catch::Contains("a team of 2, completed"));
  const auto result =
      run_protean("run " + world + " --set physics.engine=kinematic --no-render --out '" + out.string() + "'");
  INFO(result.output);
  REQUIRE(result.exit_status == 0);
  CHECK_THAT(result.output, Catch::Contains("a team of 2, completed"));
  for (const char* robot : {"robot0", "robot1"}) {
    CHECK(fs::exists(out / robot / "summary.json"));
    CHECK(fs::exists(out / robot / "trajectory.csv"));
  }
  const auto team = nlohmann::json::parse(read_file(out / "team.json"));
  CHECK(team["status"] == "completed");
  CHECK(team["collisions"] == 0);
  CHECK(team["robots"][1]["laps"] == 2);
  // A second run into the folder is refused as a run's folder is.
  const auto again =
      run_protean("run " + world + " --set physics.engine=kinematic --quiet --no-render --out '" + out.string() + "'");
  CHECK(again.exit_status == 2);
  CHECK_THAT(again.output, Catch::Contains("already holds a run of 'paper_empty' (completed)"));
  const auto watch = run_protean("perimeter '" + out.string() + "' --quiet");
  INFO(watch.output);
  CHECK(watch.exit_status == 0);
  CHECK_THAT(watch.output, Catch::Contains("| team (team of 2) | 30 | "));
  // The team in one picture: each robot's path in its own colour.
  const fs::path png = fs::path(dir.path()) / "team.png";
  const auto drawn = run_protean("render '" + out.string() + "' --size 480x480 --out '" + png.string() + "'");
  INFO(drawn.output);
  REQUIRE(drawn.exit_status == 0);
  const auto image = protean::render::read_png(png);
  for (const int k : {1, 2}) {
    CHECK(pixels_near(image, protean::render::palette::lap(k), 30) > 100);
  }
  // One robot of the team: its own folder drawn as a run's, as `render TEAM/robot1` draws it.
  const fs::path one = fs::path(dir.path()) / "robot1.png", direct = fs::path(dir.path()) / "direct.png";
  REQUIRE(
      run_protean("render '" + out.string() + "' --robot 1 --size 480x480 --out '" + one.string() + "'").exit_status ==
      0);
  REQUIRE(run_protean("render '" + (out / "robot1").string() + "' --size 480x480 --out '" + direct.string() + "'")
              .exit_status == 0);
  CHECK(read_file(one) == read_file(direct));
  CHECK(read_file(one) != read_file(png));
  const auto beyond = run_protean("render '" + out.string() + "' --robot 2");
  CHECK(beyond.exit_status == 2);
  CHECK_THAT(beyond.output, Catch::Contains("--robot 2: the team has 2 robots (0 to 1)"));
  const auto single = run_protean("render '" + (out / "robot0").string() + "' --robot 0");
  CHECK(single.exit_status == 2);
  CHECK_THAT(single.output, Catch::Contains("--robot: " + (out / "robot0").string() + " is not a team's folder"));
  // check says where each robot stands.
  const auto check =
      run_protean("check '" + kWorlds + "/paper_empty.yaml' --set team.size=2 --set physics.engine=kinematic");
  CHECK_THAT(
      check.output,
      Catch::Contains("a team of 2 (cyclic): robot 0 at (1, 1) facing 90 deg; robot 1 at (11, 11) facing -90 deg;"));
}

TEST_CASE("a scenario's plugins key loads its libraries, a bad one is refused, naming file and reason",
          "[cli][plugin]") {
  TempDir dir;
  const fs::path scenario = fs::path(dir.path()) / "circle.yaml";
  // Relative to the scenario's folder, as every path in a scenario.
  fs::copy_file(PROTEAN_TEST_PLUGIN, fs::path(dir.path()) / "circle.so");
  std::ofstream(scenario) << "version: 1\nplugins: [circle.so]\ncontroller: {avoider: test_circle}\n"
                          << "duration_s: 5\nstrategy: {name: none}\n";
  const fs::path out = fs::path(dir.path()) / "run";
  const auto ran = run_protean("run '" + scenario.string() + "' --quiet --no-render --out '" + out.string() + "'");
  INFO(ran.output);
  REQUIRE(ran.exit_status == 0);
  CHECK_THAT(read_file(out / "trajectory.csv"), Catch::Contains(",circle,"));
  // The resolved scenario names the library by its absolute path: the folder runs again.
  CHECK_THAT(read_file(out / "scenario.yaml"), Catch::Contains((fs::path(dir.path()) / "circle.so").string()));
  const auto checked = run_protean("check '" + scenario.string() + "'");
  CHECK(checked.exit_status == 0);
  CHECK_THAT(checked.output, Catch::Contains("avoider 'test_circle': drives a circle (a test plugin)"));
  const auto schema = run_protean("schema --plugin '" + std::string(PROTEAN_TEST_PLUGIN) + "'");
  CHECK_THAT(schema.output, Catch::Contains("| avoider | `test_circle` | drives a circle (a test plugin) |"));
  CHECK_THAT(schema.output, Catch::Contains("| avoider | `tangent_bug` |"));

  // Each refusal exits 2 before anything is written, and says which file and why.
  std::ofstream(fs::path(dir.path()) / "notes.so") << "not a library\n";
  const std::vector<std::pair<std::string, std::string>> bad{
      {PROTEAN_TEST_WRONG_VERSION_PLUGIN, "built against protean 0.0.1-elsewhere"},
      {PROTEAN_TEST_NO_SYMBOL_PLUGIN, "not a protean plugin"},
      {PROTEAN_TEST_THROWING_PLUGIN, "its registration threw: the licence file is missing"},
      {(fs::path(dir.path()) / "notes.so").string(), "not a loadable shared library"},
      {(fs::path(dir.path()) / "gone.so").string(), "no such file"}};
  for (const auto& [library, reason] : bad) {
    INFO(library);
    const fs::path refused = fs::path(dir.path()) / "refused";
    const auto option =
        run_protean("run paper_empty --quiet --out '" + refused.string() + "' --plugin '" + library + "'");
    CHECK(option.exit_status == 2);
    CHECK_THAT(option.output, Catch::Contains("--plugin " + library + ": " + reason));
    CHECK_FALSE(fs::exists(refused));
    if (reason == "no such file") continue;  // the scenario reader names a missing file itself
    std::ofstream(scenario) << "version: 1\nplugins: ['" << library << "']\n";
    const auto key = run_protean("run '" + scenario.string() + "' --quiet --out '" + refused.string() + "'");
    CHECK(key.exit_status == 2);
    CHECK_THAT(key.output, Catch::Contains("plugins[0]") && Catch::Contains(library + ": " + reason));
    CHECK_FALSE(fs::exists(refused));
  }
}
