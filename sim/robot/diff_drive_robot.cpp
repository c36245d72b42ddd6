#include "sim/robot/diff_drive_robot.hpp"

#include "sim/robot/wheel_slip.hpp"

#include <BulletCollision/CollisionShapes/btCompoundShape.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "sim/robot/collision_shape.hpp"
#include "sim/robot/link_friction.hpp"
#include "sim/robot/mass_properties.hpp"
#include "sim/robot/wheel_gains.hpp"
#include "sim/world/bullet_convert.hpp"
#include "sim/world/collision_groups.hpp"

namespace protean::sim {

namespace {

constexpr double kMaxBodyRateRadps = 30.0;  ///< a chassis turning faster is a blow-up

}  // namespace

DiffDriveRobot::DiffDriveRobot(PhysicsWorld& world, RobotDescription description, const RobotConfig& config)
    : world_(world),
      description_(std::move(description)),
      gains_(design_wheel_gains(description_, config, world.dt_s())),
      motors_{WheelMotor(wheel_motor_config(description_, gains_)), WheelMotor(wheel_motor_config(description_, gains_))} {
  const auto& links = description_.links;
  const int link_count = static_cast<int>(links.size()) - 1;
  frames_.resize(links.size());
  std::vector<Eigen::Vector3d> inertia_diagonal(links.size());
  for (std::size_t i = 0; i < links.size(); ++i) {
    const auto [R, diagonal] = principal_axes(links[i].inertia_I);
    frames_[i].X_LB = links[i].X_LI;
    frames_[i].X_LB.linear() = links[i].X_LI.linear() * R;
    inertia_diagonal[i] = diagonal;
  }

  // Start pose: the chassis frame over the start point, lowered until its lowest point
  // is 0.5 mm above the ground.
  const double yaw_rad = config.start_yaw_deg * M_PI / 180.0;
  Eigen::Isometry3d X_W_C = Eigen::Isometry3d::Identity();
  X_W_C.translation() = Eigen::Vector3d(config.start_position_m.x(), config.start_position_m.y(),
                                        -lowest_point_z(description_) + 0.0005);
  X_W_C.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Isometry3d X_W_B0 = X_W_C * frames_[0].X_LB;

  body_ = std::make_unique<btMultiBody>(link_count, links[0].mass_kg, to_bt(inertia_diagonal[0]), false, false);
  body_->setBaseWorldTransform(to_bt(X_W_B0));
  const Eigen::Isometry3d X_B0_C = frames_[0].X_LB.inverse();
  for (int i = 1; i <= link_count; ++i) {
    const auto& link = links[i];
    LinkFrames& f = frames_[i];
    const Eigen::Matrix3d R_B0Bi = X_B0_C.linear() * link.X_CJ.linear() * f.X_LB.linear();
    f.pivot_in_parent_B = X_B0_C * link.X_CJ.translation();
    f.pivot_to_com_B = f.X_LB.linear().transpose() * f.X_LB.translation();
    const btQuaternion rot_parent_to_this = to_bt_quaternion(R_B0Bi.transpose());
    if (link.revolute) {
      const Eigen::Vector3d axis_B = f.X_LB.linear().transpose() * link.axis_L;
      body_->setupRevolute(i - 1, link.mass_kg, to_bt(inertia_diagonal[i]), -1, rot_parent_to_this, to_bt(axis_B),
                           to_bt(f.pivot_in_parent_B), to_bt(f.pivot_to_com_B), true);
    } else {
      body_->setupFixed(i - 1, link.mass_kg, to_bt(inertia_diagonal[i]), -1, rot_parent_to_this,
                        to_bt(f.pivot_in_parent_B), to_bt(f.pivot_to_com_B));
    }
  }
  body_->setLinearDamping(0.0);
  body_->setAngularDamping(0.0);
  body_->setHasSelfCollision(false);
  body_->setUseGyroTerm(true);
  body_->finalizeMultiDof();

  // Colliders: each link's shapes in a compound placed in its Bullet frame.
  ContactFrictionSolver& contacts = world_.contacts();
  for (int i = 0; i <= link_count; ++i) {
    const auto& link = links[i];
    auto compound = std::make_unique<btCompoundShape>();
    for (const auto& shape : link.shapes) {
      shapes_.push_back(make_collision_shape(shape));
      compound->addChildShape(to_bt(frames_[i].X_LB.inverse() * shape.X_LS), shapes_.back().get());
    }
    auto collider = std::make_unique<btMultiBodyLinkCollider>(body_.get(), i - 1);
    collider->setCollisionShape(compound.get());
    shapes_.push_back(std::move(compound));
    collider->setRestitution(0.0);
    collider->setActivationState(DISABLE_DEACTIVATION);
    RobotPart part;
    // Where the link's ground contact belongs: the centre of its first collision shape
    // (a wheel's tread, a caster's ball or skid), in the collider's frame.
    const Eigen::Vector3d shape_centre_L =
        link.shapes.empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(link.shapes.front().X_LS.translation());
    ContactCentre centre;
    centre.centre_B = frames_[i].X_LB.inverse() * shape_centre_L;
    switch (link.role) {
      case LinkRole::left_wheel:
      case LinkRole::right_wheel:
        centre.axis_B = (frames_[i].X_LB.linear().transpose() * link.axis_L).normalized();
        centre.radius_m = description_.wheel_radius_m;
        part.wheel = centre;
        break;
      case LinkRole::caster:
        part.ground_coefficient = config.contact.caster_friction;
        // The robot's lateral axis (y of the chassis frame) in the caster's collider frame.
        centre.axis_B = (frames_[i].X_LB.linear().transpose() * link.X_CJ.linear().transpose() * Eigen::Vector3d::UnitY())
                            .normalized();
        part.caster = centre;
        break;
      case LinkRole::chassis:
      case LinkRole::other:
        break;
    }
    set_link_friction(*collider, link, frames_[i].X_LB, config);
    world_.bullet().addCollisionObject(collider.get(), kGroupRobot, kMaskRobot);
    contacts.add_robot_part(collider.get(), part);
    if (i == 0) {
      body_->setBaseCollider(collider.get());
    } else {
      body_->getLink(i - 1).m_collider = collider.get();
    }
    colliders_.push_back(std::move(collider));
  }
  world_.bullet().addMultiBody(body_.get());
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  body_->forwardKinematics(scratch_q, scratch_m);
  body_->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);

