// TangentBug and friends on the real physics: the goal is reached, real obstacles are
// never touched, and FTOs make the robot behave as the paper's figures 1-3 describe.
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "tests/support/run_simulation.hpp"

using namespace protean;
using test::inside_box;

namespace {

sim::Scenario to_goal(const std::string& obstacles, const std::string& avoider = "tangent_bug") {
  return test::scenario_from(
      "robot: {start: {position_m: [1, 6], yaw_deg: 0}}\n"
      "fto: {enabled: false}\n"
      "controller: {avoider: " +
      avoider +
      "}\n"
      "mission: {waypoints_m: [[6, 6]], loop: false, laps: 1, stuck_timeout_s: 60}\n"
      "obstacles: " +
      obstacles + "\n");
}

/// paper_obstacles with the robot put by hand at `start` (x, y, yaw_deg), FTOs off, one
/// goal to reach within a 60 s no-progress limit.
test::FinishedRun from_by_hand_in_paper_obstacles(const std::string& position_m, const std::string& yaw_deg,
                                                  const std::string& goal_m) {
  return test::run_simulation(test::world_file(
      "paper_obstacles.yaml", {"robot.start.position_m=" + position_m, "robot.start.yaw_deg=" + yaw_deg,
                               "fto.enabled=false", "mission.waypoints_m=[" + goal_m + "]", "mission.loop=false",
                               "mission.laps=1", "mission.stuck_timeout_s=60", "output.render=false"}));
}

void require_clean_arrival(const test::FinishedRun& run) {
  INFO(run.result.message);
  REQUIRE(run.result.status == sim::RunStatus::completed);
  CHECK(run.result.collisions == 0);
}

}  // namespace

TEST_CASE("TangentBug reaches the goal around a box", "[scenario][avoider]") {
  const auto run = test::run_simulation(to_goal("[{type: box, position_m: [3.5, 6.05], size_m: [0.8, 1.2, 0.5]}]"));
  require_clean_arrival(run);
  bool went_round = false;
  for (const auto& r : run.rows)
    went_round = went_round || (r.x_m > 3.1 && r.x_m < 3.9 && std::abs(r.y_m - 6.05) > 0.6);
  CHECK(went_round);
}

TEST_CASE("TangentBug gets past a concave obstacle", "[scenario][avoider]") {
  // An L whose inside corner faces the robot.
  const auto run = test::run_simulation(to_goal(
      "[{type: prism, position_m: [3.8, 6.45], yaw_deg: 180, polygon_m: [[0, 0], [0.8, 0], [0.8, 0.3], [0.3, 0.3], "
      "[0.3, 0.8], [0, 0.8]]}]"));
  require_clean_arrival(run);
}

TEST_CASE("TangentBug finds the gap in a wall", "[scenario][avoider]") {
  // A wall across x = 3.5 from y = 3 to 9 with a 1.2 m gap at y = 6.8 to 8.0, the goal a
  // little above the robot's line so that the wall's upper end is the nearer way round.
  // (With the goal level with the robot the two ends the sensor sees tie exactly, and
  // the side was decided by the robot's sub-millimetre drift.)
  sim::Scenario scenario = to_goal(
      "[{type: box, position_m: [3.5, 4.9], size_m: [0.2, 3.8, 0.5]},"
      " {type: box, position_m: [3.5, 8.5], size_m: [0.2, 1.0, 0.5]}]");
  scenario.mission.waypoints_m = {Eigen::Vector2d(6.0, 6.3)};
  const auto run = test::run_simulation(scenario);
  require_clean_arrival(run);
  bool through_gap = false;
  for (const auto& r : run.rows)
    through_gap = through_gap || (std::abs(r.x_m - 3.5) < 0.1 && r.y_m > 6.8 && r.y_m < 8.0);
  CHECK(through_gap);
}

TEST_CASE("beside the L's arm, where Table 1 runs rocked on the spot, the robot creeps clear and goes on",
          "[scenario][avoider]") {
  // 0.2 m above the arm of paper_obstacles' L, heading east a little toward it: too close
  // to turn, both ways open. A reflex that chose its way by room every tick would rock
  // here for ever, as the L's far corner comes and goes at the corridor's edge.
  require_clean_arrival(from_by_hand_in_paper_obstacles("[6.2, 11.5]", "-3.7", "[11, 11]"));
}

TEST_CASE("put by hand in the L's inner corner, with no way in to go back along, the robot plans its way out",
          "[scenario][avoider]") {
  // 0.23 m under the arm, facing the other arm: the turn the avoider asks for swings the
  // rear into the arm, and a creep either way brings a corner within its margin, so it
  // rocked on the spot until `stuck` (it has no history to unwind). Still for 10 s, the
  // guard turns a little the other way and backs out along the arm.
  require_clean_arrival(from_by_hand_in_paper_obstacles("[6.02, 10.77]", "-13", "[5, 10]"));
}

