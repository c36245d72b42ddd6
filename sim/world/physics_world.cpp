#include "sim/world/physics_world.hpp"

#include "sim/world/collision_groups.hpp"

namespace protean::sim {

PhysicsWorld::PhysicsWorld(const PhysicsConfig& physics, const GroundConfig& ground,
                           const std::vector<ObstacleConfig>& obstacles)
    : dt_s_(1.0 / static_cast<double>(physics.physics_hz)),
      collision_config_(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher_(std::make_unique<btCollisionDispatcher>(collision_config_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<ContactFrictionSolver>(FrictionMap(ground))),
      world_(std::make_unique<btMultiBodyDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                        collision_config_.get())),
      scenery_in_object_list_(physics.scenery_in_object_list) {
  world_->setGravity(btVector3(0, 0, -physics.gravity_mps2));
  btContactSolverInfo& info = world_->getSolverInfo();
  info.m_numIterations = static_cast<int>(physics.solver_iterations);
  // Two friction directions per contact: without them a contact resists sliding along
  // one direction only, and a turning robot would skate.
  info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;

  ground_shape_ = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0);
  ground_ = std::make_unique<btCollisionObject>();
  ground_->setCollisionShape(ground_shape_.get());
  ground_->setFriction(1.0);  // the solver sets each ground contact's friction itself
  ground_->setRollingFriction(ground.rolling_friction);
  ground_->setRestitution(0.0);
  add_scenery(*ground_, kGroupGround, kMaskGround);
  solver_->set_ground(ground_.get());

  obstacle_shapes_.reserve(obstacles.size());
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    obstacle_shapes_.push_back(build_obstacle_shape(obstacles[i], i));
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(obstacle_shapes_.back().shape.get());
    object->setWorldTransform(obstacle_shapes_.back().transform);
    make_obstacle(*object);
    add_scenery(*object, kGroupObstacle, kMaskObstacle);
    obstacle_objects_.push_back(std::move(object));
  }
  if (scenery_in_object_list_) world_->updateAabbs();
}

PhysicsWorld::~PhysicsWorld() {
  for (auto& object : obstacle_objects_) remove_scenery(*object);
  remove_scenery(*ground_);
}

void PhysicsWorld::add_scenery(btCollisionObject& object, int group, int mask) {
  if (scenery_in_object_list_) {
    world_->addCollisionObject(&object, group, mask);
    return;
  }
  add_proxy(object, group, mask);
}

void PhysicsWorld::padded_aabb(const btCollisionObject& object, btVector3& min_W, btVector3& max_W) {
  object.getCollisionShape()->getAabb(object.getWorldTransform(), min_W, max_W);
  const btVector3 threshold(gContactBreakingThreshold, gContactBreakingThreshold, gContactBreakingThreshold);
  min_W -= threshold;
  max_W += threshold;
}

void PhysicsWorld::add_proxy(btCollisionObject& object, int group, int mask) {
  // What addCollisionObject and the first updateAabbs give a static object: its shape's
  // bounds grown by the contact breaking threshold, a proxy in the broadphase (created in
  // the same order, so with the same ids), and the island tag of static objects.
  btVector3 min_W, max_W;
  padded_aabb(object, min_W, max_W);
  object.setBroadphaseHandle(broadphase_->createProxy(min_W, max_W, object.getCollisionShape()->getShapeType(), &object,
                                                      group, mask, dispatcher_.get()));
  object.setIslandTag(-1);
  object.setCompanionId(-2);
}

void PhysicsWorld::make_obstacle(btCollisionObject& object) {
  object.setFriction(kObstacleFriction);
  object.setRestitution(0.0);
  solver_->add_obstacle(&object);
}

void PhysicsWorld::add_moving_obstacle(btCollisionObject& object, const btTransform& X_W_object) {
  object.setWorldTransform(X_W_object);
  make_obstacle(object);
  add_proxy(object, kGroupObstacle, kMaskObstacle);
}

void PhysicsWorld::move_obstacle(btCollisionObject& object, const btTransform& X_W_object) {
  object.setWorldTransform(X_W_object);
  btVector3 min_W, max_W;
  padded_aabb(object, min_W, max_W);
  broadphase_->setAabb(object.getBroadphaseHandle(), min_W, max_W, dispatcher_.get());
}

void PhysicsWorld::remove_moving_obstacle(btCollisionObject& object) { remove_proxy(object); }

void PhysicsWorld::remove_scenery(btCollisionObject& object) {
  if (scenery_in_object_list_) {
    world_->removeCollisionObject(&object);
    return;
  }
  remove_proxy(object);
}

void PhysicsWorld::remove_proxy(btCollisionObject& object) {
  btBroadphaseProxy* proxy = object.getBroadphaseHandle();
  if (proxy == nullptr) return;
  broadphase_->getOverlappingPairCache()->cleanProxyFromPairs(proxy, dispatcher_.get());
  broadphase_->destroyProxy(proxy, dispatcher_.get());
  object.setBroadphaseHandle(nullptr);
}

void PhysicsWorld::step() {
  solver_->begin_step();
  solver_->apply_caster_friction(*dispatcher_, dt_s_);
  world_->stepSimulation(dt_s_, 0, dt_s_);
  ++steps_;
}

}  // namespace protean::sim
