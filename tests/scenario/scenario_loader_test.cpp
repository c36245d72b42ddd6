#include "sim/scenario/scenario_loader.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

using namespace protean::sim;
using namespace protean::sim::scenario;
using protean::sim::ScenarioError;

namespace {

/// `yaml` as a scenario; the version line every scenario states is added at the end (so
/// that error line numbers stay those of `yaml`) unless `yaml` has one.
Scenario load_text(const std::string& yaml, std::vector<std::string> overrides = {}) {
  const std::string text = yaml.find("version:") == std::string::npos ? yaml + "\nversion: 1\n" : yaml;
  return load_scenario_text(text, "inline.yaml", worlds_dir(), overrides);
}

std::string error_of(const std::string& yaml, std::vector<std::string> overrides = {}) {
  try {
    load_text(yaml, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

std::vector<std::filesystem::path> shipped_worlds() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(worlds_dir())) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("a scenario with only its version is the paper's case study with every default", "[scenario]") {
  const Scenario s = load_text("version: 1\n");
  CHECK(s.physics.physics_hz == 240);
  CHECK(s.sensor.max_range_m == 0.5);
  CHECK(s.sensor.min_range_m == 0.02);
  CHECK(s.controller.cruise_speed_mps == 0.25);
  CHECK(s.fto.seed_xy == Eigen::Vector2d(0.18, 0.35));
  CHECK(s.mission.waypoints_m.size() == 4);
  CHECK(std::filesystem::exists(s.robot.urdf_file));
}

TEST_CASE("an empty or comment-only scenario, or one without a version, is refused", "[scenario]") {
  for (const std::string text : {"", "\n\n", "# all commented out\n# seed: 2\n", "~\n"}) {
    INFO("'" << text << "'");
    CHECK_THROWS_WITH(load_scenario_text(text, "inline.yaml", worlds_dir()), Catch::Contains("an empty scenario"));
  }
  CHECK_THROWS_WITH(load_scenario_text("seed: 2\n", "inline.yaml", worlds_dir()),
                    Catch::Contains("inline.yaml:1:1: version: expected 'version: 1'"));
  // --set cannot stand in for the file's own version.
  const std::vector<std::string> sets{"version=1"};
  CHECK_THROWS_WITH(load_scenario_text("", "inline.yaml", worlds_dir(), sets), Catch::Contains("an empty scenario"));
}

TEST_CASE("every shipped world validates", "[scenario]") {
  const auto files = shipped_worlds();
  REQUIRE_FALSE(files.empty());
  for (const auto& file : files) {
    INFO(file.string());
    CHECK_NOTHROW(load_scenario_file(file));
  }
}

TEST_CASE("a resolved scenario reads back to the same resolved scenario", "[scenario]") {
  for (const auto& file : shipped_worlds()) {
    INFO(file.string());
    const Scenario first = load_scenario_file(file);
    const std::string yaml = scenario_to_yaml(first);
    const Scenario second = load_scenario_text(yaml, "resolved.yaml", "/nonexistent-base");
    CHECK(scenario_to_yaml(second) == yaml);
    CHECK(second.robot.urdf_file == first.robot.urdf_file);
    CHECK(second.mission.waypoints_m == first.mission.waypoints_m);
  }
  // Values that do not print exactly in few digits survive too.
  const Scenario odd =
      load_text("", {"controller.cruise_speed_mps=0.1234567890123456789", "fto.seed_xy=[0.3333333333333333, 0.1]"});
  const Scenario back = load_text(scenario_to_yaml(odd));
  CHECK(back.controller.cruise_speed_mps == odd.controller.cruise_speed_mps);
  CHECK(back.fto.seed_xy == odd.fto.seed_xy);
}

TEST_CASE("command-line overrides set values, list items and absent sections", "[scenario]") {
  const Scenario s =
      load_text("obstacles:\n  - type: box\n    size_m: [1, 1, 1]\n",
                {"sensor.ray_count=36", "obstacles.0.size_m=[2, 3, 4]",
                 "ground.patches=[{min_m: [0, 0], max_m: [2, 2], friction: 0.05}]", "robot.motor.torque_limit_nm=0.3"});
  CHECK(s.sensor.ray_count == 36);
  CHECK(s.obstacles.at(0).size_m == Eigen::Vector3d(2, 3, 4));
  REQUIRE(s.ground.patches.size() == 1);
  CHECK(s.ground.patches[0].friction == 0.05);
  CHECK(s.robot.motor.torque_limit_nm == 0.3);
  CHECK(load_text("", {"obstacles=[{type: box, size_m: [1,1,1]}]", "obstacles[0].size_m=[2,2,2]"}).obstacles.size() ==
        1);
}

TEST_CASE("errors from --set name the option, not the file", "[scenario]") {
  const std::string message = error_of("", {"sensor.rate_hz=7"});
  CHECK_THAT(message, Catch::Contains("--set sensor.rate_hz=7"));
  CHECK_THAT(message, Catch::Contains("divides physics.physics_hz"));
  CHECK_THAT(error_of("", {"sensor.ray_count"}), Catch::Contains("key.path=value"));
  CHECK_THAT(error_of("", {"obstacles.3.size_m=[1,1,1]"}), Catch::Contains("a path through maps"));
  CHECK_THAT(error_of("", {"sensor.bogus=1"}), Catch::Contains("unknown key 'bogus'"));
  CHECK_THAT(error_of("", {"fto.seed_xy=[0.1,"}), Catch::Contains("YAML syntax"));
}

TEST_CASE("strict reading: every value is type and range checked", "[scenario]") {
  CHECK_THAT(error_of("sensor:\n  fov_deg: 0\n"), Catch::Contains("(0, 360]"));
  CHECK_THAT(error_of("sensor:\n  min_range_m: 0.6\n"), Catch::Contains("less than max_range_m"));
  CHECK_THAT(error_of("seed: -1\n"), Catch::Contains("seed"));
  CHECK_THAT(error_of("output:\n  image_size_px: [10, 10]\n"), Catch::Contains("output.image_size_px[0]"));
  CHECK_THAT(error_of("controller:\n  params: {gain: x}\n"), Catch::Contains("controller.params.gain"));
  CHECK_THAT(error_of("mission:\n  waypoints_m: [[1, 1], [2]]\n"), Catch::Contains("mission.waypoints_m[1]"));
  CHECK_THAT(error_of("fto:\n  source: scripted\n"), Catch::Contains("at least one scripted FTO"));
  CHECK(error_of("robot:\n  chassis_mass_kg: ~\n") == "no error");
  // agmon_p takes the word optimal for null (the abstract model's p*), and no other word.
  CHECK(error_of("team:\n  agmon_p: optimal\n") == "no error");
  CHECK_FALSE(load_scenario_text("version: 1\nteam: {agmon_p: optimal}\n", "t", worlds_dir()).team.agmon_p);
  CHECK_THAT(error_of("team:\n  agmon_p: optimum\n"), Catch::Contains("team.agmon_p"));
  CHECK_THAT(error_of("robot:\n  chassis_mass_kg: optimal\n"), Catch::Contains("robot.chassis_mass_kg"));
}

TEST_CASE("docs/scenario-reference.md is the schema's own reference", "[scenario]") {
  std::ifstream in(std::string(PROTEAN_SOURCE_DIR) + "/docs/scenario-reference.md");
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  INFO("regenerate with: build/bin/protean schema > docs/scenario-reference.md (see docs/scenario.md)");
  CHECK(text.str().find(scenario_reference_markdown()) != std::string::npos);
}
