// The protean program as a user meets it: exit statuses, messages and run folders.
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "render/image.hpp"
#include "render/trajectory_plot.hpp"
#include "sim/run/folder_lock.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "tests/support/run_process.hpp"

using protean::test::run_protean;
using protean::test::TempDir;
namespace fs = std::filesystem;

namespace {

const std::string kWorlds = std::string(PROTEAN_SOURCE_DIR) + "/worlds";

std::string read_file(const fs::path& path) { return protean::test::read_text_file(path.string()); }

/// Waits (up to 20 s) until `predicate` holds; false if it never did.
template <class Predicate>
bool wait_for(Predicate&& predicate) {
  for (int i = 0; i < 400; ++i) {
    if (predicate()) return true;
    protean::test::run_process("sleep 0.05");
  }
  return predicate();
}

/// Starts protean in the background (its output into `log`).
void start_protean(const std::string& arguments, const std::string& log) {
  protean::test::run_process("('" + std::string(PROTEAN_EXE) + "' " + arguments + " > '" + log + "' 2>&1 &)");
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

TEST_CASE("schema prints the key reference", "[cli]") {
  const auto result = run_protean("schema");
  CHECK(result.exit_status == 0);
  CHECK_THAT(result.output, Catch::Contains("`sensor.ray_count`"));
  CHECK_THAT(result.output, Catch::Contains("`obstacles[].polygon_m`"));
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

TEST_CASE("table1 runs end to end and every number it writes is finite", "[cli][table1]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "t1";
  const auto result = run_protean("table1 --laps 2 --cases 1,5 --quiet --jobs 2 --out '" + out.string() + "'");
  INFO(result.output);
  REQUIRE(result.exit_status == 0);
  REQUIRE(fs::exists(out / "table1.md"));
  const std::string md = read_file(out / "table1.md");
  CHECK_THAT(md, Catch::Contains("| FTO-free |"));
  CHECK_THAT(md, Catch::Contains("| 5 | 2-20 | 0.3-5.0 | 11.35 | 13.65 |"));
  std::istringstream csv(read_file(out / "table1.csv"));
  std::string line;
  std::getline(csv, line);
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    std::stringstream cells(line);
    std::string cell;
    std::getline(cells, cell, ',');  // the case label
    int filled = 0;
    for (int column = 1; std::getline(cells, cell, ','); ++column) {
      if (cell.empty()) continue;
      INFO("row " << rows << " column " << column << ": '" << cell << "'");
      const double value = std::stod(cell);
      CHECK(std::isfinite(value));
      ++filled;
    }
    CHECK(filled > 10);
  }
  CHECK(rows == 3);  // the FTO-free baseline and cases 1 and 5
}

TEST_CASE("run draws trajectory.png and render redraws it from the files", "[cli][render]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "run";
  const auto result = run_protean("run '" + kWorlds + "/paper_empty.yaml' --quiet --duration 30 --out '" +
                                  out.string() + "' --set output.image_size_px=[400,300]");
  INFO(result.output);
  REQUIRE(result.exit_status == 0);
  REQUIRE(fs::exists(out / "trajectory.png"));
  const std::string png = read_file(out / "trajectory.png");
  REQUIRE(png.size() > 24);
  CHECK(png.substr(1, 3) == "PNG");
  auto big_endian = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) | (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  CHECK(big_endian(16) == 400u);  // IHDR width and height
  CHECK(big_endian(20) == 300u);

  const auto redraw =
      run_protean("render '" + out.string() + "' --size 640x480 --slip --out '" + (out / "slip.png").string() + "'");
  INFO(redraw.output);
  CHECK(redraw.exit_status == 0);
  // The slip image: a colour bar from the low-slip blue to red in the legend, and the
  // path drawn in the slip colours (mostly low slip on dry ground), not the lap colours.
  const auto image = protean::render::read_png(out / "slip.png");
  REQUIRE(image.width == 640);
  auto count = [&](protean::render::Rgba colour, int x0, int x1) {
    int n = 0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = x0; x < x1; ++x) {
        const auto c = image.at(x, y);
        n += std::abs(c.r - colour.r) + std::abs(c.g - colour.g) + std::abs(c.b - colour.b) < 30;
      }
    }
    return n;
  };
  const int legend_x = static_cast<int>(640 - 0.07 * 480 - 0.12 * 640);  // trajectory_plot's legend column
  using protean::render::palette::slip;
  CHECK(count(slip(0.0), legend_x, 640) > 20);                       // the bar's bottom
  CHECK(count(slip(0.5), legend_x, 640) > 20);                       // its middle
  CHECK(count(slip(1.0), legend_x, 640) > 20);                       // its top
  CHECK(count(slip(0.0), 0, legend_x) > 100);                        // the path, at low slip
  CHECK(count(protean::render::palette::lap(1), 0, legend_x) == 0);  // no lap colours
  CHECK(run_protean("render /nonexistent").exit_status == 2);
  const auto bad = run_protean("render '" + dir.path() + "'");  // a folder that is no run
  CHECK(bad.exit_status == 2);
  CHECK_THAT(bad.output, Catch::Contains("scenario.yaml"));

