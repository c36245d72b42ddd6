#include "sim/world/contact_friction_solver.hpp"

namespace protean::sim {

void ContactFrictionSolver::add_robot_part(const btCollisionObject* collider, double ground_coefficient) {
  robot_parts_[collider] = ground_coefficient;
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
      const double coefficient = robot_parts_.at(part);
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
