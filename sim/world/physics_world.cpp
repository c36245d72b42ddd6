#include "sim/world/physics_world.hpp"

#include "sim/world/collision_groups.hpp"

namespace protean::sim {

namespace {
constexpr double kObstacleFriction = 0.5;
}

PhysicsWorld::PhysicsWorld(const PhysicsConfig& physics, const GroundConfig& ground,
                           const std::vector<ObstacleConfig>& obstacles)
    : dt_s_(1.0 / static_cast<double>(physics.physics_hz)),
      collision_config_(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher_(std::make_unique<btCollisionDispatcher>(collision_config_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<ContactFrictionSolver>(FrictionMap(ground))),
      world_(std::make_unique<btMultiBodyDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                         collision_config_.get())) {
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
  world_->addCollisionObject(ground_.get(), kGroupGround, kMaskGround);
  solver_->set_ground(ground_.get());

  obstacle_shapes_.reserve(obstacles.size());
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    obstacle_shapes_.push_back(build_obstacle_shape(obstacles[i], i));
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(obstacle_shapes_.back().shape.get());
    object->setWorldTransform(obstacle_shapes_.back().transform);
    object->setFriction(kObstacleFriction);
    object->setRestitution(0.0);
    world_->addCollisionObject(object.get(), kGroupObstacle, kMaskObstacle);
    solver_->add_obstacle(object.get());
    obstacle_objects_.push_back(std::move(object));
  }
  world_->updateAabbs();
}

PhysicsWorld::~PhysicsWorld() {
  for (auto& object : obstacle_objects_) world_->removeCollisionObject(object.get());
  world_->removeCollisionObject(ground_.get());
}

void PhysicsWorld::step() {
  solver_->begin_step();
  world_->stepSimulation(dt_s_, 0, dt_s_);
  ++steps_;
}

}  // namespace protean::sim
