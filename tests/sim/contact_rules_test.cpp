// The contact solver's rules belong to the child shapes of a robot collider's compound:
// a link fixed to the chassis (a caster) is part of the chassis's collider, yet keeps
// its own friction against obstacles and has its ground contact seen under its own link.
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <map>

#include <catch2/catch.hpp>

#include "sim/world/collision_groups.hpp"
#include "sim/world/obstacle_shapes.hpp"
#include "sim/world/physics_world.hpp"

using namespace protean;
using Catch::Matchers::WithinRel;

namespace {

/// A free rigid body (a multibody without links) carrying two balls 0.4 m apart along x,
/// their lowest points `sink_m` below `floor_z_m`: child 0 is link 0 with its collider's
/// friction, child 1 is link 1 with a friction of its own.
struct TwoBallBody {
  static constexpr double kBallRadiusM = 0.05;
  static constexpr double kColliderFriction = 0.5;
  static constexpr double kOwnFriction = 0.02;

  TwoBallBody(sim::PhysicsWorld& world, const btVector3& at_xy, double floor_z_m, double sink_m)
      : world_(world),
        body_(0, 1.0, btVector3(0.01, 0.01, 0.01), false, false),
        ball_(kBallRadiusM),
        collider_(&body_, -1) {
    body_.setBaseWorldTransform(
        btTransform(btQuaternion::getIdentity(), btVector3(at_xy.x(), at_xy.y(), floor_z_m + kBallRadiusM - sink_m)));
    compound_.addChildShape(btTransform(btQuaternion::getIdentity(), btVector3(-0.2, 0, 0)), &ball_);
    compound_.addChildShape(btTransform(btQuaternion::getIdentity(), btVector3(0.2, 0, 0)), &ball_);
    collider_.setCollisionShape(&compound_);
    collider_.setFriction(kColliderFriction);
    collider_.setWorldTransform(body_.getBaseWorldTransform());
    body_.setBaseCollider(&collider_);
    body_.finalizeMultiDof();
    world_.bullet().addCollisionObject(&collider_, sim::kGroupRobot, sim::kMaskRobot);
    world_.bullet().addMultiBody(&body_);
    sim::RobotPart plain;
    plain.link = 0;
    sim::RobotPart own;
    own.link = 1;
    own.own_friction = kOwnFriction;
    world_.contacts().add_robot_collider(&collider_, {plain, own});
  }
  ~TwoBallBody() {
    world_.bullet().removeMultiBody(&body_);
    world_.contacts().forget_robot_collider(&collider_);
    world_.bullet().removeCollisionObject(&collider_);
  }

  /// Each contact point's combined friction with `other`, by the child shape it belongs to.
  std::map<int, double> friction_by_child(const btCollisionObject* other) const {
    std::map<int, double> found;
    btDispatcher& dispatcher = *world_.bullet().getDispatcher();
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
      const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      const bool body_is_a = manifold->getBody0() == &collider_;
      if ((body_is_a ? manifold->getBody1() : manifold->getBody0()) != other) continue;
      for (int i = 0; i < manifold->getNumContacts(); ++i) {
        const btManifoldPoint& point = manifold->getContactPoint(i);
        found[body_is_a ? point.m_index0 : point.m_index1] = point.m_combinedFriction;
      }
    }
    return found;
  }

  const btCollisionObject* collider() const { return &collider_; }

 private:
  sim::PhysicsWorld& world_;
  btMultiBody body_;
  btSphereShape ball_;
  btCompoundShape compound_;
  btMultiBodyLinkCollider collider_;
};

}  // namespace

TEST_CASE("a shape on the chassis's collider keeps its own friction against an obstacle", "[sim][contacts]") {
  sim::ObstacleConfig table;
  table.position_m = {0.0, 0.0};
  table.size_m = {2.0, 2.0, 0.5};
  sim::PhysicsWorld world(sim::PhysicsConfig{}, sim::GroundConfig{}, {table});
  // Both balls 1 mm into the table's top.
  TwoBallBody body(world, btVector3(0, 0, 0), table.size_m.z(), 0.001);
  world.step();
  const auto friction = body.friction_by_child(world.obstacles().front().get());
  REQUIRE(friction.count(0) == 1);
  REQUIRE(friction.count(1) == 1);
  // Bullet's product rule, with the collider's coefficient for child 0 and the shape's
  // own for child 1.
  CHECK_THAT(friction.at(0), WithinRel(TwoBallBody::kColliderFriction * sim::kObstacleFriction, 1e-12));
  CHECK_THAT(friction.at(1), WithinRel(TwoBallBody::kOwnFriction * sim::kObstacleFriction, 1e-12));
  CHECK_FALSE(world.contacts().contact_of(body.collider(), 0).touches_ground);
  CHECK(world.contacts().robot_touches_obstacle());
}

TEST_CASE("each child shape's ground contact is seen under its own link", "[sim][contacts]") {
  sim::GroundConfig ground;
  ground.friction = 0.8;
  sim::PhysicsWorld world(sim::PhysicsConfig{}, ground, {});
  TwoBallBody body(world, btVector3(3, 3, 0), 0.0, 0.002);
  world.step();
  for (const int link : {0, 1}) {
    INFO("link " << link);
    const sim::ColliderContact& seen = world.contacts().contact_of(body.collider(), link);
    CHECK(seen.touches_ground);
    // Each ball's own point: 0.2 m either side of the body's centre.
    CHECK_THAT(seen.point_W.x(), WithinRel(link == 0 ? 2.8 : 3.2, 1e-3));
  }
  CHECK_FALSE(world.contacts().contact_of(body.collider(), 2).touches_ground);  // no such link
  // On the ground each shape gets the ground's coefficient times its ground coefficient (1 here).
  const auto friction = body.friction_by_child(world.ground());
  REQUIRE(friction.size() == 2);
  CHECK_THAT(friction.at(0), WithinRel(0.8, 1e-12));
  CHECK_THAT(friction.at(1), WithinRel(0.8, 1e-12));
}
