#pragma once
// The Bullet collision shape of one shape of a robot link (box, cylinder along z,
// sphere; a mesh collides as its convex hull, Bullet having no concave moving shapes).

#include <BulletCollision/CollisionShapes/btCollisionShape.h>

#include <memory>

#include "sim/robot/robot_description.hpp"

namespace protean::sim {

std::unique_ptr<btCollisionShape> make_collision_shape(const ShapeDescription& shape);

}  // namespace protean::sim