  for (const auto side : {WheelSide::left, WheelSide::right}) {
    const int index = side == WheelSide::left ? description_.left_wheel : description_.right_wheel;
    const Eigen::Vector3d axis_C = links[index].X_CJ.linear() * links[index].axis_L;
    spin_sign_[static_cast<int>(side)] = axis_C.y() >= 0 ? 1.0 : -1.0;
  }
}

DiffDriveRobot::~DiffDriveRobot() {
  world_.bullet().removeMultiBody(body_.get());
  for (auto& collider : colliders_) {
    world_.contacts().forget_robot_part(collider.get());
    world_.bullet().removeCollisionObject(collider.get());
  }
}

void DiffDriveRobot::set_wheel_targets(const controllers::WheelSpeeds& targets) {
  motors_[0].set_target(targets.left_radps);
  motors_[1].set_target(targets.right_radps);
}

double DiffDriveRobot::joint_speed(int link_index) const { return body_->getJointVel(link_index - 1); }

void DiffDriveRobot::apply_motor_torques(double dt_s) {
  const std::array<int, 2> index{description_.left_wheel, description_.right_wheel};
  for (int side = 0; side < 2; ++side) {
    const double speed = spin_sign_[side] * joint_speed(index[side]);
    const double torque = motors_[side].torque(speed, dt_s);
    body_->addJointTorque(index[side] - 1, spin_sign_[side] * torque);
    wheels_[side].torque_nm = torque;
    wheels_[side].target_radps = motors_[side].target_radps();
  }
}

void DiffDriveRobot::apply_wheel_torques(double left_nm, double right_nm) {
  const std::array<int, 2> index{description_.left_wheel, description_.right_wheel};
  const std::array<double, 2> request{left_nm, right_nm};
  const double limit = description_.torque_limit_nm;
  for (int side = 0; side < 2; ++side) {
    const double torque = std::clamp(request[side], -limit, limit);
    body_->addJointTorque(index[side] - 1, spin_sign_[side] * torque);
    wheels_[side].torque_nm = torque;
  }
}

std::optional<WheelSide> DiffDriveRobot::runaway_wheel(double window_s) const {
  for (const auto side : {WheelSide::left, WheelSide::right}) {
    if (motors_[static_cast<int>(side)].runaway_s() >= window_s) return side;
  }
  return std::nullopt;
}

Eigen::Isometry3d DiffDriveRobot::link_transform(int link_index) const {
  return from_bt(colliders_[link_index]->getWorldTransform()) * frames_[link_index].X_LB.inverse();
}

Eigen::Isometry3d DiffDriveRobot::chassis_transform() const { return link_transform(0); }

controllers::Pose2 DiffDriveRobot::pose() const {
  const Eigen::Isometry3d X = chassis_transform();
  return {X.translation().x(), X.translation().y(), std::atan2(X.linear()(1, 0), X.linear()(0, 0))};
}

Eigen::Vector3d DiffDriveRobot::point_velocity_W(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d com_W = from_bt(body_->getBasePos());
  return from_bt(body_->getBaseVel()) + from_bt(body_->getBaseOmega()).cross(p_W - com_W);
}

