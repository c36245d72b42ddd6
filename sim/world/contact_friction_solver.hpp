#pragma once
// Bullet's multibody solver with our contact rules applied before each solve: the
// friction of a contact with the ground is the ground's coefficient at the contact
// position (friction patches) times the robot part's coefficient. Wheels get separate
// longitudinal and lateral coefficients through Bullet's anisotropic friction on their
// colliders. It also notes, per step, which wheels touch the ground and whether any
// robot body touches a real obstacle. No process-wide callbacks: one solver per world.

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <btBulletCollisionCommon.h>

#include <Eigen/Core>
#include <unordered_map>
#include <unordered_set>

#include "sim/world/friction_map.hpp"

namespace protean::sim {

/// What the solver saw of one robot collider this step.
struct ColliderContact {
  bool touches_ground = false;
  Eigen::Vector3d point_W{0, 0, 0};  ///< deepest ground contact point
  double depth_m = 0.0;              ///< its penetration (>= 0)
};

class ContactFrictionSolver final : public btMultiBodyConstraintSolver {
 public:
  explicit ContactFrictionSolver(FrictionMap friction) : friction_(std::move(friction)) {}

  void set_ground(const btCollisionObject* ground) { ground_ = ground; }
  void add_obstacle(const btCollisionObject* obstacle) { obstacles_.insert(obstacle); }
  /// A robot collider and its coefficient against the ground (1 for wheels, whose
  /// anisotropy is on the collider itself).
  void add_robot_part(const btCollisionObject* collider, double ground_coefficient);
  void forget_robot_part(const btCollisionObject* collider);

  /// Clears the per-step observations; the world calls it before each step.
  void begin_step();
  const ColliderContact& contact_of(const btCollisionObject* collider) const;
  bool robot_touches_obstacle() const { return robot_touches_obstacle_; }
  const FrictionMap& friction_map() const { return friction_; }

  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int numBodies,
                                        btPersistentManifold** manifolds, int numManifolds,
                                        btTypedConstraint** constraints, int numConstraints,
                                        const btContactSolverInfo& info, btIDebugDraw* debugDrawer) override;

 private:
  FrictionMap friction_;
  const btCollisionObject* ground_ = nullptr;
  std::unordered_set<const btCollisionObject*> obstacles_;
  std::unordered_map<const btCollisionObject*, double> robot_parts_;
  std::unordered_map<const btCollisionObject*, ColliderContact> contacts_;
  bool robot_touches_obstacle_ = false;
  ColliderContact none_;
};

}  // namespace protean::sim
