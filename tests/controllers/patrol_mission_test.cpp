#include "controllers/mission/patrol_mission.hpp"

#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

using namespace protean::controllers;

TEST_CASE("a looped patrol counts a lap on each return to the first waypoint", "[controllers][mission]") {
  MissionConfig config;
  config.waypoints_m = {{0, 0}, {1, 0}, {1, 1}};
  config.laps = 2;
  config.reach_tolerance_m = 0.1;
  PatrolMission mission(config, {0, 0});
  CHECK(mission.goal_index() == 1);  // started on the first waypoint: lap 1 is under way
  double t = 0.0;
  for (int lap = 0; lap < 2; ++lap) {
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 0)}) {
      t += 10.0;
      CHECK_FALSE(mission.update({0.5, 0.5}, t - 5.0));
      CHECK(mission.update(p, t));
    }
  }
  CHECK(mission.finished());
  REQUIRE(mission.laps().size() == 2);
  CHECK(mission.laps()[0].start_s == 0.0);
  CHECK(mission.laps()[0].end_s == 30.0);
  CHECK(mission.laps()[1].start_s == 30.0);
}

TEST_CASE("progress toward the waypoint is tracked for stuck detection", "[controllers][mission]") {
  MissionConfig config;
  config.waypoints_m = {{0, 0}, {10, 0}};
  PatrolMission mission(config, {0, 0});
  mission.update({1, 0}, 5.0);
  CHECK(mission.time_without_progress_s(5.0) == 0.0);
  mission.update({1.01, 0}, 20.0);  // less than progress_step_m closer
  CHECK(mission.time_without_progress_s(20.0) == 15.0);
}

TEST_CASE("a way round away from the goal covers new ground and is not stalled, circling is",
          "[controllers][mission]") {
  MissionConfig config;
  config.waypoints_m = {{0, 0}, {0, -1}};
  PatrolMission mission(config, {0, 0});  // goal: (0, -1)
  // Away from the goal along a straight line at 0.25 m/s for 200 s: no progress, but a
  // new 0.5 m cell every 2 s.
  double t = 0.0;
  for (int i = 1; i <= 2000; ++i) {
    t = 0.1 * i;
    mission.update({0.025 * i, 0.25}, t);
  }
  CHECK(mission.time_without_progress_s(t) == Approx(200.0));
  CHECK(mission.time_stalled_s(t) < 2.0 + 1e-9);
  // Then round a circle of radius 0.4 m about (50, 0.65), again and again: the cells of
  // the first round are all it ever covers.
  const double t0 = t;
  double last_new_s = t0;
  for (int i = 1; i <= 3000; ++i) {
    t = t0 + 0.1 * i;
    const double a = 0.25 * 0.1 * i / 0.4;  // at 0.25 m/s
    const double before = mission.time_stalled_s(t);
    mission.update({50.0 - 0.4 * std::cos(a) + 0.4, 0.65 - 0.4 * std::sin(a)}, t);
    if (mission.time_stalled_s(t) < before) last_new_s = t;
  }
  CHECK(last_new_s < t0 + 2.0 * 3.14159 * 0.4 / 0.25 + 0.2);  // within the first round
  CHECK(mission.time_stalled_s(t) == Approx(t - last_new_s));
  CHECK(mission.time_stalled_s(t) > 290.0);
  // A new goal starts with no ground covered.
  mission.update({0, -1}, t + 1.0);
  CHECK(mission.time_stalled_s(t + 1.0) == 0.0);
}

TEST_CASE("a way round turned back retraces its ground the other way and is not stalled, shuttling is",
          "[controllers][mission]") {
  MissionConfig config;
  config.waypoints_m = {{0, 0}, {0, -1}};
  PatrolMission mission(config, {0, 0});  // goal: (0, -1)
  // East along y = 0.25 for 20 m at 0.25 m/s (80 s), no nearer the goal: new ground.
  double t = 0.0;
  const auto drive_to = [&](double x_from, double x_to, double& worst_stall_s) {
    const int steps = static_cast<int>(std::lround(std::abs(x_to - x_from) / 0.025));
    for (int i = 1; i <= steps; ++i) {
      t += 0.1;
      mission.update({x_from + (x_to - x_from) * i / steps, 0.25}, t);
      worst_stall_s = std::max(worst_stall_s, mission.time_stalled_s(t));
    }
  };
  double out_s = 0.0, back_s = 0.0, shuttle_s = 0.0;
  drive_to(0.0, 20.0, out_s);
  // Turned back (at a border, say) and west along the same line, 60 s: every cell is
  // covered already, but not westward. Counted by cells alone, stalled for the 60 s.
  drive_to(20.0, 5.0, back_s);
  CHECK(out_s < 2.0 + 1e-9);
  CHECK(back_s < 2.0 + 1e-9);
  // Then to and fro over the same 2 m, 40 times (640 s): after the first trip each way
  // nothing is new.
  for (int k = 0; k < 40; ++k) {
    drive_to(5.0, 3.0, shuttle_s);
    drive_to(3.0, 5.0, shuttle_s);
  }
  CHECK(mission.time_stalled_s(t) > 600.0);
}

