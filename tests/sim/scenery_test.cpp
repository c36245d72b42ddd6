// The scenery (ground and obstacles) lives in Bullet's broadphase only, out of the
// world's object list (sim/world/physics_world.hpp): a run must be exactly the run of a
// world holding it in the list, and obstacles nobody comes near must change nothing.
#include "sim/bench/scenery.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "sim/run/simulation.hpp"
#include "sim/world/mesh_loader.hpp"
#include "tests/support/run_process.hpp"
#include "tests/support/tiny_world.hpp"

using namespace protean;
namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct RunFiles {
  std::string trajectory, ftos, laps;
  std::int64_t collisions = 0;
};

RunFiles run_files(const sim::Scenario& scenario) {
  test::TempDir dir;
  sim::Simulation simulation(scenario);
  sim::RunOptions options;
  options.out_dir = dir.path();
  const sim::RunResult result = simulation.run(options);
  return {read_file(fs::path(dir.path()) / "trajectory.csv"), read_file(fs::path(dir.path()) / "ftos.csv"),
          read_file(fs::path(dir.path()) / "laps.csv"), result.collisions};
}

std::vector<fs::path> shipped_worlds() {
  std::vector<fs::path> worlds;
  for (const fs::path& folder : {sim::scenario::worlds_dir(), sim::scenario::worlds_dir() / "traps"}) {
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (entry.path().extension() == ".yaml") worlds.push_back(entry.path());
    }
  }
  std::sort(worlds.begin(), worlds.end());
  return worlds;
}

const std::vector<std::string> kShortRun{"duration_s=60", "output.render=false", "metrics.compare_with_fto_free=false"};

}  // namespace

TEST_CASE("every shipped world runs byte-identically with its scenery in or out of Bullet's object list", "[scenery]") {
  const std::vector<fs::path> worlds = shipped_worlds();
  REQUIRE(worlds.size() >= 15);
  for (const auto& world : worlds) {
    INFO(world.filename().string());
    sim::Scenario scenario = sim::scenario::load_scenario_file(world, kShortRun);
    scenario.team.size = 1;  // a team world: its robot 0 alone, in the same scenery
    const RunFiles out = run_files(scenario);
    scenario.physics.scenery_in_object_list = true;
    const RunFiles listed = run_files(scenario);
    CHECK(out.trajectory.size() > 1000);
    CHECK(out.trajectory == listed.trajectory);
    CHECK(out.ftos == listed.ftos);
    CHECK(out.laps == listed.laps);
  }
}

TEST_CASE("pushed into a box, the robot's contacts are the same with the scenery in or out of the list", "[scenery]") {
  sim::Scenario scenario = test::scenario_from(R"(
robot: {start: {position_m: [0, 0], yaw_deg: 0}}
obstacles:
  - {type: box, position_m: [0.6, 0.05], yaw_deg: 10, size_m: [0.3, 1.0, 0.4]}
  - {type: box, position_m: [0.65, -0.5], size_m: [0.2, 0.2, 0.4]}
)");
  auto poses = [](sim::Scenario s) {
    sim::RobotWorld world(s);
    std::vector<double> values;
    int touching_steps = 0;
    test::push(world, 0.3, 0.25, 6.0, [&] {
      const auto pose = world.robot().pose();
      values.insert(values.end(), {pose.x_m, pose.y_m, pose.yaw_rad});
      touching_steps += world.physics().contacts().robot_touches_obstacle() ? 1 : 0;
    });
    return std::pair{values, touching_steps};
  };
  const auto [out, out_touching] = poses(scenario);
  scenario.physics.scenery_in_object_list = true;
  const auto [listed, listed_touching] = poses(scenario);
  CHECK(out_touching > 240);  // it pressed against the box for over a second
  CHECK(out_touching == listed_touching);
  CHECK(out == listed);
}

TEST_CASE("thousands of boxes off the robot's way change nothing in its run", "[scenery]") {
  sim::Scenario scenario =
      sim::scenario::load_scenario_file(sim::scenario::worlds_dir() / "paper_empty.yaml", kShortRun);
  const RunFiles empty = run_files(scenario);
  sim::bench::ScatteredBoxes spec;
  spec.count = 2000;
  const auto boxes = sim::bench::scattered_boxes(scenario.mission.waypoints_m, scenario.mission.loop, spec);
  REQUIRE(boxes.size() == 2000);
  for (const auto& box : boxes) {
    CHECK(sim::bench::distance_to_contour(scenario.mission.waypoints_m, true, box.position_m) >= spec.clearance_m);
  }
  scenario.obstacles = boxes;
  scenario.workspace.min_m = {-20, -20};
  scenario.workspace.max_m = {32, 32};
  const RunFiles crowded = run_files(scenario);
  CHECK(crowded.trajectory == empty.trajectory);
  CHECK(crowded.ftos == empty.ftos);
}

TEST_CASE("the generated building mesh spans its box and has the triangles asked for", "[scenery]") {
  test::TempDir dir;
  const fs::path obj = fs::path(dir.path()) / "building.obj";
  const std::int64_t triangles = sim::bench::write_building_obj(obj, {4.0, 2.0, 1.0}, 20000);
  CHECK(triangles >= 20000);
  CHECK(triangles < 24000);
  const sim::TriangleMesh mesh = sim::load_obj_mesh(obj, 1.0, "obstacles[0].file");
  CHECK(static_cast<std::int64_t>(mesh.triangles.size()) == triangles);
  Eigen::Vector3d lo = mesh.vertices_m.front(), hi = lo;
  for (const auto& v : mesh.vertices_m) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  CHECK(lo.isApprox(Eigen::Vector3d(-2.0, -1.0, 0.0), 1e-6));
  CHECK(hi.isApprox(Eigen::Vector3d(2.0, 1.0, 1.0), 1e-6));
}
