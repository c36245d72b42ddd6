#include "sim/run/placement_check.hpp"

#include <array>
#include <cmath>
#include <string>

#include "controllers/core/angles.hpp"
#include "controllers/geometry/ray_cast.hpp"
#include "sim/engine/footprint_world.hpp"
#include "sim/text/number_format.hpp"
#include "sim/text/scenario_error.hpp"
#include "sim/world/obstacle_footprint.hpp"

namespace protean::sim {

namespace {

std::string point_text(const Eigen::Vector2d& p) {
  return "(" + format_number(p.x()) + ", " + format_number(p.y()) + ")";
}

std::string obstacle_text(const ObstacleConfig& obstacle, std::size_t index) {
  const std::string where = "obstacles[" + std::to_string(index) + "]";
  return obstacle.name.empty() ? where : "'" + obstacle.name + "' (" + where + ")";
}

}  // namespace

void check_placement(const Scenario& scenario, const std::string& robot_name,
                     const controllers::BodyFootprint& footprint) {
  const Eigen::Vector2d c = scenario.robot.start_position_m;
  const auto body = controllers::footprint_corners_W(
      footprint, {c.x(), c.y(), controllers::deg_to_rad(scenario.robot.start_yaw_deg)});
  const auto& obstacles = scenario.obstacles;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (FootprintWorld({obstacles[i]}).overlaps(body)) {
      throw ScenarioError(
          {"scenario", 0, 0}, "robot.start.position_m", "a start clear of every obstacle",
          "robot '" + robot_name + "' at " + point_text(c) + " overlaps obstacle " + obstacle_text(obstacles[i], i));
    }
  }
  const auto& waypoints = scenario.mission.waypoints_m;
  for (std::size_t w = 0; w < waypoints.size(); ++w) {
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      if (controllers::geometry::point_in_polygon(waypoints[w], obstacle_footprint(obstacles[i], i))) {
        throw ScenarioError({"scenario", 0, 0}, "mission.waypoints_m[" + std::to_string(w) + "]",
                            "a waypoint outside every obstacle",
                            point_text(waypoints[w]) + " inside obstacle " + obstacle_text(obstacles[i], i) +
                                ", where robot '" + robot_name + "' can never reach it");
      }
    }
  }
}

}  // namespace protean::sim
