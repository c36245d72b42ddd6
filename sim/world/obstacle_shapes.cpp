#include "sim/world/obstacle_shapes.hpp"

#include <cmath>
#include <numbers>

#include "controllers/core/angles.hpp"
#include "controllers/geometry/polygon.hpp"
#include "sim/text/scenario_error.hpp"
#include "sim/world/mesh_loader.hpp"

namespace protean::sim {

namespace {

std::unique_ptr<btConvexHullShape> extruded_hull(const std::vector<Eigen::Vector2d>& outline, double height_m) {
  auto hull = std::make_unique<btConvexHullShape>();
  for (const auto& p : outline) {
    hull->addPoint(btVector3(p.x(), p.y(), 0.0), false);
    hull->addPoint(btVector3(p.x(), p.y(), height_m), false);
  }
  hull->recalcLocalAabb();
  hull->setMargin(kObstacleMarginM);
  return hull;
}

btTransform pose_transform(const ObstacleConfig& config, double z_m) {
  btTransform transform;
  transform.setIdentity();
  transform.setOrigin(btVector3(config.position_m.x(), config.position_m.y(), z_m));
  btQuaternion rotation;
  rotation.setRotation(btVector3(0, 0, 1), controllers::deg_to_rad(config.yaw_deg));
  transform.setRotation(rotation);
  return transform;
}

}  // namespace

ObstacleShape build_obstacle_shape(const ObstacleConfig& config, std::size_t index) {
  const std::string key = "obstacles[" + std::to_string(index) + "]";
  ObstacleShape result;
  switch (config.type) {
    case ObstacleType::box: {
      const Eigen::Vector3d half = 0.5 * config.size_m;
      result.shape = std::make_unique<btBoxShape>(btVector3(half.x(), half.y(), half.z()));
      result.transform = pose_transform(config, half.z());
      break;
    }
    case ObstacleType::prism: {
      namespace geometry = controllers::geometry;
      if (!geometry::is_simple(config.polygon_m)) {
        throw sim::ScenarioError({"scenario", 0, 0}, key + ".polygon_m",
                                 "a simple polygon (no repeated vertex, no crossing edges)",
                                 std::to_string(config.polygon_m.size()) + " vertices that are not");
      }
      if (geometry::is_convex(config.polygon_m)) {
        result.shape = extruded_hull(config.polygon_m, config.height_m);
      } else {
        auto compound = std::make_unique<btCompoundShape>();
        btTransform identity;
        identity.setIdentity();
        for (const auto& tri : geometry::triangulate(config.polygon_m)) {
          auto piece = extruded_hull({config.polygon_m[tri[0]], config.polygon_m[tri[1]], config.polygon_m[tri[2]]},
                                     config.height_m);
          compound->addChildShape(identity, piece.get());
          result.children.push_back(std::move(piece));
        }
        result.shape = std::move(compound);
      }
      result.transform = pose_transform(config, 0.0);
      break;
    }
    case ObstacleType::mesh: {
      const TriangleMesh mesh = load_obj_mesh(config.mesh_file, config.mesh_scale, key + ".file");
      result.mesh_vertices.reserve(mesh.vertices_m.size() * 3);
      for (const auto& v : mesh.vertices_m) {
        result.mesh_vertices.insert(result.mesh_vertices.end(), {v.x(), v.y(), v.z()});
      }
      for (const auto& t : mesh.triangles) result.mesh_indices.insert(result.mesh_indices.end(), {t[0], t[1], t[2]});
      result.mesh_interface = std::make_unique<btTriangleIndexVertexArray>(
          static_cast<int>(mesh.triangles.size()), result.mesh_indices.data(), 3 * static_cast<int>(sizeof(int)),
          static_cast<int>(mesh.vertices_m.size()), result.mesh_vertices.data(),
          3 * static_cast<int>(sizeof(btScalar)));
      auto shape = std::make_unique<btBvhTriangleMeshShape>(result.mesh_interface.get(), true, true);
      shape->setMargin(kObstacleMarginM);
      result.shape = std::move(shape);
      result.transform = pose_transform(config, 0.0);
      break;
    }
  }
  return result;
}

}  // namespace protean::sim
