// Every strategy keeps the mission (every waypoint, every lap, inside the workspace, no
// collision) on the paper's worlds and on trap worlds with obstacles on the contour, and
// gives the same output for the same seed.
#include <set>

#include <catch2/catch.hpp>

#include "tests/support/run_simulation.hpp"

using namespace protean;

namespace {

const std::vector<std::string> kStrategies{
    "fto", "additional_waypoints", "random_turnback", "speed_modulation", "heading_jitter", "none"};

sim::Scenario strategy_world(const std::string& world, const std::string& strategy, const std::string& engine, int laps,
                             double intensity = 1.0) {
  return test::world_file(world, {"strategy.name=" + strategy, "strategy.intensity=" + std::to_string(intensity),
                                  "physics.engine=" + engine, "mission.laps=" + std::to_string(laps),
                                  "metrics.compare_with_fto_free=false"});
}

void check_mission_kept(const test::FinishedRun& run, std::size_t waypoints, int laps) {
  INFO(run.result.message);
  CHECK(run.result.status == sim::RunStatus::completed);
  CHECK(run.result.laps_completed == laps);
  CHECK(run.result.collisions == 0);
  // Every waypoint visited (the idleness table has one entry per waypoint visited twice).
  std::set<int> visited;
  for (const auto& w : run.summary["metrics"]["idleness"]) visited.insert(w["waypoint"].get<int>());
  CHECK(visited.size() == waypoints);
}

}  // namespace

TEST_CASE("every strategy keeps the mission on the paper's worlds and trap worlds (kinematic)",
          "[scenario][strategies]") {
  for (const std::string world : {"paper_empty.yaml", "paper_obstacles.yaml", "traps/u_on_contour.yaml",
                                  "traps/pillar_field.yaml", "traps/bounded_pillars.yaml"}) {
    for (const auto& strategy : kStrategies) {
      for (const double intensity : {0.5, 1.0, 2.0}) {
        INFO(world << ", " << strategy << " at " << intensity);
        check_mission_kept(test::run_simulation(strategy_world(world, strategy, "kinematic", 3, intensity)), 4, 3);
      }
    }
  }
}

TEST_CASE("every strategy keeps the mission on the rigid-body engine", "[scenario][strategies]") {
  for (const std::string world : {"paper_obstacles.yaml", "traps/u_on_contour.yaml"}) {
    for (const auto& strategy : kStrategies) {
      INFO(world << ", " << strategy);
      check_mission_kept(test::run_simulation(strategy_world(world, strategy, "bullet", 2)), 4, 2);
    }
  }
}

TEST_CASE("every strategy gives the same output for the same seed, and another for another", "[scenario][strategies]") {
  for (const auto& strategy : kStrategies) {
    INFO(strategy);
    const auto a = test::run_simulation(strategy_world("paper_empty.yaml", strategy, "kinematic", 2));
    const auto b = test::run_simulation(strategy_world("paper_empty.yaml", strategy, "kinematic", 2));
    REQUIRE(a.rows.size() == b.rows.size());
    bool same = true;
    for (std::size_t i = 0; i < a.rows.size(); ++i) {
      same = same && a.rows[i].x_m == b.rows[i].x_m && a.rows[i].y_m == b.rows[i].y_m &&
             a.rows[i].yaw_rad == b.rows[i].yaw_rad;
    }
    CHECK(same);
    CHECK(a.summary["metrics"] == b.summary["metrics"]);
    if (strategy == "none") continue;
    // Another seed: the random strategies draw from `seed`, the chaotic ones from fto.seed_xy.
    auto other = strategy_world("paper_empty.yaml", strategy, "kinematic", 2);
    other.seed = 2;
    other.fto.seed_xy = {0.21, 0.37};
    const auto c = test::run_simulation(other);
    CHECK(c.summary["metrics"]["mean_lap_s"] != a.summary["metrics"]["mean_lap_s"]);
  }
}
