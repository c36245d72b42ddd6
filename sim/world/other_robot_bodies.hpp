#pragma once
// A team's other robots in one robot's Bullet world. Each robot of a team runs in a world
// of its own (its scenery, its multibody, its sensor); the others stand in it as boxes
// over their plan-view footprints, kHeightM tall from the ground, moved to where
// they are once a tick. The boxes are real obstacles of that world
// (PhysicsWorld::add_moving_obstacle): rays see them (at any sensor height of the shipped
// robots) and a touch of this robot's bodies counts as a collision. Each step takes them as
// they stand: a contact pushes this robot back, never the box, so a collision between two
// robots is seen by both but its momentum is not exchanged (a team's target is no
// collision at all).

#include <btBulletCollisionCommon.h>

#include <array>
#include <memory>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "sim/world/physics_world.hpp"

namespace protean::sim {

class OtherRobotBodies {
 public:
  /// The boxes' height above the ground (m): above every shipped robot and its sensor.
  static constexpr double kHeightM = 1.0;

  explicit OtherRobotBodies(PhysicsWorld& world) : world_(world) {}
  ~OtherRobotBodies();
  OtherRobotBodies(const OtherRobotBodies&) = delete;
  OtherRobotBodies& operator=(const OtherRobotBodies&) = delete;

  /// The other robots now: each a footprint's four corners in the world, counter-clockwise
  /// from the front right (controllers::footprint_corners_W). Replaces the last ones set;
  /// boxes are added or taken out of the world as the count changes.
  void set(std::span<const std::array<Eigen::Vector2d, 4>> corners_W);
  std::size_t size() const { return bodies_.size(); }
  /// Box `i`'s collision object (for tests).
  const btCollisionObject& object(std::size_t i) const { return *bodies_[i].object; }

 private:
  struct Body {
    std::unique_ptr<btBoxShape> shape;
    std::unique_ptr<btCollisionObject> object;
    double half_length_m = 0.0;
    double half_width_m = 0.0;
  };
  void remove(Body& body);
  PhysicsWorld& world_;
  std::vector<Body> bodies_;
};

}  // namespace protean::sim
