#pragma once
// The workspace's border as real walls (`workspace.walls: true`): four static boxes just
// outside the rectangle, seen by the sensor and solid to the robot like any obstacle.

#include <vector>

#include "sim/world/world_config.hpp"

namespace protean::sim {

inline constexpr double kWorkspaceWallThicknessM = 0.2;
inline constexpr double kWorkspaceWallHeightM = 0.5;

/// The four walls of `workspace` (empty when its walls are off), as box obstacles.
std::vector<ObstacleConfig> workspace_walls(const WorkspaceConfig& workspace);

/// The scenario's obstacles followed by the workspace's walls: everything solid.
std::vector<ObstacleConfig> solid_obstacles(const WorkspaceConfig& workspace,
                                            const std::vector<ObstacleConfig>& obstacles);

}  // namespace protean::sim
