// Every shipped robot, in its own world (the paper's case study 5.1 with the robot
// swapped in), patrols a lap with FTOs: completed, no collision, every FTO in its way avoided. The
// robots' wheel loops run on the gains designed for them.
#include <string>

#include <catch2/catch.hpp>

#include "tests/support/run_simulation.hpp"

using namespace protean;

TEST_CASE("every shipped robot completes a lap of the paper's world with FTOs", "[scenario][robots]") {
  for (const std::string world : {"paper_empty", "burger_bot", "cargo_bot"}) {
    INFO(world);
    const auto run = test::run_simulation(test::world_file(world + ".yaml", {"mission.laps=1", "output.render=false"}));
    INFO(run.result.message);
    CHECK(run.result.status == sim::RunStatus::completed);
    CHECK(run.result.laps_completed == 1);
    CHECK(run.result.collisions == 0);
    CHECK(run.result.ftos >= 10);
    // Every FTO in the robot's way was avoided (ftos.csv: in_way, avoided).
    int in_way = 0;
    int avoided = 0;
    for (const auto& row : run.ftos) {
      in_way += row.at(10) == "1";
      avoided += row.at(10) == "1" && row.at(11) == "1";
    }
    CHECK(in_way >= 8);
    CHECK(avoided == in_way);
  }
}
