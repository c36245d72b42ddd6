// protean check, schema and bad input: what is refused, with status 2 and a clear message.

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "tests/support/run_process.hpp"
#include "tests/tools/cli_support.hpp"

using protean::test::run_protean;
using protean::test::TempDir;
using protean::test::cli::kWorlds;
namespace fs = std::filesystem;

namespace {

/// The fragments after "# expect: " in `line`, separated by " | ".
std::vector<std::string> fragments_after_expect(const std::string& line) {
  const std::string tag = "# expect: ";
  const auto at = line.find(tag);
  REQUIRE(at != std::string::npos);
  std::vector<std::string> fragments;
  std::string rest = line.substr(at + tag.size());
  for (std::size_t bar; (bar = rest.find(" | ")) != std::string::npos; rest = rest.substr(bar + 3)) {
    fragments.push_back(rest.substr(0, bar));
  }
  fragments.push_back(rest);
  return fragments;
}

std::vector<fs::path> yaml_files(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

void check_refusal(const protean::test::ProcessResult& result, const std::string& expect_line) {
  INFO(result.output);
  CHECK(result.exit_status == 2);
  CHECK_THAT(result.output, Catch::Contains("expected"));
  for (const auto& fragment : fragments_after_expect(expect_line)) CHECK_THAT(result.output, Catch::Contains(fragment));
}

}  // namespace

TEST_CASE("check accepts a shipped world and refuses malformed ones with status 2", "[cli]") {
  const auto ok = run_protean("check '" + kWorlds + "/paper_empty.yaml'");
  CHECK(ok.exit_status == 0);
  CHECK_THAT(ok.output, Catch::Contains("ok"));

  const fs::path bad_dir = fs::path(PROTEAN_TEST_DATA_DIR) / "bad";
  int refused = 0;
  for (const auto& entry : fs::directory_iterator(bad_dir)) {
    const auto result = run_protean("check '" + entry.path().string() + "'");
    INFO(entry.path().filename().string() << ": " << result.output);
    CHECK(result.exit_status == 2);
    CHECK_THAT(result.output, Catch::Contains(entry.path().filename().string() + ":"));
    CHECK_THAT(result.output, Catch::Contains("expected"));
    ++refused;
  }
  CHECK(refused >= 30);
}

TEST_CASE("bad command lines exit with status 2", "[cli]") {
  CHECK(run_protean("").exit_status == 2);
  CHECK(run_protean("frobnicate").exit_status == 2);
  CHECK(run_protean("run").exit_status == 2);
  CHECK(run_protean("run '" + kWorlds + "/paper_empty.yaml' --bogus").exit_status == 2);
  CHECK(run_protean("run '" + kWorlds + "/paper_empty.yaml' --duration -3").exit_status == 2);
  const auto missing = run_protean("check /nonexistent/scenario.yaml");
  CHECK(missing.exit_status == 2);
  CHECK_THAT(missing.output, Catch::Contains("no such file"));
  CHECK(run_protean("--help").exit_status == 0);
}

TEST_CASE("a bad --set leaves no run folder behind", "[cli]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "run";
  const auto result = run_protean("run '" + kWorlds + "/paper_empty.yaml' --quiet --out '" + out.string() +
                                  "' --set sensor.ray_count=0");
  CHECK(result.exit_status == 2);
  CHECK_THAT(result.output, Catch::Contains("--set sensor.ray_count=0: sensor.ray_count"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("schema prints the key reference", "[cli]") {
  const auto result = run_protean("schema");
  CHECK(result.exit_status == 0);
  CHECK_THAT(result.output, Catch::Contains("`sensor.ray_count`"));
  CHECK_THAT(result.output, Catch::Contains("`obstacles[].polygon_m`"));
}

TEST_CASE("wheel-loop gains a slipping wheel would make unstable are bad input: status 2, nothing written",
          "[cli][motor]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "run";
  // The gains patrol_bot used before they were designed, on burger_bot's 16x lighter wheels.
  const auto result = run_protean("run '" + kWorlds + "/burger_bot.yaml' --quiet --out '" + out.string() +
                                  "' --set robot.motor.kp_nm_per_radps=0.08 --set robot.motor.ki_nm_per_rad=1");
  CHECK(result.exit_status == 2);
  CHECK_THAT(result.output, Catch::Contains("robot.motor.kp_nm_per_radps") && Catch::Contains("kp below"));
  CHECK_FALSE(fs::exists(out / "summary.json"));
}

TEST_CASE("a malformed robot or mesh file is bad input: status 2, no run folder", "[cli]") {
  TempDir dir;
  const std::string bad_urdf = dir.path() + "/bad.urdf";
  std::ofstream(bad_urdf) << "<robot name='x'><link name='a'>";
  const std::string bad_obj = dir.path() + "/bad.obj";
  std::ofstream(bad_obj) << "v 0 0 0\nf 1 2 3\n";
  const std::string scenario_a = dir.path() + "/a.yaml";
  std::ofstream(scenario_a) << "version: 1\nrobot: {urdf: bad.urdf}\n";
  const std::string scenario_b = dir.path() + "/b.yaml";
  std::ofstream(scenario_b) << "version: 1\nobstacles: [{type: mesh, file: bad.obj}]\n";
  for (const auto& [scenario, fragment] :
       {std::pair{scenario_a, std::string("bad.urdf: robot.urdf: expected a valid URDF")},
        std::pair{scenario_b, std::string("bad.obj: obstacles[0].file: expected")}}) {
    const fs::path out = fs::path(dir.path()) / "out";
    const auto result = run_protean("run '" + scenario + "' --quiet --out '" + out.string() + "'");
    INFO(result.output);
    CHECK(result.exit_status == 2);
    CHECK_THAT(result.output, Catch::Contains(fragment));
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("bad robots, meshes, sweep files and --set values are refused with status 2 and a clear message",
          "[cli][corpus]") {
  const fs::path data = fs::path(PROTEAN_SOURCE_DIR) / "tests" / "data";
  std::size_t cases = 0;
  // URDF and OBJ files: `check` builds the world, so it reads them.
  for (const auto& file : yaml_files(data / "bad_world")) {
    INFO(file.filename().string());
    std::ifstream in(file);
    std::string first;
    std::getline(in, first);
    check_refusal(run_protean("check '" + file.string() + "'"), first);
    ++cases;
  }
  // Sweep files: refused before anything is written.
  for (const auto& file : yaml_files(data / "bad_sweeps")) {
    INFO(file.filename().string());
    std::ifstream in(file);
    std::string first;
    std::getline(in, first);
    TempDir dir;
    const fs::path out = fs::path(dir.path()) / "out";
    check_refusal(run_protean("sweep '" + file.string() + "' --out '" + out.string() + "'"), first);
    CHECK_FALSE(fs::exists(out));
    ++cases;
  }
  // --set values.
  std::ifstream sets(data / "bad_sets.txt");
  for (std::string line; std::getline(sets, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::string value = line.substr(0, line.find(" # expect: "));
    INFO("--set " << value);
    check_refusal(run_protean("check " + kWorlds + "/paper_empty.yaml --set '" + value + "'"), line);
    ++cases;
  }
  CHECK(cases >= 30);
}

TEST_CASE("a --set of a key the command sets itself is refused with status 2, naming what to use", "[cli]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "out";
  const std::string world = "'" + kWorlds + "/paper_empty.yaml'";
  struct Refusal {
    std::string command;
    std::string names;  // what the message must name
  };
  // table1 must refuse these, not run them with its own values (the cat map, t_s in [2, 20]).
  const std::vector<Refusal> refusals{
      {"table1 --cases 1 --laps 1 --set fto.source=mt19937", "use --source"},
      {"table1 --cases 1 --laps 1 --set fto.source=keyed", "use --source"},
      {"table1 --cases 1 --laps 1 --set 'fto.t_s_range_s=[5, 6]'", "--cases"},
      {"table1 --cases 1 --set 'fto={enabled: false}'", "table1 sets fto."},
      {"table1 --cases 1 --set mission.laps=3", "use --laps"},
      {"table1 --cases 1 --set 'fto.seed_xy=[0.1, 0.2]'", "--repeat"},
      {"table1 --cases 1 --engine kinematic --set physics.engine=bullet", "use --engine"},
      {"compare " + world + " --avoiders bug0,tangent_bug --set controller.avoider=bug2", "use --avoiders"},
      {"run " + world + " --laps 2 --set mission.laps=3", "--laps"},
      {"run " + world + " --no-render --set output.render=true", "--no-render"},
      {"bench --set duration_s=3", "use --duration"},
  };
  for (const auto& refusal : refusals) {
    const bool bench = refusal.command.rfind("bench", 0) == 0;
    const auto result = run_protean(refusal.command + (bench ? "" : " --quiet") + " --out '" + out.string() + "'");
    INFO(refusal.command << ": " << result.output);
    CHECK(result.exit_status == 2);
    CHECK_THAT(result.output, Catch::Contains("would be dropped") && Catch::Contains(refusal.names));
    CHECK_FALSE(fs::exists(out));
  }
  // A sweep's runs draw nothing: a sweep that sets output.render is refused before any run.
  const std::string sweep = dir.path() + "/render.yaml";
  std::ofstream(sweep) << "version: 1\nscenario: " << kWorlds << "/paper_empty.yaml\nset: {output.render: true}\n"
                       << "parameters:\n  ground.friction: [0.8]\n";
  const auto swept = run_protean("sweep '" + sweep + "' --quiet --out '" + out.string() + "'");
  CHECK(swept.exit_status == 2);
  CHECK_THAT(swept.output, Catch::Contains("protean render"));
  CHECK_FALSE(fs::exists(out));
  // Keys the commands leave alone still pass.
  const auto table = run_protean(
      "table1 --cases 1 --laps 1 --engine kinematic --quiet --jobs 2 --set fto.hold_after_no_progress_s=5 --out '" +
      out.string() + "'");
  CHECK(table.exit_status == 0);
}

TEST_CASE("a start on an obstacle and a waypoint inside one are refused by check and run, naming both",
          "[cli][placement]") {
  // Tried as a new user would: before, both passed check, and the runs ended stuck after
  // 60 s and unreachable after 113 s.
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "run";
  const std::string world = "'" + kWorlds + "/paper_empty.yaml'";
  const std::string on_start =
      " --set 'obstacles=[{type: box, name: crate, position_m: [1.2, 1.1], size_m: [0.4, 0.4, 0.5]}]'";
  for (const std::string& command :
       {"check " + world + on_start, "run " + world + on_start + " --quiet --out '" + out.string() + "'"}) {
    const auto result = run_protean(command);
    INFO(result.output);
    CHECK(result.exit_status == 2);
    CHECK_THAT(result.output, Catch::Contains("robot.start.position_m: expected a start clear of every obstacle"));
    CHECK_THAT(result.output, Catch::Contains("robot 'patrol_bot' at (1, 1) overlaps obstacle 'crate' (obstacles[0])"));
  }
  CHECK_FALSE(fs::exists(out));
  // The third waypoint of the square, (11, 11), in the second obstacle.
  const std::string on_waypoint =
      " --set 'obstacles=[{type: box, position_m: [6, 6], size_m: [1, 1, 0.5]}, {type: prism, position_m: [11, 11], "
      "polygon_m: [[-0.5, -0.5], [0.5, -0.5], [0, 0.5]], height_m: 0.5}]'";
  const auto waypoint = run_protean("check " + world + on_waypoint);
  INFO(waypoint.output);
  CHECK(waypoint.exit_status == 2);
  CHECK_THAT(waypoint.output,
             Catch::Contains("mission.waypoints_m[2]: expected a waypoint outside every obstacle, found "
                             "(11, 11) inside obstacle obstacles[1]"));
  // Near is not on: the body facing +y spans x 0.845..1.155 m; a box from x 1.165 m passes.
  const auto clear = run_protean("check " + world +
                                 " --set 'obstacles=[{type: box, position_m: [1.215, 1], size_m: [0.1, 0.1, 0.5]}]'");
  INFO(clear.output);
  CHECK(clear.exit_status == 0);
}
