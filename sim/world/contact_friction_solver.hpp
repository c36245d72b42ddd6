#pragma once
// Bullet's multibody solver with our contact rules applied before each solve: the
// friction of a contact with the ground is the ground's coefficient at the contact
// position (friction patches) times the robot part's coefficient. Wheels get separate
// longitudinal and lateral coefficients through Bullet's anisotropic friction on their
// colliders. A caster's friction with the ground is a force applied before the step
// instead of two solver rows (see convertContacts). It also notes, per step, which wheels
// touch the ground and whether any robot body touches a real obstacle. No process-wide
// callbacks: one solver per world.

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <btBulletCollisionCommon.h>

#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "sim/world/friction_map.hpp"

namespace protean::sim {

/// What the solver saw of one robot collider this step.
struct ColliderContact {
  bool touches_ground = false;
  Eigen::Vector3d point_W{0, 0, 0};  ///< deepest ground contact point
  double depth_m = 0.0;              ///< its penetration (>= 0)
};

/// A line or disc of a robot part, in its collider's frame, where its ground contact
/// belongs.
struct ContactCentre {
  Eigen::Vector3d centre_B{0, 0, 0};  ///< a wheel's tread centre; a caster's shape centre
  Eigen::Vector3d axis_B{0, 0, 1};    ///< unit: a wheel's axle; a caster's lateral axis (the robot's y)
  double radius_m = 0.0;              ///< a wheel's radius (a caster keeps the narrowphase's depth)
};

/// How the solver treats the ground contacts of one child shape of a robot collider.
///
/// Wheels and casters touch the ground at one point each, at their centre line. Bullet's
/// narrowphase reports a cylinder lying on a plane (or a skid's box) at the end of its
/// contact line that the chassis's slightest roll makes deeper, and keeps up to four such
/// points per manifold as the wheel rolls. Traction acting at the inner rim of one wheel
/// and the outer rim of the other turns a robot told to drive straight, and each point
/// costs the solver three rows. So a wheel's manifold keeps one point (the one whose
/// cached impulses it carries), placed exactly where its middle disc meets the ground; a
/// caster's keeps its deepest point, moved sideways onto the caster's centre line.
///
/// A collider's compound holds the shapes of one or more robot links (the chassis's
/// collider also holds its casters': a link fixed to the chassis is part of the
/// multibody's base); each child shape names its link, under which its contacts are seen.
struct RobotPart {
  int link = 0;                     ///< the robot link this shape belongs to (description order)
  double ground_coefficient = 1.0;  ///< times the ground's (1 for wheels: their anisotropy is on the collider)
  /// The shape's own coefficient against anything but the ground, where it is not its
  /// collider's (a caster on the chassis's collider); Bullet's product rule applies.
  std::optional<double> own_friction;
  std::optional<ContactCentre> wheel;
  std::optional<ContactCentre> caster;  ///< only on the multibody base's collider: its friction force acts on the base
};

class ContactFrictionSolver final : public btMultiBodyConstraintSolver {
 public:
  explicit ContactFrictionSolver(FrictionMap friction) : friction_(std::move(friction)) {}

  void set_ground(const btCollisionObject* ground) { ground_ = ground; }
  /// Marks `obstacle` as a real obstacle (in its user index 3, which nothing else uses):
  /// found at every manifold of every step without a lookup.
  void add_obstacle(btCollisionObject* obstacle) { obstacle->setUserIndex3(kObstacleMark); }
  /// A robot collider and how each child shape of its compound is treated (in child order).
  void add_robot_collider(const btCollisionObject* collider, std::vector<RobotPart> children);
  void forget_robot_collider(const btCollisionObject* collider);

  /// Clears the per-step observations; the world calls it before each step.
  void begin_step();
  /// What was seen of the ground contacts of `link`'s shapes on `collider` this step.
  const ColliderContact& contact_of(const btCollisionObject* collider, int link) const;
  bool robot_touches_obstacle() const { return robot_touches_obstacle_; }
  const FrictionMap& friction_map() const { return friction_; }

  /// Applies each caster's ground friction for the coming step as a force (see
  /// convertContacts): Coulomb friction of the last step's normal force against the
  /// sliding velocity of the caster's contact point, viscous below kCasterSlideMps.
  void apply_caster_friction(btDispatcher& dispatcher, double dt_s);

  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int numBodies, btPersistentManifold** manifolds,
                                        int numManifolds, btTypedConstraint** constraints, int numConstraints,
                                        const btContactSolverInfo& info, btIDebugDraw* debugDrawer) override;

 protected:
  /// Bullet's rows, less a caster's two friction rows: its friction comes as a force
  /// from apply_caster_friction instead. A caster slides on a coefficient of about 0.02,
  /// so its friction is small and smooth, and the two rows it no longer needs are two of
  /// the robot's nine (each costs a Jacobian solve to set up and a cone projection in
  /// each iteration).
  void convertContacts(btPersistentManifold** manifolds, int numManifolds, const btContactSolverInfo& info) override;

 private:
  FrictionMap friction_;
  std::vector<btPersistentManifold*> caster_manifolds_;  ///< this step's caster-ground manifolds
  std::vector<btPersistentManifold*> others_;            ///< scratch: the rest of them
  static constexpr int kObstacleMark = 0x0b57ac1e;
  static bool is_obstacle(const btCollisionObject* object) { return object->getUserIndex3() == kObstacleMark; }
  const btCollisionObject* ground_ = nullptr;
  /// The rules of `point`'s child shape of robot collider `collider` (null for other objects).
  const RobotPart* part_of(const btCollisionObject* collider, const btManifoldPoint& point, bool collider_is_a) const;
  /// A robot collider's child shapes' rules, or null for any other object.
  const std::vector<RobotPart>* parts_of(const btCollisionObject* collider) const;
  ColliderContact& seen_contact(const btCollisionObject* collider, int link);

  // A robot has a handful of colliders and links: plain lists, searched in a few compares.
  std::vector<std::pair<const btCollisionObject*, std::vector<RobotPart>>> robot_parts_;
  struct SeenContact {
    const btCollisionObject* collider;
    int link;
    ColliderContact contact;
  };
  std::vector<SeenContact> contacts_;  ///< by collider and link
  bool robot_touches_obstacle_ = false;
  ColliderContact none_;
};

}  // namespace protean::sim
