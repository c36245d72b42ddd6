#include "sim/robot/collision_shape.hpp"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include "sim/world/bullet_convert.hpp"

namespace protean::sim {

std::unique_ptr<btCollisionShape> make_collision_shape(const ShapeDescription& shape) {
  switch (shape.kind) {
    case ShapeDescription::Kind::box:
      return std::make_unique<btBoxShape>(to_bt(Eigen::Vector3d(0.5 * shape.box_size_m)));
    case ShapeDescription::Kind::cylinder:
      return std::make_unique<btCylinderShapeZ>(btVector3(shape.radius_m, shape.radius_m, 0.5 * shape.length_m));
    case ShapeDescription::Kind::sphere:
      return std::make_unique<btSphereShape>(shape.radius_m);
    case ShapeDescription::Kind::mesh: {
      // A moving body collides as the mesh's convex hull (Bullet has no concave moving shapes).
      auto hull = std::make_unique<btConvexHullShape>();
      for (const auto& v : shape.vertices_m) hull->addPoint(to_bt(v), false);
      hull->recalcLocalAabb();
      hull->setMargin(0.001);
      return hull;
    }
  }
  return nullptr;
}

}  // namespace protean::sim
