#include "sim/world/contact_friction_solver.hpp"

#include "sim/world/bullet_convert.hpp"

namespace protean::sim {

namespace {

/// Removes every point of `manifold` but its deepest, which it returns.
btManifoldPoint& keep_deepest_point(btPersistentManifold& manifold) {
  int deepest = 0;
  for (int i = 1; i < manifold.getNumContacts(); ++i) {
    if (manifold.getContactPoint(i).getDistance() < manifold.getContactPoint(deepest).getDistance()) deepest = i;
  }
  // Removing a point moves the last one into its slot: going down from the end, the
  // deepest point, once it is the last, moves down with each removal.
  for (int i = manifold.getNumContacts() - 1; i >= 0; --i) {
    if (i == deepest) continue;
    manifold.removeContactPoint(i);
    if (deepest == manifold.getNumContacts()) deepest = i;
  }
  return manifold.getContactPoint(0);
}

/// Sets a point's world positions (on the part and on the ground) and the local ones
/// Bullet refreshes them from in the next step.
void place_point(btPersistentManifold& manifold, btManifoldPoint& point, bool part_is_a, const Eigen::Vector3d& on_part_W,
                 const Eigen::Vector3d& on_ground_W) {
  point.m_positionWorldOnA = to_bt(part_is_a ? on_part_W : on_ground_W);
  point.m_positionWorldOnB = to_bt(part_is_a ? on_ground_W : on_part_W);
  point.m_localPointA = manifold.getBody0()->getWorldTransform().invXform(point.m_positionWorldOnA);
  point.m_localPointB = manifold.getBody1()->getWorldTransform().invXform(point.m_positionWorldOnB);
}

/// A wheel's one ground point: the lowest point of its middle disc (farthest along the
/// ground's inward normal) and the ground point under it, at their true distance.
void centre_wheel_contact(btPersistentManifold& manifold, bool wheel_is_a, const ContactCentre& disc) {
  btManifoldPoint& point = keep_deepest_point(manifold);
  const btTransform& X_W_wheel = (wheel_is_a ? manifold.getBody0() : manifold.getBody1())->getWorldTransform();
  const Eigen::Vector3d centre_W = from_bt(X_W_wheel * to_bt(disc.centre_B));
  const Eigen::Vector3d axle_W = from_bt(X_W_wheel.getBasis() * to_bt(disc.axis_B));
  // Bullet's normal points from B to A: make it point from the ground to the wheel.
  const Eigen::Vector3d up_W = from_bt(point.m_normalWorldOnB) * (wheel_is_a ? 1.0 : -1.0);
  const Eigen::Vector3d down_W = (-up_W + axle_W * axle_W.dot(up_W)).normalized();
  const Eigen::Vector3d on_wheel_W = centre_W + disc.radius_m * down_W;
  const Eigen::Vector3d ground_W = from_bt(wheel_is_a ? point.m_positionWorldOnB : point.m_positionWorldOnA);
  const double distance_m = up_W.dot(on_wheel_W - ground_W);
  point.m_distance1 = distance_m;
  place_point(manifold, point, wheel_is_a, on_wheel_W, on_wheel_W - distance_m * up_W);
}

/// A caster's one ground point: its deepest, moved along the robot's lateral axis onto
/// the caster's centre line (a skid's two rear corners are equally deep on level ground).
void centre_caster_contact(btPersistentManifold& manifold, bool caster_is_a, const ContactCentre& line) {
  btManifoldPoint& point = keep_deepest_point(manifold);
  const btTransform& X_W_caster = (caster_is_a ? manifold.getBody0() : manifold.getBody1())->getWorldTransform();
  const Eigen::Vector3d centre_W = from_bt(X_W_caster * to_bt(line.centre_B));
  const Eigen::Vector3d lateral_W = from_bt(X_W_caster.getBasis() * to_bt(line.axis_B));
  const Eigen::Vector3d on_caster_W = from_bt(caster_is_a ? point.m_positionWorldOnA : point.m_positionWorldOnB);
  const Eigen::Vector3d on_ground_W = from_bt(caster_is_a ? point.m_positionWorldOnB : point.m_positionWorldOnA);
  const Eigen::Vector3d shift_W = -lateral_W * lateral_W.dot(on_caster_W - centre_W);
  place_point(manifold, point, caster_is_a, on_caster_W + shift_W, on_ground_W + shift_W);
}

}  // namespace

void ContactFrictionSolver::add_robot_part(const btCollisionObject* collider, const RobotPart& part) {
  robot_parts_[collider] = part;
  contacts_[collider] = ColliderContact{};
}

void ContactFrictionSolver::forget_robot_part(const btCollisionObject* collider) {
  robot_parts_.erase(collider);
  contacts_.erase(collider);
}

void ContactFrictionSolver::begin_step() {
  for (auto& [collider, contact] : contacts_) contact = ColliderContact{};
  robot_touches_obstacle_ = false;
}

const ColliderContact& ContactFrictionSolver::contact_of(const btCollisionObject* collider) const {
  const auto it = contacts_.find(collider);
  return it == contacts_.end() ? none_ : it->second;
}

btScalar ContactFrictionSolver::solveGroupCacheFriendlySetup(btCollisionObject** bodies, int numBodies,
                                                             btPersistentManifold** manifolds, int numManifolds,
                                                             btTypedConstraint** constraints, int numConstraints,
                                                             const btContactSolverInfo& info,
                                                             btIDebugDraw* debugDrawer) {
  for (int m = 0; m < numManifolds; ++m) {
    btPersistentManifold* manifold = manifolds[m];
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    const bool a_is_part = robot_parts_.count(a) > 0;
    const btCollisionObject* part = a_is_part ? a : (robot_parts_.count(b) ? b : nullptr);
    if (part == nullptr) continue;
    const btCollisionObject* other = part == a ? b : a;
    if (other == ground_) {
      const RobotPart& rules = robot_parts_.at(part);
      if (manifold->getNumContacts() > 0) {
        if (rules.wheel) centre_wheel_contact(*manifold, part == a, *rules.wheel);
        if (rules.caster) centre_caster_contact(*manifold, part == a, *rules.caster);
      }
      const double coefficient = rules.ground_coefficient;
      ColliderContact& seen = contacts_[part];
      for (int i = 0; i < manifold->getNumContacts(); ++i) {
        btManifoldPoint& point = manifold->getContactPoint(i);
        const btVector3& p = point.getPositionWorldOnB();
        point.m_combinedFriction = friction_.friction_at({p.x(), p.y()}) * coefficient;
        const double depth = -point.getDistance();
        if (point.getDistance() < 1e-3 && (!seen.touches_ground || depth > seen.depth_m)) {
          seen.touches_ground = true;
          seen.point_W = {p.x(), p.y(), p.z()};
          seen.depth_m = std::max(0.0, depth);
        }
      }
    } else if (obstacles_.count(other)) {
      for (int i = 0; i < manifold->getNumContacts(); ++i) {
        if (manifold->getContactPoint(i).getDistance() < 0.0) robot_touches_obstacle_ = true;
      }
    }
  }
  return btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(bodies, numBodies, manifolds, numManifolds,
                                                                   constraints, numConstraints, info, debugDrawer);
}

}  // namespace protean::sim