  const auto none = run_protean("run '" + kWorlds + "/paper_empty.yaml' --quiet --duration 5 --no-render --out '" +
                                (fs::path(dir.path()) / "quiet").string() + "'");
  CHECK(none.exit_status == 0);
  CHECK_FALSE(fs::exists(fs::path(dir.path()) / "quiet" / "trajectory.png"));
}

TEST_CASE("drawing frames does not change the run", "[cli][render][3d]") {
  TempDir dir;
  std::string trajectories[2];
  for (int i = 0; i < 2; ++i) {
    const fs::path out = fs::path(dir.path()) / ("run" + std::to_string(i));
    const auto result =
        run_protean("run '" + kWorlds + "/paper_obstacles.yaml' --quiet --no-render --duration 20 --out '" +
                    out.string() + "'" + (i == 1 ? " --frames --fps 2 --size 160x120" : ""));
    INFO(result.output);
    REQUIRE(result.exit_status == 0);
    trajectories[i] = read_file(out / "trajectory.csv");
    if (i == 1) {
      CHECK(fs::exists(out / "frames" / "000000.png"));
      CHECK(fs::exists(out / "frames" / "000039.png"));
      CHECK_FALSE(fs::exists(out / "frames" / "000040.png"));
    }
  }
  CHECK(trajectories[0] == trajectories[1]);
}

