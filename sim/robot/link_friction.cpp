#include "sim/robot/link_friction.hpp"

#include <cmath>

#include "sim/text/scenario_error.hpp"
#include "sim/world/bullet_convert.hpp"

namespace protean::sim {

double link_friction(const LinkDescription& link, const RobotConfig& config) {
  switch (link.role) {
    case LinkRole::left_wheel:
    case LinkRole::right_wheel:
      return 1.0;
    case LinkRole::caster:
      return config.contact.caster_friction;
    case LinkRole::chassis:
    case LinkRole::other:
      break;
  }
  return kChassisFriction;
}

void set_link_friction(btCollisionObject& collider, const LinkDescription& link, const Eigen::Isometry3d& X_LB,
                       const RobotConfig& config) {
  switch (link.role) {
    case LinkRole::left_wheel:
    case LinkRole::right_wheel: {
      // Bullet scales each friction direction by the collider's anisotropic factors (in
      // its own frame): the axle axis gets the lateral factor, the two axes of the
      // rolling plane the longitudinal one.
      const Eigen::Vector3d axle_B = X_LB.linear().transpose() * link.axis_L;
      Eigen::Vector3d factors;
      for (int k = 0; k < 3; ++k) {
        if (std::abs(axle_B[k]) > 0.999) {
          factors[k] = config.contact.wheel_lateral_friction;
        } else if (std::abs(axle_B[k]) < 1e-3) {
          factors[k] = config.contact.wheel_longitudinal_friction;
        } else {
          throw sim::ScenarioError({config.urdf_file, 0, 0}, "robot.urdf",
                                   "wheel axles along a principal axis of the wheel's inertia",
                                   "link '" + link.name + "'");
        }
      }
      collider.setFriction(link_friction(link, config));
      collider.setAnisotropicFriction(to_bt(factors), btCollisionObject::CF_ANISOTROPIC_FRICTION);
      collider.setRollingFriction(config.contact.wheel_rolling_friction);
      return;
    }
    case LinkRole::caster:
    case LinkRole::chassis:
    case LinkRole::other:
      collider.setFriction(link_friction(link, config));
      return;
  }
}

}  // namespace protean::sim
