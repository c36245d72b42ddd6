// Determinism, not correctness: the same scenario on the same build writes, byte for byte,
// what tests/data/golden/ holds (`protean run worlds/paper_obstacles.yaml --duration 20
// --no-render --set metrics.compare_with_fto_free=false`). The stored files are this
// code's own output, so this test says nothing about whether the physics is right (the
// other tests do). A change that moves Bullet's results on purpose writes them again with
// that command and says so in its commit subject.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <catch2/catch.hpp>

#include "sim/run/run_scenario.hpp"
#include "tests/support/run_process.hpp"
#include "tests/support/run_simulation.hpp"

using namespace protean;

namespace {
std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
}  // namespace

TEST_CASE("determinism: 20 s of paper_obstacles on Bullet write, byte for byte, the stored trajectory and FTOs",
          "[golden]") {
  const sim::Scenario scenario = test::world_file(
      "paper_obstacles.yaml", {"duration_s=20", "output.render=false", "metrics.compare_with_fto_free=false"});
  test::TempDir dir;
  sim::Simulation simulation(scenario);
  sim::RunOptions options;
  options.out_dir = dir.path();
  sim::run_scenario(scenario, simulation, options);
  const std::filesystem::path golden = std::filesystem::path(PROTEAN_TEST_DATA_DIR) / "golden";
  const std::string trajectory = read_file(std::filesystem::path(dir.path()) / "trajectory.csv");
  REQUIRE(trajectory.size() > 100000);
  CHECK(trajectory == read_file(golden / "paper_obstacles_20s_trajectory.csv"));
  CHECK(read_file(std::filesystem::path(dir.path()) / "ftos.csv") ==
        read_file(golden / "paper_obstacles_20s_ftos.csv"));
}