BodyVelocity DiffDriveRobot::body_velocity() const {
  const Eigen::Isometry3d X = chassis_transform();
  const Eigen::Vector3d v = point_velocity_W(X.translation());
  const double yaw = std::atan2(X.linear()(1, 0), X.linear()(0, 0));
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return {c * v.x() + s * v.y(), -s * v.x() + c * v.y(), from_bt(body_->getBaseOmega()).z()};
}

void DiffDriveRobot::update_after_step() {
  const Eigen::Isometry3d X_W_C = chassis_transform();
  const std::array<int, 2> index{description_.left_wheel, description_.right_wheel};
  for (int side = 0; side < 2; ++side) {
    const auto& link = description_.links[index[side]];
    WheelState& wheel = wheels_[side];
    const Eigen::Vector3d axle_W = X_W_C.linear() * (link.X_CJ.linear() * link.axis_L) * spin_sign_[side];
    Eigen::Vector3d forward_W = axle_W.cross(Eigen::Vector3d::UnitZ());
    forward_W.z() = 0.0;
    forward_W.normalize();
    const Eigen::Vector3d lateral_W = Eigen::Vector3d::UnitZ().cross(forward_W);
    const Eigen::Vector3d centre_v = point_velocity_W(X_W_C * link.X_CJ.translation());
    wheel.speed_radps = spin_sign_[side] * joint_speed(index[side]);
    wheel.contact_speed_mps = centre_v.dot(forward_W);
    wheel.lateral_slip_mps = centre_v.dot(lateral_W);
    const double rim_mps = wheel.speed_radps * description_.wheel_radius_m;
    wheel.slip_ratio = longitudinal_slip_ratio(rim_mps, wheel.contact_speed_mps);
    wheel.in_contact = ground_contact(index[side]).touches_ground;
  }
}

const ColliderContact& DiffDriveRobot::ground_contact(int link_index) const {
  return world_.contacts().contact_of(colliders_[link_index].get());
}

double DiffDriveRobot::joint_offset_error_m() const {
  const Eigen::Isometry3d X_W_B0 = from_bt(colliders_[0]->getWorldTransform());
  double worst = 0.0;
  for (std::size_t i = 1; i < colliders_.size(); ++i) {
    const Eigen::Isometry3d X_W_Bi = from_bt(colliders_[i]->getWorldTransform());
    const Eigen::Vector3d from_parent = X_W_B0 * frames_[i].pivot_in_parent_B;
    const Eigen::Vector3d from_child = X_W_Bi * Eigen::Vector3d(-frames_[i].pivot_to_com_B);
    worst = std::max(worst, (from_parent - from_child).norm());
  }
  return worst;
}

bool DiffDriveRobot::state_is_invalid(double max_speed_mps, std::string* what) const {
  const Eigen::Vector3d p = from_bt(body_->getBasePos());
  const Eigen::Vector3d v = from_bt(body_->getBaseVel());
  const Eigen::Vector3d w = from_bt(body_->getBaseOmega());
  auto report = [&](const std::string& text) {
    if (what) *what = text;
    return true;
  };
  if (!p.allFinite() || !v.allFinite() || !w.allFinite()) return report("non-finite chassis state");
  // Bullet clamps joint speeds at the multibody's max coordinate velocity: a joint held
  // there is running away, whatever the motor asked.
  const double clamp_radps = 0.99 * body_->getMaxCoordinateVelocity();
  for (int j = 0; j < body_->getNumLinks(); ++j) {
    if (!description_.links[j + 1].revolute) continue;  // fixed joints have no speed
    const double speed = body_->getJointVel(j);
    if (!std::isfinite(speed)) return report("non-finite joint speed");
    if (std::abs(speed) >= clamp_radps) {
      return report("joint '" + description_.links[j + 1].joint_name + "' running away at " +
                    std::to_string(speed) + " rad/s");
    }
  }
  if (w.norm() > kMaxBodyRateRadps) return report("chassis spinning at " + std::to_string(w.norm()) + " rad/s");
  if (v.norm() > max_speed_mps) return report("chassis speed " + std::to_string(v.norm()) + " m/s above physics.max_speed_mps");
  if (p.z() < -0.1) return report("chassis below the ground (z = " + std::to_string(p.z()) + " m)");
  if (p.z() > 2.0) return report("chassis thrown into the air (z = " + std::to_string(p.z()) + " m)");
  return false;
}

controllers::DiffDriveGeometry DiffDriveRobot::drive_geometry() const {
  return {description_.wheel_radius_m, description_.track_width_m};
}

bool DiffDriveRobot::owns(const btCollisionObject* object) const {
  for (const auto& collider : colliders_) {
    if (collider.get() == object) return true;
  }
  return false;
}

}  // namespace protean::sim
