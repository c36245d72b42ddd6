#pragma once
// The friction of a robot link's collider, by the link's role: wheels get Bullet's
// anisotropic friction (longitudinal and lateral coefficients) and rolling friction, a
// caster its own coefficient, the chassis and anything else kChassisFriction. Ground
// contacts are further scaled by the ground's coefficient where they touch.

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>

#include <Eigen/Geometry>

#include "sim/robot/robot_config.hpp"
#include "sim/robot/robot_description.hpp"

namespace protean::sim {

/// Coulomb coefficient of the chassis (and any link but wheels and casters) against anything.
inline constexpr double kChassisFriction = 0.5;

/// The Coulomb coefficient of `link`'s shapes against anything, before Bullet's
/// anisotropic factors for a wheel (1) and the ground's coefficient for ground contacts.
double link_friction(const LinkDescription& link, const RobotConfig& config);

/// Sets `collider`'s friction for `link`, whose collider frame is its principal frame
/// `X_LB` (in the link frame). Throws ScenarioError for a wheel whose axle is not along a
/// principal axis of its inertia (Bullet's anisotropic factors act along those axes).
void set_link_friction(btCollisionObject& collider, const LinkDescription& link, const Eigen::Isometry3d& X_LB,
                       const RobotConfig& config);

}  // namespace protean::sim
