#pragma once
// An obstacle seen from above: its outline on the ground, in the world frame. Images
// draw it, and the kinematic engine's rays and collisions use it.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "sim/world/world_config.hpp"

namespace protean::sim {

/// The outline of `obstacle` (counter-clockwise for boxes and meshes; a prism keeps its
/// own vertex order). A mesh: the convex hull of its vertices. `index` names it in errors.
std::vector<Eigen::Vector2d> obstacle_footprint(const ObstacleConfig& obstacle, std::size_t index);

/// The convex hull of `points`, counter-clockwise, without collinear points.
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points);

/// The outline and the heights the obstacle fills (boxes and prisms stand on the
/// ground; a mesh spans its lowest to its highest vertex).
struct ObstacleOutline {
  std::vector<Eigen::Vector2d> polygon_m;
  double bottom_m = 0.0;
  double top_m = 0.0;
};
ObstacleOutline obstacle_outline(const ObstacleConfig& obstacle, std::size_t index);

}  // namespace protean::sim
