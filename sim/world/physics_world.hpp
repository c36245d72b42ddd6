#pragma once
// The Bullet world (double precision): gravity, the ground plane, the static obstacles,
// and the fixed step. Bodies are added by their owners (the robot).
//
// The scenery (ground and obstacles) never moves, so it lives in Bullet's broadphase
// only: each object gets its bounding box once, when it is added, and is found by the
// broadphase tree (contacts, rays) but is not in the world's object list, which Bullet
// walks several times a step (bounds, islands, kinematic state). A step then costs the
// same with 10 or 10,000 obstacles off the robot's way. Contacts and rays are exactly
// those of a world holding the scenery in its list (a test compares the two).

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletCollisionCommon.h>

#include <memory>
#include <vector>

#include "sim/world/contact_friction_solver.hpp"
#include "sim/world/obstacle_shapes.hpp"
#include "sim/world/world_config.hpp"

static_assert(sizeof(btScalar) == sizeof(double), "protean needs Bullet built with BT_USE_DOUBLE_PRECISION");

namespace protean::sim {

class PhysicsWorld {
 public:
  PhysicsWorld(const PhysicsConfig& physics, const GroundConfig& ground, const std::vector<ObstacleConfig>& obstacles);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// Advances one fixed step of 1 / physics_hz.
  void step();
  double dt_s() const { return dt_s_; }
  std::int64_t steps() const { return steps_; }
  double time_s() const { return static_cast<double>(steps_) * dt_s_; }

  btMultiBodyDynamicsWorld& bullet() { return *world_; }
  const btMultiBodyDynamicsWorld& bullet() const { return *world_; }
  ContactFrictionSolver& contacts() { return *solver_; }
  const ContactFrictionSolver& contacts() const { return *solver_; }
  const btCollisionObject* ground() const { return ground_.get(); }
  /// Rays and box queries over the scenery go through this (it holds every object).
  const btBroadphaseInterface& broadphase() const { return *broadphase_; }
  /// Static obstacles in scenario order (for drawing and tests).
  const std::vector<std::unique_ptr<btCollisionObject>>& obstacles() const { return obstacle_objects_; }

  /// An obstacle that its owner moves (a team's other robot): like the scenery, in the
  /// broadphase only, a real obstacle to rays and bodies, and static to each step. Added at
  /// `X_W_object`; the owner keeps it alive and removes it before the world goes.
  void add_moving_obstacle(btCollisionObject& object, const btTransform& X_W_object);
  /// Moves it (its broadphase box follows); the next step's contacts and rays see it there.
  void move_obstacle(btCollisionObject& object, const btTransform& X_W_object);
  void remove_moving_obstacle(btCollisionObject& object);

 private:
  double dt_s_;
  std::int64_t steps_ = 0;
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<ContactFrictionSolver> solver_;
  std::unique_ptr<btMultiBodyDynamicsWorld> world_;
  bool scenery_in_object_list_;
  std::unique_ptr<btStaticPlaneShape> ground_shape_;
  std::unique_ptr<btCollisionObject> ground_;
  std::vector<ObstacleShape> obstacle_shapes_;
  std::vector<std::unique_ptr<btCollisionObject>> obstacle_objects_;

  /// A real obstacle's surface (friction, no bounce), marked as one for the solver.
  void make_obstacle(btCollisionObject& object);
  void add_scenery(btCollisionObject& object, int group, int mask);
  /// The broadphase proxy for `object` where it stands now (see add_scenery).
  void add_proxy(btCollisionObject& object, int group, int mask);
  void remove_proxy(btCollisionObject& object);
  /// Its shape's bounds grown by the contact breaking threshold, as the world's own update gives.
  static void padded_aabb(const btCollisionObject& object, btVector3& min_W, btVector3& max_W);
  void remove_scenery(btCollisionObject& object);
};

}  // namespace protean::sim
