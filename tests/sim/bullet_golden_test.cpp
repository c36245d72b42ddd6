// The Bullet engine behind the engine interface writes, byte for byte, what the run loop
// wrote before the interface existed (tests/data/golden/, first written by commit d8e70ce
// with `protean run worlds/paper_obstacles.yaml --duration 20 --no-render --set
// metrics.compare_with_fto_free=false`; written again with it when each wheel and caster
// got one centred ground contact and the paper's worlds 120 Hz, and when casters lost their
// friction rows for an explicit Coulomb force, and when casters became part of the
// multibody's base and scan rays were turned by the heading instead of two trigonometric
// calls each, and when the paper's worlds took the paper's 12 m workspace and the mission
// rules of docs/controllers.md, "The mission comes first"). A change that moves
// Bullet's results on purpose writes them again with that command and says so in its
// commit.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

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

TEST_CASE("the Bullet engine writes what the run loop wrote before the engine interface", "[golden]") {
  const sim::Scenario scenario =
      test::world_file("paper_obstacles.yaml", {"duration_s=20", "output.render=false", "metrics.compare_with_fto_free=false"});
  test::TempDir dir;
  sim::Simulation simulation(scenario);
  sim::RunOptions options;
  options.out_dir = dir.path();
  sim::run_scenario(scenario, simulation, options);
  const std::filesystem::path golden = std::filesystem::path(PROTEAN_TEST_DATA_DIR) / "golden";
  const std::string trajectory = read_file(std::filesystem::path(dir.path()) / "trajectory.csv");
  REQUIRE(trajectory.size() > 100000);
  CHECK(trajectory == read_file(golden / "paper_obstacles_20s_trajectory.csv"));
  CHECK(read_file(std::filesystem::path(dir.path()) / "ftos.csv") == read_file(golden / "paper_obstacles_20s_ftos.csv"));
}