TEST_CASE("video through ffmpeg: video.mp4, or a clear message when ffmpeg is missing", "[cli][render][3d]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "run";
  const auto result = run_protean("run '" + kWorlds +
                                  "/paper_empty.yaml' --no-render --duration 5 --video --fps 4 "
                                  "--size 160x120 --quiet --out '" +
                                  out.string() + "'");
  INFO(result.output);
  CHECK(result.exit_status == 0);
  const bool have_ffmpeg = protean::test::run_process("command -v ffmpeg").exit_status == 0;
  // CI installs ffmpeg (tools/install_deps.sh): there the video must be made for real.
  if (const char* ci = std::getenv("PROTEAN_CI"); ci != nullptr && *ci != 0) REQUIRE(have_ffmpeg);
  if (have_ffmpeg) {
    REQUIRE(fs::exists(out / "video.mp4"));
    // 5 simulated seconds at 4 frames a second: 20 frames of 160 x 120, a 5 s video.
    const auto probe = protean::test::run_process(
        "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=width,height,nb_read_frames "
        "-show_entries format=duration -of default=noprint_wrappers=1 '" +
        (out / "video.mp4").string() + "'");
    INFO(probe.output);
    REQUIRE(probe.exit_status == 0);
    CHECK_THAT(probe.output, Catch::Contains("width=160"));
    CHECK_THAT(probe.output, Catch::Contains("height=120"));
    CHECK_THAT(probe.output, Catch::Contains("nb_read_frames=20"));
    CHECK_THAT(probe.output, Catch::Contains("duration=5.0"));
  } else {
    CHECK_FALSE(fs::exists(out / "video.mp4"));
    CHECK_THAT(result.output, Catch::Contains("ffmpeg is not installed"));
  }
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

TEST_CASE("table1 repeats cases over seeds and takes another source and avoider", "[cli][table1]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "t1";
  const auto result = run_protean(
      "table1 --laps 1 --cases 1 --repeat 2 --source mt19937 --avoider bug0 --quiet "
      "--out '" +
      out.string() + "'");
  INFO(result.output);
  REQUIRE(result.exit_status == 0);
  CHECK(fs::exists(out / "case1-r1" / "summary.json"));
  CHECK(fs::exists(out / "case1-r2" / "summary.json"));
  const std::string md = read_file(out / "table1.md");
  CHECK_THAT(md, Catch::Contains("source mt19937, avoider bug0, 2 seed(s) per case"));
  CHECK_THAT(md, Catch::Contains(" ± "));  // mean and spread over the two seeds
  CHECK_THAT(read_file(out / "case1-r1" / "scenario.yaml"), Catch::Contains("avoider: \"bug0\""));
  CHECK(read_file(out / "case1-r1" / "ftos.csv") != read_file(out / "case1-r2" / "ftos.csv"));  // different seeds
  CHECK_THAT(read_file(out / "table1.csv"), Catch::Contains("rmsd_m_std"));
  CHECK(run_protean("table1 --cases 9 --quiet --out '" + (fs::path(dir.path()) / "bad").string() + "'").exit_status ==
        2);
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

TEST_CASE("compare runs every scenario with every avoider into one table", "[cli][compare]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "cmp";
  const auto result =
      run_protean("compare '" + kWorlds + "/traps/u_facing.yaml' '" + kWorlds +
                  "/traps/closed_ring.yaml' --avoiders tangent_bug,bug0 --set mission.stuck_timeout_s=60 "
                  "--quiet --out '" +
                  out.string() + "'");
  INFO(result.output);
  REQUIRE(result.exit_status == 0);  // runs that end early are results, not failures
  const std::string csv = read_file(out / "compare.csv");
  CHECK_THAT(csv, Catch::Contains("trap_u_facing,tangent_bug,completed,"));
  CHECK_THAT(csv, Catch::Contains("trap_u_facing,bug0,stuck,"));
  CHECK_THAT(csv, Catch::Contains("trap_closed_ring,tangent_bug,unreachable,"));
  CHECK_THAT(read_file(out / "compare.md"), Catch::Contains("| trap_u_facing | completed · "));
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 5);  // header and 2 x 2 runs
  CHECK(fs::exists(out / "u_facing" / "bug0" / "trajectory.png"));
  const auto bad = run_protean("compare '" + kWorlds + "/traps/u_facing.yaml' --avoiders nosuch --quiet --out '" +
                               (fs::path(dir.path()) / "bad").string() + "'");
  CHECK(bad.exit_status == 2);
  CHECK_THAT(bad.output, Catch::Contains("--avoiders: expected avoider names among"));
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

TEST_CASE("a folder that holds a run is not written over, unless --overwrite, which replaces it whole",
          "[cli][folders]") {
  TempDir dir;
  const std::string out = dir.path() + "/x";
  // fig2 with frames, then fig3 into the same folder.
  REQUIRE(run_protean("run '" + kWorlds + "/fig2.yaml' --quiet --no-render --duration 5 --frames --fps 2 --out '" +
                      out + "'")
              .exit_status == 0);
  const std::string summary_before = read_file(out + "/summary.json");
  const auto refused = run_protean("run '" + kWorlds + "/fig3.yaml' --quiet --out '" + out + "'");
  CHECK(refused.exit_status == 2);
  CHECK_THAT(refused.output, Catch::Contains("already holds a run of 'fig2'"));
  CHECK_THAT(refused.output, Catch::Contains("--overwrite"));
  CHECK(read_file(out + "/summary.json") == summary_before);
  CHECK(fs::exists(out + "/frames"));

  const auto replaced =
      run_protean("run '" + kWorlds + "/fig3.yaml' --quiet --no-render --overwrite --out '" + out + "'");
  INFO(replaced.output);
  REQUIRE(replaced.exit_status == 0);
  CHECK(nlohmann::json::parse(read_file(out + "/summary.json"))["scenario"] == "fig3");
  CHECK_FALSE(fs::exists(out + "/frames"));  // nothing of the old run is left
  for (const auto& entry : fs::directory_iterator(dir.path())) CHECK(entry.path().filename() == "x");  // no leftovers

  // A folder of other things is not a run folder, --overwrite or not.
  const std::string notes = dir.path() + "/notes";
  fs::create_directories(notes);
  std::ofstream(notes + "/todo.txt") << "mine\n";
  const auto other = run_protean("run '" + kWorlds + "/fig2.yaml' --quiet --overwrite --out '" + notes + "'");
  CHECK(other.exit_status == 2);
  CHECK_THAT(other.output, Catch::Contains("holds no run (files such as todo.txt)"));
  CHECK(read_file(notes + "/todo.txt") == "mine\n");
}

TEST_CASE("an overwrite killed mid-run leaves the old run whole", "[cli][folders]") {
  TempDir dir;
  const std::string out = dir.path() + "/x";
  REQUIRE(run_protean("run '" + kWorlds + "/paper_empty.yaml' --quiet --duration 20 --out '" + out + "'").exit_status ==
          0);
  const std::string summary = read_file(out + "/summary.json");
  const std::string trajectory = read_file(out + "/trajectory.csv");
  const auto killed =
      protean::test::run_process("timeout -s KILL 1.5 '" + std::string(PROTEAN_EXE) + "' run '" + kWorlds +
                                 "/paper_empty.yaml' --quiet --no-render --laps 50 --overwrite --out '" + out + "'");
  CHECK(killed.exit_status != 0);
  CHECK(read_file(out + "/summary.json") == summary);
  CHECK(read_file(out + "/trajectory.csv") == trajectory);
  CHECK(run_protean("render '" + out + "' --size 200x200 --out '" + dir.path() + "/x.png'").exit_status == 0);
  // The half-written run beside it is cleared by the next overwrite.
  REQUIRE(
      run_protean("run '" + kWorlds + "/fig2.yaml' --quiet --no-render --overwrite --out '" + out + "'").exit_status ==
      0);
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    CHECK(entry.path().filename().string().find("overwrite") == std::string::npos);
  }
}

TEST_CASE("two writers of one folder: the second is refused at once, the first writes what a lone run writes",
          "[cli][folders]") {
  TempDir dir;
  const std::string out = dir.path() + "/shared";
  const std::string args = "run '" + kWorlds + "/paper_empty.yaml' --quiet --no-render --duration 600 ";
  start_protean(args + "--out '" + out + "'", dir.path() + "/first.log");
  REQUIRE(wait_for([&] { return protean::sim::folder_writer(out).has_value(); }));
  const auto second = run_protean(args + "--out '" + out + "'");
  CHECK(second.exit_status == 2);
  CHECK_THAT(second.output, Catch::Contains("is being written by process"));
  const auto overwrite = run_protean(args + "--overwrite --out '" + out + "'");
  CHECK(overwrite.exit_status == 2);
  // A reader waits its turn too.
  const auto render = run_protean("render '" + out + "'");
  CHECK(render.exit_status == 2);
  CHECK_THAT(render.output, Catch::Contains("is being written by process"));
  REQUIRE(wait_for([&] { return !protean::sim::folder_writer(out).has_value() && fs::exists(out + "/summary.json"); }));
  REQUIRE(run_protean(args + "--out '" + dir.path() + "/alone'").exit_status == 0);
  CHECK(read_file(out + "/trajectory.csv") == read_file(dir.path() + "/alone/trajectory.csv"));
  CHECK(read_file(out + "/ftos.csv") == read_file(dir.path() + "/alone/ftos.csv"));
}

TEST_CASE("two sweeps into one folder: the second is refused, the first completes", "[cli][folders][sweep]") {
  TempDir dir;
  const std::string sweep = dir.path() + "/tiny.yaml";
  std::ofstream(sweep) << "version: 1\nscenario: " << kWorlds << "/paper_empty.yaml\nseeds: 2\n"
                       << "set: {duration_s: 200, mission.laps: 0, metrics.compare_with_fto_free: false}\n"
                       << "parameters:\n  ground.friction: [0.8, 0.1]\n";
  const std::string out = dir.path() + "/sweep";
  start_protean("sweep '" + sweep + "' --quiet --out '" + out + "'", dir.path() + "/first.log");
  REQUIRE(wait_for([&] { return protean::sim::folder_writer(out).has_value(); }));
  const auto second = run_protean("sweep '" + sweep + "' --quiet --out '" + out + "'");
  CHECK(second.exit_status == 2);
  CHECK_THAT(second.output, Catch::Contains("is being written by process"));
  const auto merge = run_protean("merge '" + out + "' --out '" + dir.path() + "/merged'");
  CHECK(merge.exit_status == 2);  // a shard still running is no result yet
  REQUIRE(wait_for([&] { return !protean::sim::folder_writer(out).has_value(); }));
  const std::string table = read_file(out + "/sweep.csv");
  CHECK(std::count(table.begin(), table.end(), '\n') == 5);  // header and 4 runs
  CHECK(table.find("duration_reached") != std::string::npos);
}

TEST_CASE("a sweep, its shards merged, and a resumed sweep give the same sweep.csv", "[cli][sweep]") {
  TempDir dir;
  const std::string sweep = dir.path() + "/tiny.yaml";
  std::ofstream(sweep) << "version: 1\nscenario: " << kWorlds << "/paper_empty.yaml\nseeds: 2\n"
                       << "set: {duration_s: 6, mission.laps: 0, metrics.compare_with_fto_free: false}\n"
                       << "parameters:\n  ground.friction: [0.8, 0.1]\n  fto.t_s_range_s: [[0, 2], [2, 20]]\n";
  const auto whole = run_protean("sweep " + sweep + " --out " + dir.path() + "/whole --jobs 2");
  INFO(whole.output);
  REQUIRE(whole.exit_status == 0);
  const std::string table = read_file(dir.path() + "/whole/sweep.csv");
  // Header and 8 rows, every run completed its 6 s.
  CHECK(std::count(table.begin(), table.end(), '\n') == 9);
  CHECK(table.rfind("run,seed_index,ground.friction,fto.t_s_range_s,status,", 0) == 0);
  CHECK(table.find("duration_reached") != std::string::npos);
  CHECK(table.find("\"[0, 2]\"") != std::string::npos);  // list values quoted

  std::string shards;
  for (int k = 1; k <= 3; ++k) {
    const std::string out = dir.path() + "/shard" + std::to_string(k);
    const auto shard = run_protean("sweep " + sweep + " --quiet --shard " + std::to_string(k) + "/3 --out " + out);
    CHECK(shard.exit_status == 0);
    shards += " " + out;
  }
  const auto merged = run_protean("merge" + shards + " --out " + dir.path() + "/merged");
  INFO(merged.output);
  REQUIRE(merged.exit_status == 0);
  CHECK(read_file(dir.path() + "/merged/sweep.csv") == table);
  // The means over the seeds: one row per setting (4), from the sweep and from the merge.
  const std::string means = read_file(dir.path() + "/whole/sweep_means.csv");
  CHECK(means.rfind("ground.friction,fto.t_s_range_s,runs,sim_time_s,sim_time_s_std,", 0) == 0);
  CHECK(std::count(means.begin(), means.end(), '\n') == 5);
  CHECK_THAT(means, Catch::Contains("\n0.8,\"[0, 2]\",2,6,0,"));  // 2 seeds, both ran 6 s: mean 6, spread 0
  CHECK(read_file(dir.path() + "/merged/sweep_means.csv") == means);
  const auto with_table =
      run_protean("sweep " + sweep + " --out " + dir.path() + "/whole --table metrics.ftos,collisions");
  INFO(with_table.output);
  CHECK(with_table.exit_status == 0);
  CHECK_THAT(read_file(dir.path() + "/whole/sweep_means.md"),
             Catch::Contains("| ground.friction | fto.t_s_range_s | runs | metrics.ftos | collisions |"));
  CHECK(run_protean("sweep " + sweep + " --out " + dir.path() + "/whole --table metrics.nosuch").exit_status == 2);
  // Two shards of three: the merge says what is missing, with status 3.
  const auto partial =
      run_protean("merge " + dir.path() + "/shard1 " + dir.path() + "/shard2 --out " + dir.path() + "/partial");
  CHECK(partial.exit_status == 3);
  CHECK_THAT(partial.output, Catch::Contains("missing"));

  // Resume: finished runs are skipped; a run without a summary (interrupted) runs again.
  fs::remove(dir.path() + "/whole/runs/run-000005/summary.json");
  const auto resumed = run_protean("sweep " + sweep + " --out " + dir.path() + "/whole");
  INFO(resumed.output);
  CHECK(resumed.exit_status == 0);
  CHECK_THAT(resumed.output, Catch::Contains("(7 finished before)"));
  CHECK(read_file(dir.path() + "/whole/sweep.csv") == table);
  // Another sweep into the same folder is refused.
  std::ofstream(sweep, std::ios::app) << "  seed: [3]\n";
  const auto other = run_protean("sweep " + sweep + " --out " + dir.path() + "/whole");
  CHECK(other.exit_status == 2);
  CHECK_THAT(other.output, Catch::Contains("another sweep"));
}

TEST_CASE("a bad sweep value is refused before any run starts", "[cli][sweep]") {
  TempDir dir;
  const std::string sweep = dir.path() + "/bad.yaml";
  std::ofstream(sweep) << "version: 1\nscenario: " << kWorlds << "/paper_empty.yaml\n"
                       << "parameters:\n  ground.friction: [0.8, -0.5]\n";
  const auto result = run_protean("sweep " + sweep + " --out " + dir.path() + "/out");
  CHECK(result.exit_status == 2);
  CHECK_THAT(result.output, Catch::Contains("bad.yaml:4:") && Catch::Contains("ground.friction"));
  CHECK_FALSE(fs::exists(dir.path() + "/out"));
}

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

TEST_CASE("a full disk or an unwritable folder: a clear error, never a silent partial result", "[cli][faults]") {
  TempDir dir;
  // Not enough room for what the run would write: refused before it starts, nothing left.
  const fs::path big = fs::path(dir.path()) / "big";
  const auto refused =
      run_protean("run " + kWorlds + "/paper_empty.yaml --laps 1000000 --quiet --out '" + big.string() + "'");
  CHECK(refused.exit_status == 2);
  CHECK_THAT(refused.output, Catch::Contains("needs about") && Catch::Contains("MB free"));
  CHECK_FALSE(fs::exists(big));
  // A folder that cannot be made.
  const auto unwritable = run_protean("run " + kWorlds + "/paper_empty.yaml --quiet --out /proc/protean-test");
  CHECK(unwritable.exit_status == 2);
  CHECK_THAT(unwritable.output, Catch::Contains("/proc/protean-test"));
  // The disk fills during the run (a file size limit stands in for it): the run stops,
  // says so, and trajectory.csv never appears complete.
  const fs::path full = fs::path(dir.path()) / "full";
  const auto filled = protean::test::run_process("ulimit -f 1000; '" + std::string(PROTEAN_EXE) + "' run " + kWorlds +
                                                 "/paper_empty.yaml --no-render --quiet --out '" + full.string() + "'");
  INFO(filled.output);
  CHECK(filled.exit_status == 3);
  CHECK_THAT(filled.output, Catch::Contains("writing trajectory.csv failed") && Catch::Contains("nothing in"));
  CHECK_FALSE(fs::exists(full / "trajectory.csv"));
  CHECK(fs::exists(full / "trajectory.csv.part"));
  const auto summary = nlohmann::json::parse(read_file(full / "summary.json"));
  CHECK(summary["status"] == "output_error");
}

TEST_CASE("soak: 200 laps with FTOs complete without a collision, twice identically", "[.soak]") {
  TempDir dir;
  const std::string run = std::string("'") + PROTEAN_EXE + "' run " + kWorlds +
                          "/paper_empty.yaml --no-render --quiet --set metrics.compare_with_fto_free=false";
  // One lap first: the peak memory every longer run is measured against.
  REQUIRE(protean::test::run_process(run + " --laps 1 --out '" + dir.path() + "/one'").exit_status == 0);
  struct rusage usage {};
  getrusage(RUSAGE_CHILDREN, &usage);
  const long one_lap_kib = usage.ru_maxrss;
  // The two long runs side by side (two cores).
  const auto both = protean::test::run_process("(" + run + " --laps 200 --out '" + dir.path() + "/a') & (" + run +
                                               " --laps 200 --out '" + dir.path() + "/b') & wait");
  getrusage(RUSAGE_CHILDREN, &usage);
  const long long_kib = usage.ru_maxrss;
  for (const char* name : {"a", "b"}) {
    const auto summary = nlohmann::json::parse(read_file(fs::path(dir.path()) / name / "summary.json"));
    INFO(name << ": " << summary.dump());
    CHECK(summary["status"] == "completed");
    CHECK(summary["laps_completed"] == 200);
    CHECK(summary["collisions"] == 0);
    CHECK(summary["ftos"].get<int>() > 2500);
  }
  CHECK(read_file(fs::path(dir.path()) / "a" / "trajectory.csv") ==
        read_file(fs::path(dir.path()) / "b" / "trajectory.csv"));
  CHECK(read_file(fs::path(dir.path()) / "a" / "ftos.csv") == read_file(fs::path(dir.path()) / "b" / "ftos.csv"));
  // Memory is flat after the first lap: the metrics are streamed (the adversary in
  // constant memory); what grows is a few records per lap and FTO.
  const double per_lap_kib = static_cast<double>(long_kib - one_lap_kib) / 199.0;
  std::printf("soak: peak resident %.1f MB for 1 lap, %.1f MB for 200 laps (%.0f KB a lap)\n",
              static_cast<double>(one_lap_kib) / 1024.0, static_cast<double>(long_kib) / 1024.0, per_lap_kib);
  CHECK(per_lap_kib < 50.0);
}

TEST_CASE("SIGINT stops a sweep with its finished runs kept, and the sweep resumes to the same table",
          "[cli][signal][sweep]") {
  TempDir dir;
  const std::string sweep = dir.path() + "/long.yaml";
  // Runs of about 2 s each (1200 simulated s at paper_empty's 120 Hz), so that a signal
  // sent just after the first two have finished finds the next two in mid-run.
  std::ofstream(sweep) << "version: 1\nscenario: " << kWorlds << "/paper_empty.yaml\nseeds: 2\n"
                       << "set: {duration_s: 1200, mission.laps: 0, metrics.compare_with_fto_free: false}\n"
                       << "parameters:\n  ground.friction: [0.8, 0.5, 0.3, 0.1]\n";
  const std::string out = dir.path() + "/out";
  // The signal is timed by what the sweep has done, not by the clock: a fixed delay
  // either caught every run already finished or caught a run still starting up (before
  // its handler exists, where it dies with no summary) on a slower or busier machine.
  // The sweep alone gets SIGINT; it stops its running children with SIGTERM.
  const std::string command = "{ '" + std::string(PROTEAN_EXE) + "' sweep '" + sweep + "' --jobs 2 --out '" + out +
                              "' & pid=$!; i=0; until grep -qs duration_reached '" + out +
                              "'/runs/*/summary.json || [ $i -ge 1200 ]; do i=$((i+1)); sleep 0.05; done;"
                              " sleep 0.5; kill -INT $pid; wait $pid; }";
  const auto stopped = protean::test::run_process(command);
  INFO(stopped.output);
  CHECK(stopped.exit_status == 3);
  CHECK_THAT(stopped.output, Catch::Contains("interrupted") && Catch::Contains("run the same command again"));
  // What finished is kept and what stopped says so; nothing half-written.
  std::size_t interrupted = 0;
  std::size_t finished = 0;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    CHECK(entry.path().extension() != ".part");
    if (entry.path().filename() != "summary.json") continue;
    const auto status = nlohmann::json::parse(read_file(entry.path()))["status"];
    if (status == "interrupted") ++interrupted;
    if (status == "duration_reached") ++finished;
  }
  CHECK(interrupted >= 1);
  CHECK(finished >= 1);
  CHECK(finished < 8);
  const auto resumed = run_protean("sweep '" + sweep + "' --jobs 2 --out '" + out + "'");
  INFO(resumed.output);
  CHECK(resumed.exit_status == 0);
  const auto fresh = run_protean("sweep '" + sweep + "' --jobs 2 --quiet --out '" + dir.path() + "/fresh'");
  CHECK(fresh.exit_status == 0);
  CHECK(read_file(out + "/sweep.csv") == read_file(dir.path() + "/fresh/sweep.csv"));
}
