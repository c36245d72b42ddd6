#include "sim/world/contact_friction_solver.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>

#include "sim/world/bullet_convert.hpp"

namespace protean::sim {

namespace {

/// Below this sliding speed a caster's friction force falls linearly to zero (an
/// explicit Coulomb force would flip sign every step about a standstill).
constexpr double kCasterSlideMps = 0.01;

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
void place_point(btPersistentManifold& manifold, btManifoldPoint& point, bool part_is_a,
                 const Eigen::Vector3d& on_part_W, const Eigen::Vector3d& on_ground_W) {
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

void ContactFrictionSolver::add_robot_collider(const btCollisionObject* collider, std::vector<RobotPart> children) {
  forget_robot_collider(collider);
  for (const RobotPart& child : children) {
    if (!std::any_of(contacts_.begin(), contacts_.end(),
                     [&](const SeenContact& s) { return s.collider == collider && s.link == child.link; }))
      contacts_.push_back({collider, child.link, {}});
  }
  robot_parts_.emplace_back(collider, std::move(children));
}

void ContactFrictionSolver::forget_robot_collider(const btCollisionObject* collider) {
  std::erase_if(robot_parts_, [&](const auto& entry) { return entry.first == collider; });
  std::erase_if(contacts_, [&](const SeenContact& s) { return s.collider == collider; });
}

void ContactFrictionSolver::begin_step() {
  for (SeenContact& s : contacts_) s.contact = ColliderContact{};
  robot_touches_obstacle_ = false;
}

const ColliderContact& ContactFrictionSolver::contact_of(const btCollisionObject* collider, int link) const {
  for (const SeenContact& s : contacts_) {
    if (s.collider == collider && s.link == link) return s.contact;
  }
  return none_;
}

ColliderContact& ContactFrictionSolver::seen_contact(const btCollisionObject* collider, int link) {
  for (SeenContact& s : contacts_) {
    if (s.collider == collider && s.link == link) return s.contact;
  }
  contacts_.push_back({collider, link, {}});
  return contacts_.back().contact;
}

const std::vector<RobotPart>* ContactFrictionSolver::parts_of(const btCollisionObject* collider) const {
  for (const auto& [object, parts] : robot_parts_) {
    if (object == collider) return &parts;
  }
  return nullptr;
}

const RobotPart* ContactFrictionSolver::part_of(const btCollisionObject* collider, const btManifoldPoint& point,
                                                bool collider_is_a) const {
  const std::vector<RobotPart>* parts = parts_of(collider);
  if (parts == nullptr) return nullptr;
  const std::vector<RobotPart>& children = *parts;
  // The compound's child shape the narrowphase reported this point for.
  const int child = collider_is_a ? point.m_index0 : point.m_index1;
  if (child >= 0 && child < static_cast<int>(children.size())) return &children[static_cast<std::size_t>(child)];
  return children.size() == 1 ? &children.front() : nullptr;
}

btScalar ContactFrictionSolver::solveGroupCacheFriendlySetup(btCollisionObject** bodies, int numBodies,
                                                             btPersistentManifold** manifolds, int numManifolds,
                                                             btTypedConstraint** constraints, int numConstraints,
                                                             const btContactSolverInfo& info,
                                                             btIDebugDraw* debugDrawer) {
  caster_manifolds_.clear();
  for (int m = 0; m < numManifolds; ++m) {
    btPersistentManifold* manifold = manifolds[m];
    if (manifold->getNumContacts() == 0) continue;
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    const bool part_is_a = parts_of(a) != nullptr;
    const btCollisionObject* collider = part_is_a ? a : (parts_of(b) != nullptr ? b : nullptr);
    if (collider == nullptr) continue;
    const btCollisionObject* other = part_is_a ? b : a;
    if (is_obstacle(other)) {
      for (int i = 0; i < manifold->getNumContacts(); ++i) {
        if (manifold->getContactPoint(i).getDistance() < 0.0) robot_touches_obstacle_ = true;
      }
    }
    // Each child shape of a compound has its manifold: its first point names the child.
    const RobotPart* rules = part_of(collider, manifold->getContactPoint(0), part_is_a);
    if (rules == nullptr) continue;
    if (other == ground_) {
      if (rules->wheel) centre_wheel_contact(*manifold, part_is_a, *rules->wheel);
      if (rules->caster) {
        centre_caster_contact(*manifold, part_is_a, *rules->caster);
        caster_manifolds_.push_back(manifold);
      }
      ColliderContact& seen = seen_contact(collider, rules->link);
      for (int i = 0; i < manifold->getNumContacts(); ++i) {
        btManifoldPoint& point = manifold->getContactPoint(i);
        const btVector3& p = point.getPositionWorldOnB();
        point.m_combinedFriction = friction_.friction_at({p.x(), p.y()}) * rules->ground_coefficient;
        const double depth = -point.getDistance();
        if (point.getDistance() < 1e-3 && (!seen.touches_ground || depth > seen.depth_m)) {
          seen.touches_ground = true;
          seen.point_W = {p.x(), p.y(), p.z()};
          seen.depth_m = std::max(0.0, depth);
        }
      }
      continue;
    }
    if (rules->own_friction) {
      // Bullet's rule for two colliders (the product, within +-10), with the shape's own coefficient.
      const double combined = std::clamp(*rules->own_friction * other->getFriction(), -10.0, 10.0);
      for (int i = 0; i < manifold->getNumContacts(); ++i) manifold->getContactPoint(i).m_combinedFriction = combined;
    }
  }
  return btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(bodies, numBodies, manifolds, numManifolds,
                                                                   constraints, numConstraints, info, debugDrawer);
}

void ContactFrictionSolver::convertContacts(btPersistentManifold** manifolds, int numManifolds,
                                            const btContactSolverInfo& info) {
  if (caster_manifolds_.empty()) {
    btMultiBodyConstraintSolver::convertContacts(manifolds, numManifolds, info);
    return;
  }
  others_.clear();
  for (int m = 0; m < numManifolds; ++m) {
    if (std::find(caster_manifolds_.begin(), caster_manifolds_.end(), manifolds[m]) == caster_manifolds_.end()) {
      others_.push_back(manifolds[m]);
    }
  }
  btMultiBodyConstraintSolver::convertContacts(others_.data(), static_cast<int>(others_.size()), info);
  for (btPersistentManifold* manifold : caster_manifolds_) {
    // Bullet's write-back after the solve reads every normal row's friction rows: with
    // none from the other contacts (only a caster on the ground) the caster keeps its own.
    if (m_multiBodyFrictionContactConstraints.size() == 0) {
      convertMultiBodyContact(manifold, info);
      continue;
    }
    auto* object_a = const_cast<btCollisionObject*>(manifold->getBody0());
    auto* object_b = const_cast<btCollisionObject*>(manifold->getBody1());
    const btMultiBodyLinkCollider* fa = btMultiBodyLinkCollider::upcast(object_a);
    const btMultiBodyLinkCollider* fb = btMultiBodyLinkCollider::upcast(object_b);
    btMultiBody* body_a = fa != nullptr ? fa->m_multiBody : nullptr;
    btMultiBody* body_b = fb != nullptr ? fb->m_multiBody : nullptr;
    const int solver_a = body_a != nullptr ? -1 : getOrInitSolverBody(*object_a, info.m_timeStep);
    const int solver_b = body_b != nullptr ? -1 : getOrInitSolverBody(*object_b, info.m_timeStep);
    for (int i = 0; i < manifold->getNumContacts(); ++i) {
      btManifoldPoint& point = manifold->getContactPoint(i);
      if (point.getDistance() > manifold->getContactProcessingThreshold()) {
        point.m_appliedImpulse = 0;  // as Bullet does: nothing to warm-start from
        point.m_prevRHS = 0;
        continue;
      }
      btMultiBodySolverConstraint& row = m_multiBodyNormalContactConstraints.expandNonInitializing();
      row.m_orgConstraint = nullptr;
      row.m_orgDofIndex = -1;
      row.m_solverBodyIdA = solver_a;
      row.m_solverBodyIdB = solver_b;
      row.m_multiBodyA = body_a;
      if (body_a != nullptr) row.m_linkA = fa->m_link;
      row.m_multiBodyB = body_b;
      if (body_b != nullptr) row.m_linkB = fb->m_link;
      row.m_originalContactPoint = &point;
      btScalar relaxation = 0;
      setupMultiBodyContactConstraint(row, point.m_normalWorldOnB, point.m_appliedImpulse, point, info, relaxation,
                                      false);
      // Only that write-back reads it: it copies the first pair's impulses into this
      // point's lateral impulses, which nothing uses.
      row.m_frictionIndex = 0;
    }
  }
}

void ContactFrictionSolver::apply_caster_friction(btDispatcher& dispatcher, double dt_s) {
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    const bool caster_is_a = b == ground_;
    const btCollisionObject* part = caster_is_a ? a : (a == ground_ ? b : nullptr);
    if (part == nullptr || manifold->getNumContacts() == 0) continue;
    const RobotPart* rules = part_of(part, manifold->getContactPoint(0), caster_is_a);
    if (rules == nullptr || !rules->caster) continue;
    const auto* collider = btMultiBodyLinkCollider::upcast(part);
    if (collider == nullptr) continue;
    btMultiBody& body = *collider->m_multiBody;
    for (int i = 0; i < manifold->getNumContacts(); ++i) {
      const btManifoldPoint& point = manifold->getContactPoint(i);
      if (point.m_appliedImpulse <= 0.0) continue;
      const btVector3& p_W = caster_is_a ? point.m_positionWorldOnA : point.m_positionWorldOnB;
      const btVector3 up_W = point.m_normalWorldOnB * (caster_is_a ? 1.0 : -1.0);
      // Casters are part of the multibody's base: the contact point moves with it, and
      // the force acts on it with its moment about the base's centre of mass.
      const btVector3 lever_W = p_W - body.getBasePos();
      btVector3 v_W = body.getBaseVel() + body.getBaseOmega().cross(lever_W);
      v_W -= up_W * up_W.dot(v_W);
      const double speed_mps = v_W.length();
      if (speed_mps == 0.0) continue;
      const double normal_n = point.m_appliedImpulse / dt_s;
      const btVector3 force_W = v_W * (-point.m_combinedFriction * normal_n / std::max(speed_mps, kCasterSlideMps));
      body.addBaseForce(force_W);
      body.addBaseTorque(lever_W.cross(force_W));
    }
  }
}

}  // namespace protean::sim