TEST_CASE("Bug0 and Bug2 also get round a box", "[scenario][avoider]") {
  for (const std::string avoider : {"bug0", "bug2"}) {
    INFO(avoider);
    require_clean_arrival(
        test::run_simulation(to_goal("[{type: box, position_m: [3.5, 6.05], size_m: [0.8, 1.2, 0.5]}]", avoider)));
  }
}

TEST_CASE("figure 1: a short-lived FTO is cut across, a long-lived one passed whole", "[scenario][figures]") {
  const auto short_run = test::run_simulation(test::world_file("fig1.yaml"));
  require_clean_arrival(short_run);
  bool crossed = false;
  for (const auto& r : short_run.rows) {
    if (r.t_s < 20.0) REQUIRE_FALSE(inside_box(r, 2, 2, 6, 6));  // while it exists, never inside
    crossed = crossed || inside_box(r, 2.2, 2.2, 5.8, 5.8);
  }
  CHECK(crossed);

  const auto long_run = test::run_simulation(test::world_file("fig1.yaml", {"fto.scripted.0.active_s=200"}));
  require_clean_arrival(long_run);
  for (const auto& r : long_run.rows) REQUIRE_FALSE(inside_box(r, 2, 2, 6, 6));
  CHECK(long_run.result.sim_time_s > short_run.result.sim_time_s);
}

TEST_CASE("figure 2: with the goal covered the robot circles until the FTO vanishes", "[scenario][figures]") {
  const auto run = test::run_simulation(test::world_file("fig2.yaml"));
  require_clean_arrival(run);
  double swept = 0.0;
  double previous = std::nan("");
  for (const auto& r : run.rows) {
    if (r.t_s >= 60.0) break;
    REQUIRE_FALSE(inside_box(r, 2, 2, 6, 6));
    const double angle = std::atan2(r.y_m - 4.0, r.x_m - 4.0);
    if (!std::isnan(previous)) swept += std::abs(controllers::wrap_angle(angle - previous));
    previous = angle;
  }
  CHECK(swept > std::numbers::pi);      // went a good way round the square
  CHECK(run.result.sim_time_s > 60.0);  // and reached the goal only after it vanished
}

TEST_CASE("figure 3: an FTO overlapping a real obstacle is passed as one compound obstacle", "[scenario][figures]") {
  const auto run = test::run_simulation(test::world_file("fig3.yaml"));
  require_clean_arrival(run);
  for (const auto& r : run.rows) REQUIRE_FALSE(inside_box(r, 1.8, 2.6, 3.4, 4.2));
}

TEST_CASE("a 3-lap patrol with FTOs: laps done, every FTO logged, no collision, path changed", "[scenario][patrol]") {
  const auto with = test::run_simulation(test::world_file("paper_empty.yaml", {"mission.laps=3"}));
  require_clean_arrival(with);
  CHECK(with.result.laps_completed == 3);
  REQUIRE(with.ftos.size() > 30);
  double sum = 0.0;
  for (std::size_t j = 0; j < with.ftos.size(); ++j) {
    const auto& f = with.ftos[j];
    CHECK(std::stoll(f[0]) == static_cast<long long>(j + 1));
    CHECK(std::stod(f[3]) == Approx(std::stod(f[1]) + sum).margin(1e-9));  // eq. 2
    sum += std::stod(f[1]) + std::stod(f[2]);
  }
  CHECK(with.result.ftos == static_cast<std::int64_t>(with.ftos.size()));
  REQUIRE(with.laps.size() == 3);
  for (const auto& lap : with.laps) CHECK_FALSE(lap[4].empty());  // a crossing at x = 4 per lap

  const auto without =
      test::run_simulation(test::world_file("paper_empty.yaml", {"mission.laps=3", "fto.enabled=false"}));
  require_clean_arrival(without);
  CHECK(without.ftos.empty());
  // Without FTOs the robot keeps to the contour; with them it leaves it.
  auto max_offset = [](const test::FinishedRun& run) {
    double worst = 0.0;
    for (const auto& r : run.rows) {
      const double off =
          std::min({std::abs(r.x_m - 1), std::abs(r.x_m - 11), std::abs(r.y_m - 1), std::abs(r.y_m - 11)});
      worst = std::max(worst, off);
    }
    return worst;
  };
  // Without FTOs the only offsets are the corners, cut by turning while driving.
  WARN("largest offset from the contour: " << max_offset(with) << " m with FTOs, " << max_offset(without)
                                           << " m without");
  CHECK(max_offset(without) < 0.15);
  CHECK(max_offset(with) > 0.3);
  CHECK(max_offset(with) > 2.0 * max_offset(without));
  CHECK(with.result.sim_time_s > without.result.sim_time_s);
}
