#pragma once
// What a scenario may not ask of the robot before it moves: a start whose body overlaps
// an obstacle, or a waypoint inside one. Both would end a run late (`stuck` or
// `unreachable` a minute or two in); `check` and `run` refuse them at once, naming the
// robot, the waypoint and the obstacle. Obstacles as the kinematic engine sees them:
// their outlines on the ground (a mesh's convex hull).

#include "controllers/core/body_footprint.hpp"
#include "sim/scenario/scenario.hpp"

namespace protean::sim {

/// Throws ScenarioError for the first start overlap or waypoint inside an obstacle of
/// `scenario.obstacles`; `robot_name` and `footprint` are the robot's as built.
void check_placement(const Scenario& scenario, const std::string& robot_name,
                     const controllers::BodyFootprint& footprint);

}  // namespace protean::sim