TEST_CASE("an open route ends after one pass", "[controllers][mission]") {
  MissionConfig config;
  config.waypoints_m = {{0, 0}, {1, 0}};
  config.loop = false;
  PatrolMission mission(config, {5, 5});
  CHECK(mission.goal_index() == 0);
  CHECK(mission.update({0, 0}, 1.0));
  CHECK(mission.update({1, 0}, 2.0));
  CHECK(mission.finished());
  REQUIRE(mission.laps_completed() == 1);
  // The pass runs from the first waypoint to the last.
  CHECK(mission.laps()[0].start_s == 1.0);
  CHECK(mission.laps()[0].end_s == 2.0);
}

TEST_CASE("a single-waypoint route is one lap from the start to the arrival", "[controllers][mission]") {
  MissionConfig config;
  config.waypoints_m = {{4, 4}};
  config.loop = false;
  PatrolMission mission(config, {0, 4});
  CHECK_FALSE(mission.update({2, 4}, 30.0));
  CHECK(mission.update({4, 4}, 70.15));
  CHECK(mission.finished());
  REQUIRE(mission.laps_completed() == 1);
  CHECK(mission.laps()[0].start_s == 0.0);
  CHECK(mission.laps()[0].end_s == 70.15);
}

TEST_CASE("a turn-back heads for the waypoint behind and follows the loop backwards, laps close as before",
          "[controllers][mission][team]") {
  // The square 0 (0,0), 1 (4,0), 2 (4,4), 3 (0,4); the robot starts on waypoint 0.
  MissionConfig config;
  config.waypoints_m = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  config.laps = 2;
  config.reach_tolerance_m = 0.1;
  PatrolMission mission(config, {0, 0});
  REQUIRE(mission.goal_index() == 1);
  // Halfway to waypoint 1 the team turns back: the goal is waypoint 0 again, then 3, 2, 1.
  CHECK(mission.turn_back({2, 0}, 8.0));
  CHECK(mission.direction() == -1);
  CHECK(mission.goal_index() == 0);
  // A turn-back is no progress: the clocks run on from the last (the start, t = 0), and
  // a hold excused moves them on.
  CHECK(mission.time_without_progress_s(8.0) == 8.0);
  CHECK(mission.time_stalled_s(8.0) == 8.0);
  mission.excuse_stall(3.0);
  CHECK(mission.time_stalled_s(8.0) == 5.0);
  CHECK(mission.update({0, 0}, 16.0));
  CHECK(mission.goal_index() == 3);
  CHECK(mission.laps_completed() == 0);  // back on waypoint 0 with 1..3 not visited: the lap goes on
  CHECK(mission.update({0, 4}, 32.0));
  CHECK(mission.goal_index() == 2);
  CHECK(mission.update({4, 4}, 48.0));
  CHECK(mission.goal_index() == 1);
  CHECK(mission.update({4, 0}, 64.0));
  CHECK(mission.goal_index() == 0);
  // Waypoint 0 with every other visited since the lap began at t = 0: lap 1 closes.
  CHECK(mission.update({0, 0}, 80.0));
  REQUIRE(mission.laps_completed() == 1);
  CHECK(mission.laps()[0].start_s == 0.0);
  CHECK(mission.laps()[0].end_s == 80.0);
  CHECK(mission.goal_index() == 3);
  // Turned again: forwards, toward waypoint 0 (the one behind on the way to 3).
  CHECK(mission.turn_back({0, 1}, 84.0));
  CHECK(mission.direction() == 1);
  CHECK(mission.goal_index() == 0);
}

TEST_CASE("no turn-back on an open route or once the mission is done", "[controllers][mission][team]") {
  MissionConfig open;
  open.waypoints_m = {{0, 0}, {4, 0}, {4, 4}};
  open.loop = false;
  PatrolMission route(open, {0, 0});
  CHECK_FALSE(route.turn_back({1, 0}, 1.0));
  CHECK(route.goal_index() == 1);
  MissionConfig loop;
  loop.waypoints_m = {{0, 0}, {4, 0}};
  loop.laps = 1;
  loop.reach_tolerance_m = 0.1;
  PatrolMission done(loop, {0, 0});
  CHECK(done.update({4, 0}, 10.0));
  CHECK(done.update({0, 0}, 20.0));
  REQUIRE(done.finished());
  CHECK_FALSE(done.turn_back({0, 0}, 21.0));
}
