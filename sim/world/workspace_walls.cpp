#include "sim/world/workspace_walls.hpp"

namespace protean::sim {

std::vector<ObstacleConfig> workspace_walls(const WorkspaceConfig& workspace) {
  if (!workspace.walls) return {};
  const Eigen::Vector2d lo = workspace.min_m;
  const Eigen::Vector2d hi = workspace.max_m;
  const Eigen::Vector2d centre = 0.5 * (lo + hi);
  const double t = kWorkspaceWallThicknessM;
  const double width = hi.x() - lo.x() + 2.0 * t;  // the long walls cover the corners
  const double height = hi.y() - lo.y();
  auto wall = [&](const char* name, Eigen::Vector2d position_m, double size_x, double size_y) {
    ObstacleConfig o;
    o.type = ObstacleType::box;
    o.name = name;
    o.position_m = position_m;
    o.size_m = {size_x, size_y, kWorkspaceWallHeightM};
    return o;
  };
  return {wall("workspace wall south", {centre.x(), lo.y() - 0.5 * t}, width, t),
          wall("workspace wall north", {centre.x(), hi.y() + 0.5 * t}, width, t),
          wall("workspace wall west", {lo.x() - 0.5 * t, centre.y()}, t, height),
          wall("workspace wall east", {hi.x() + 0.5 * t, centre.y()}, t, height)};
}

std::vector<ObstacleConfig> solid_obstacles(const WorkspaceConfig& workspace,
                                            const std::vector<ObstacleConfig>& obstacles) {
  std::vector<ObstacleConfig> all = obstacles;
  for (auto& wall : workspace_walls(workspace)) all.push_back(std::move(wall));
  return all;
}

}  // namespace protean::sim
