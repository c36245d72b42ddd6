#include "sim/run/team_layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "controllers/core/angles.hpp"
#include "controllers/geometry/closed_loop.hpp"
#include "controllers/mission/workspace.hpp"
#include "sim/engine/footprint_world.hpp"
#include "sim/text/number_format.hpp"
#include "sim/text/scenario_error.hpp"

namespace protean::sim {

namespace {

/// partition: the room between two robots' bodies when both stand at their shared
/// boundary (beyond the following guard's stop gap, 0.2 m).
constexpr double kPartitionClearM = 0.3;

[[noreturn]] void refuse(const std::string& expected, const std::string& found) {
  throw ScenarioError({"scenario", 0, 0}, "team.size", expected, found);
}

/// The waypoints of a partition robot's round trip on the stretch [a, b] of `loop` (b > a,
/// both in [0, 2 L)): the loop's points inside it, its end, the points in reverse, its start.
std::vector<Eigen::Vector2d> round_trip(const controllers::geometry::ClosedLoop& loop, double a_m, double b_m) {
  const double length = loop.length_m();
  std::vector<Eigen::Vector2d> inside;
  for (int lap = 0; lap < 2; ++lap) {
    for (std::size_t i = 0; i < loop.points_m().size(); ++i) {
      const double s = loop.s_of(i) + lap * length;
      if (s > a_m && s < b_m) inside.push_back(loop.points_m()[i]);
    }
  }
  std::vector<Eigen::Vector2d> waypoints = inside;
  waypoints.push_back(loop.point_at(std::fmod(b_m, length)));
  waypoints.insert(waypoints.end(), inside.rbegin(), inside.rend());
  waypoints.push_back(loop.point_at(std::fmod(a_m, length)));
  return waypoints;
}

/// The loop's waypoints from the next one ahead of `p` on edge `edge` (or the one it
/// stands on, which it then reaches at once).
std::vector<Eigen::Vector2d> loop_ahead_of(const std::vector<Eigen::Vector2d>& waypoints, std::size_t edge,
                                           const Eigen::Vector2d& p, double reach_m) {
  std::size_t first = (edge + 1) % waypoints.size();
  if ((waypoints[edge] - p).norm() <= reach_m) first = edge;
  std::vector<Eigen::Vector2d> ahead;
  for (std::size_t i = 0; i < waypoints.size(); ++i) ahead.push_back(waypoints[(first + i) % waypoints.size()]);
  return ahead;
}

/// Robot k's long form (team.robots[k]) over what the short form made of it.
void apply_long_form(const controllers::TeamRobotConfig& own, const controllers::geometry::ClosedLoop& loop,
                     const std::vector<Eigen::Vector2d>& team_loop, Scenario& robot) {
  if (!own.urdf_file.empty()) robot.robot.urdf_file = own.urdf_file;
  if (!own.start_position_m.empty()) {
    robot.robot.start_position_m = own.start_position_m.front();
    if (own.waypoints_m.empty()) {
      const double s =
          loop.nearest_s(robot.robot.start_position_m, std::numeric_limits<double>::infinity()).value_or(0);
      robot.mission.waypoints_m =
          loop_ahead_of(team_loop, loop.edge_at(s), robot.robot.start_position_m, robot.mission.reach_tolerance_m);
    }
  }
  if (!own.waypoints_m.empty()) robot.mission.waypoints_m = own.waypoints_m;
  if (own.start_yaw_deg) {
    robot.robot.start_yaw_deg = *own.start_yaw_deg;
  } else if (!own.start_position_m.empty() || !own.waypoints_m.empty()) {
    const Eigen::Vector2d to = robot.mission.waypoints_m.front() - robot.robot.start_position_m;
    if (to.norm() > 0.0) robot.robot.start_yaw_deg = controllers::rad_to_deg(std::atan2(to.y(), to.x()));
  }
  if (!own.avoider.empty()) robot.controller.avoider = own.avoider;
  if (own.fto == "on") robot.fto.enabled = true;
  if (own.fto == "off") robot.fto.enabled = false;
  if (!own.fto_seed_xy.empty()) robot.fto.seed_xy = own.fto_seed_xy.front();
}

}  // namespace

std::vector<Scenario> team_robot_scenarios(const Scenario& scenario, const controllers::BodyFootprint& footprint) {
  const auto n = static_cast<std::size_t>(scenario.team.size);
  const bool partition = scenario.team.strategy == "partition";
  const auto& own = scenario.team.robots;
  std::vector<Scenario> robots{scenario};
  robots.front().team.size = 1;
  robots.front().team.robots.clear();
  robots.front().metrics.compare_with_fto_free = false;
  if (n <= 1 && !partition && own.empty()) return robots;
  const auto& waypoints = scenario.mission.waypoints_m;
  if (!scenario.mission.loop || waypoints.size() < 2) {
    refuse("a mission that is a closed loop of two or more waypoints, to space the team along",
           scenario.mission.loop ? "one waypoint" : "mission.loop false");
  }
  const controllers::geometry::ClosedLoop loop(waypoints);
  if (!partition && !own.empty()) apply_long_form(own.front(), loop, waypoints, robots.front());
  if (n <= 1 && !partition) return robots;
  const double spacing_m = loop.length_m() / static_cast<double>(n);
  const double body_m = footprint.front_m + footprint.back_m;
  const double gap_m = partition ? body_m + kPartitionClearM : 0.0;
  if (partition && spacing_m < 2.0 * gap_m) {
    refuse("stretches of at least twice the gap between them (" + format_number(std::round(200.0 * gap_m) / 100.0) +
               " m) for partition",
           format_number(std::round(100.0 * spacing_m) / 100.0) + " m a robot");
  }
  const FootprintWorld obstacles(scenario.obstacles);
  const controllers::Workspace workspace{scenario.workspace.min_m, scenario.workspace.max_m};
  std::vector<FootprintWorld::Mover> placed;
  const auto place_of = [&](const Scenario& s) {
    const Eigen::Vector2d c = s.robot.start_position_m;
    const auto corners =
        controllers::footprint_corners_W(footprint, {c.x(), c.y(), controllers::deg_to_rad(s.robot.start_yaw_deg)});
    return FootprintWorld::Mover{{corners.begin(), corners.end()}, -1.0, 1.0};
  };
  // A partition team places robot 0 too (at its stretch's start).
  if (partition) {
    robots.clear();
  } else {
    placed.push_back(place_of(robots.front()));
  }
  // The team is spaced from robot 0's start as the scenario writes it.
  const double s0 =
      loop.nearest_s(scenario.robot.start_position_m, std::numeric_limits<double>::infinity()).value_or(0.0);
  for (std::size_t k = partition ? 0 : 1; k < n; ++k) {
    Scenario robot = scenario;
    robot.team.size = 1;
    robot.team.robots.clear();
    if (k > 0) {
      robot.name = scenario.name + "-robot" + std::to_string(k);
      robot.seed = scenario.seed + static_cast<std::int64_t>(k);
      robot.fto.seed_xy = {std::fmod(scenario.fto.seed_xy.x() + 0.6180339887498949 * static_cast<double>(k), 1.0),
                           std::fmod(scenario.fto.seed_xy.y() + 0.4142135623730951 * static_cast<double>(k), 1.0)};
    }
    robot.metrics.compare_with_fto_free = false;
    if (k < own.size() && !own[k].start_position_m.empty()) {
      // The long form's place: where it says, clear of the robots before it.
      apply_long_form(own[k], loop, waypoints, robot);
      const auto body = place_of(robot);
      if (FootprintWorld::overlaps_any(placed, body.polygon_m)) {
        throw ScenarioError({"scenario", 0, 0}, "team.robots[" + std::to_string(k) + "].start_position_m",
                            "a start clear of the robots before it",
                            "robot " + std::to_string(k) + "'s body at " +
                                format_number(robot.robot.start_position_m.x()) + ", " +
                                format_number(robot.robot.start_position_m.y()) + " overlaps another robot's");
      }
      placed.push_back(body);
      robots.push_back(std::move(robot));
      continue;
    }
    const double stretch_start_m = s0 + static_cast<double>(k) * spacing_m + 0.5 * gap_m;
    const double stretch_end_m = s0 + static_cast<double>(k + 1) * spacing_m - 0.5 * gap_m;
    bool clear = false;
    for (double shift_m = 0.0; shift_m <= 0.5 * (spacing_m - gap_m) && !clear; shift_m += 0.05) {
      const double s = std::fmod(stretch_start_m + shift_m, loop.length_m());
      const std::size_t edge = loop.edge_at(s);
      const Eigen::Vector2d p = loop.point_at(s), dir = loop.direction(edge);
      robot.robot.start_position_m = p;
      robot.robot.start_yaw_deg = controllers::rad_to_deg(std::atan2(dir.y(), dir.x()));
      const auto body = place_of(robot);
      const controllers::Pose2 pose{p.x(), p.y(), std::atan2(dir.y(), dir.x())};
      clear = !obstacles.overlaps(body.polygon_m) && !FootprintWorld::overlaps_any(placed, body.polygon_m) &&
              controllers::footprint_inside_distance_m(workspace, footprint, pose) >= 0.0;
      if (!clear) continue;
      if (partition) {
        // From where it stands to the stretch's end, the stretch's start taken into [0, L).
        const double start_m = std::fmod(stretch_start_m, loop.length_m());
        robot.mission.waypoints_m = round_trip(loop, start_m + shift_m, start_m + stretch_end_m - stretch_start_m);
        continue;
      }
      // Its waypoints from the next one ahead: the end of the edge it stands on (or the
      // one it stands on, which it then reaches at once).
      robot.mission.waypoints_m = loop_ahead_of(waypoints, edge, p, scenario.mission.reach_tolerance_m);
    }
    if (clear && k < own.size()) apply_long_form(own[k], loop, waypoints, robot);
    if (!clear) {
      refuse("a clear place for every robot along the loop",
             "no place for robot " + std::to_string(k) + " within " +
                 format_number(std::round(50.0 * spacing_m) / 100.0) + " m after " +
                 format_number(std::round(100.0 * (s0 + static_cast<double>(k) * spacing_m)) / 100.0) +
                 " m along the loop: an obstacle, another robot or the border is in the way");
    }
    placed.push_back(place_of(robot));
    robots.push_back(std::move(robot));
  }
  return robots;
}

}  // namespace protean::sim
