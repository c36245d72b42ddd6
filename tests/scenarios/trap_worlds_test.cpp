// The trap worlds on the real physics: TangentBug reaches every reachable goal without
// touching anything, and says a goal inside a closed ring is unreachable in bounded time.
#include <catch2/catch.hpp>

#include "tests/support/run_simulation.hpp"

using namespace protean;

namespace {

test::FinishedRun run_trap(const std::string& file, const std::string& avoider = "tangent_bug") {
  return test::run_simulation(test::world_file("traps/" + file, {"controller.avoider=" + avoider}));
}

}  // namespace

TEST_CASE("TangentBug reaches the goal of every reachable trap world with no collision", "[scenario][traps]") {
  for (const std::string file :
       {"u_facing.yaml", "long_wall.yaml", "door_wall.yaml", "room_door_away.yaml", "pillar_field.yaml",
        "u_on_contour.yaml", "spiral.yaml", "nested_u.yaml", "zigzag.yaml"}) {
    INFO(file);
    const auto run = run_trap(file);
    INFO(run.result.message);
    CHECK(run.result.status == sim::RunStatus::completed);
    CHECK(run.result.collisions == 0);
  }
}

TEST_CASE("a goal inside a closed ring ends the run as unreachable after one loop, long before the stuck timeout",
          "[scenario][traps]") {
  const auto run = run_trap("closed_ring.yaml");
  INFO(run.result.message);
  REQUIRE(run.result.status == sim::RunStatus::unreachable);
  CHECK_THAT(run.result.message, Catch::Contains("waypoint 0 at (6, 6) is unreachable"));
  CHECK(run.result.collisions == 0);
  CHECK(run.result.sim_time_s < 100.0);  // stuck_timeout_s is 200 s
  // And the other way round: the robot shut in, the goal outside.
  const auto inside = run_trap("robot_in_ring.yaml");
  CHECK(inside.result.status == sim::RunStatus::unreachable);
  CHECK(inside.result.sim_time_s < 100.0);
}

TEST_CASE("the long way round a block, twice the no-progress limit away from the goal, is not stuck",
          "[scenario][traps]") {
  // A walled 10 m x 5 m yard, a 7 m x 2 m block in it, the corridor on its left closed by a
  // wall: the goal, 3.45 m straight ahead, is 21 m round the block. The robot keeps away
  // from the goal for about a minute, on new ground all the way; the run ended `stuck`
  // at 35 s while the stuck test counted only the distance to the goal.
  const auto run = test::run_simulation(
      test::scenario_from("workspace: {min_m: [0, 0], max_m: [10, 5], walls: true}\n"
                          "robot: {start: {position_m: [0.75, 4.2], yaw_deg: -90}}\n"
                          "fto: {enabled: false}\n"
                          "mission: {waypoints_m: [[0.75, 0.75]], loop: false, laps: 1, stuck_timeout_s: 30}\n"
                          "obstacles: [{type: box, position_m: [5, 2.5], size_m: [7, 2, 0.5]},"
                          " {type: box, position_m: [0.75, 2.5], size_m: [1.5, 0.2, 0.5]}]\n"));
  INFO(run.result.message);
  REQUIRE(run.result.status == sim::RunStatus::completed);
  CHECK(run.result.collisions == 0);
  CHECK(run.result.sim_time_s > 60.0);  // the way round was taken
}

TEST_CASE("the U defeats Bug0 (it is allowed to), not Bug2", "[scenario][traps]") {
  CHECK(run_trap("u_facing.yaml", "bug0").result.status == sim::RunStatus::stuck);
  const auto bug2 = run_trap("u_facing.yaml", "bug2");
  CHECK(bug2.result.status == sim::RunStatus::completed);
  CHECK(bug2.result.collisions == 0);
}

TEST_CASE("in the paper's open workspace the robot stays inside and gets round a dock and a U with FTOs on",
          "[scenario][traps][workspace]") {
  for (const std::string file : {"bounded_pillars.yaml", "dock_on_border.yaml", "u_facing_open.yaml"}) {
    INFO(file);
    const auto run = run_trap(file);
    INFO(run.result.message);
    CHECK(run.result.status == sim::RunStatus::completed);
    CHECK(run.result.collisions == 0);
    CHECK(run.result.ftos > 20);  // the FTOs were there all along
  }
}

TEST_CASE("creeping off the border on an arc, the robot's footprint stays inside it", "[scenario][traps][workspace]") {
  // Case-7 timings in the U world: a dodge ends 0.2 m from the border, and the reflex
  // creeps off it. An arc that only kept the footprint as near the sampled border as it
  // already was swung a rear corner between two rays' hits and over the border (the run
  // ended left_workspace at t = 417 s); the arc must keep the whole 3 cm margin.
  const auto run = test::run_simulation(
      test::world_file("traps/u_facing_open.yaml", {"fto.t_s_range_s=[0, 10]", "fto.t_a_range_s=[0.3, 5]"}));
  INFO(run.result.message);
  CHECK(run.result.status == sim::RunStatus::completed);
  CHECK(run.result.collisions == 0);
}

TEST_CASE("without the mission's rules the FTOs push the robot out of an open workspace",
          "[scenario][traps][workspace]") {
  // The avoider not knowing the border, the dodges not kept inside it: the first long
  // dodge toward the border 1 m away takes the footprint across it.
  const auto run = test::run_simulation(
      test::world_file("traps/bounded_pillars.yaml", {"workspace.fence=false", "fto.dodge_fit=ignore"}));
  INFO(run.result.message);
  CHECK(run.result.status == sim::RunStatus::left_workspace);
}

TEST_CASE("a robot wedged in the L's inner corner backs out the way it came and does its laps",
          "[scenario][traps][workspace]") {
  // table1 --engine kinematic --repeat 5 --world worlds/paper_obstacles.yaml, case 8, fifth
  // seed: in lap 38 the robot follows the L into its 0.5 m inner corner, where neither a
  // creep nor a turn keeps the footprint's margins. Still there for 10 s, the speed guard
  // unwinds its last commands and TangentBug goes round the other way.
  const auto run = test::run_simulation(test::world_file(
      "paper_obstacles.yaml",
      {"physics.engine=kinematic", "mission.laps=40", "metrics.compare_with_fto_free=false", "fto.t_s_range_s=[0, 7]",
       "fto.t_a_range_s=[0.3, 5]", "fto.seed_xy=[0.6738271564, 0.7450617284]"}));
  INFO(run.result.message);
  CHECK(run.result.status == sim::RunStatus::completed);
  CHECK(run.result.laps_completed == 40);
  CHECK(run.result.collisions == 0);
}
