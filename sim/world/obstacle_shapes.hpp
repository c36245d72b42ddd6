#pragma once
// Bullet collision shapes for the scenario's static obstacles: boxes, vertical prisms
// extruded from a 2D outline (convex or not), and OBJ triangle meshes.

#include <btBulletCollisionCommon.h>

#include <memory>
#include <string>
#include <vector>

#include "sim/world/world_config.hpp"

namespace protean::sim {

/// A shape and everything it points into (child shapes, mesh arrays), kept alive together.
struct ObstacleShape {
  std::unique_ptr<btCollisionShape> shape;
  std::vector<std::unique_ptr<btCollisionShape>> children;
  std::unique_ptr<btTriangleIndexVertexArray> mesh_interface;
  std::vector<btScalar> mesh_vertices;
  std::vector<int> mesh_indices;
  btTransform transform;  ///< pose of the shape frame in the world
};

/// Builds the shape of `config` (index `index` in the scenario, for error key paths).
/// Throws ScenarioError for a polygon that crosses itself or a bad mesh file.
ObstacleShape build_obstacle_shape(const ObstacleConfig& config, std::size_t index);

/// Collision margin of hull and mesh shapes (m): small, so rays see the true surface.
inline constexpr double kObstacleMarginM = 0.001;

/// Coulomb coefficient of every obstacle's surface (against a robot part: Bullet
/// multiplies the two).
inline constexpr double kObstacleFriction = 0.5;

}  // namespace protean::sim
