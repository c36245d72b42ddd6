#include "sim/robot/diff_drive_robot.hpp"

#include <BulletCollision/CollisionShapes/btCompoundShape.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "controllers/core/angles.hpp"
#include "sim/robot/collision_shape.hpp"
#include "sim/robot/link_friction.hpp"
#include "sim/robot/mass_properties.hpp"
#include "sim/robot/wheel_gains.hpp"
#include "sim/robot/wheel_slip.hpp"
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
      motors_{WheelMotor(wheel_motor_config(description_, gains_)),
              WheelMotor(wheel_motor_config(description_, gains_))} {
  const auto& links = description_.links;
  // The multibody: its base is the chassis with every link fixed to it (the casters)
  // merged in, one rigid body (a fixed joint is rigid anyway, and each link of the
  // multibody costs the articulated-body pass and every contact row's Jacobian solve);
  // its links are the jointed ones (the wheels). Each Bullet body's frame is its centre
  // of mass and principal axes.
  frames_.resize(links.size());
  std::vector<MassPart> base_parts;
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (i != 0 && links[i].revolute) continue;
    const Eigen::Isometry3d X_CL = i == 0 ? Eigen::Isometry3d::Identity() : links[i].X_CJ;
    const Eigen::Matrix3d R_CI = X_CL.linear() * links[i].X_LI.linear();
    base_parts.push_back(
        {links[i].mass_kg, X_CL * links[i].X_LI.translation(), R_CI * links[i].inertia_I * R_CI.transpose()});
  }
  const MassPart base = combine_mass(base_parts);
  const PrincipalFrame base_frame = principal_frame(Eigen::Isometry3d(Eigen::Translation3d(base.com_m)), base.inertia);
  const Eigen::Isometry3d& X_C_B0 = base_frame.X_FB;
  std::vector<int> collider_links{0};  // the first link of each collider (the chassis, then each jointed link)
  std::vector<Eigen::Vector3d> inertia_diagonal(links.size());
  for (std::size_t i = 0; i < links.size(); ++i) {
    LinkFrames& f = frames_[i];
    if (i == 0 || !links[i].revolute) {
      f.X_LB = (i == 0 ? Eigen::Isometry3d::Identity() : links[i].X_CJ.inverse()) * X_C_B0;
      continue;
    }
    const PrincipalFrame frame = principal_frame(links[i].X_LI, links[i].inertia_I);
    f.X_LB = frame.X_FB;
    inertia_diagonal[i] = frame.inertia_diagonal;
    f.collider = static_cast<int>(collider_links.size());
    f.bullet_link = f.collider - 1;
    collider_links.push_back(static_cast<int>(i));
  }
  for (LinkFrames& f : frames_) f.X_BL = f.X_LB.inverse();
  const int link_count = static_cast<int>(collider_links.size()) - 1;

  // Start pose: the chassis frame over the start point, lowered until its lowest point
  // is 0.5 mm above the ground.
  const double yaw_rad = controllers::deg_to_rad(config.start_yaw_deg);
  Eigen::Isometry3d X_W_C = Eigen::Isometry3d::Identity();
  X_W_C.translation() =
      Eigen::Vector3d(config.start_position_m.x(), config.start_position_m.y(), -lowest_point_z(description_) + 0.0005);
  X_W_C.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Isometry3d X_W_B0 = X_W_C * X_C_B0;

  body_ = std::make_unique<btMultiBody>(link_count, base.mass_kg, to_bt(base_frame.inertia_diagonal), false, false);
  body_->setBaseWorldTransform(to_bt(X_W_B0));
  const Eigen::Isometry3d X_B0_C = X_C_B0.inverse();
  for (int b = 1; b <= link_count; ++b) {
    const auto& link = links[static_cast<std::size_t>(collider_links[static_cast<std::size_t>(b)])];
    LinkFrames& f = frames_[static_cast<std::size_t>(collider_links[static_cast<std::size_t>(b)])];
    const Eigen::Matrix3d R_B0Bi = X_B0_C.linear() * link.X_CJ.linear() * f.X_LB.linear();
    f.pivot_in_parent_B = to_bt(Eigen::Vector3d(X_B0_C * link.X_CJ.translation()));
    f.pivot_to_com_B = to_bt(Eigen::Vector3d(f.X_LB.linear().transpose() * f.X_LB.translation()));
    const btQuaternion rot_parent_to_this = to_bt_quaternion(R_B0Bi.transpose());
    const Eigen::Vector3d axis_B = f.X_LB.linear().transpose() * link.axis_L;
    const auto& diagonal = inertia_diagonal[static_cast<std::size_t>(collider_links[static_cast<std::size_t>(b)])];
    body_->setupRevolute(b - 1, link.mass_kg, to_bt(diagonal), -1, rot_parent_to_this, to_bt(axis_B),
                         f.pivot_in_parent_B, f.pivot_to_com_B, true);
  }
  body_->setLinearDamping(0.0);
  body_->setAngularDamping(0.0);
  body_->setHasSelfCollision(false);
  body_->setUseGyroTerm(true);
  body_->finalizeMultiDof();

  // Colliders, one per Bullet body: the shapes of each link it carries in a compound
  // placed in its Bullet frame, each child with its link's contact rules.
  ContactFrictionSolver& contacts = world_.contacts();
  std::vector<std::vector<RobotPart>> children(collider_links.size());
  std::vector<std::unique_ptr<btCompoundShape>> compounds(collider_links.size());
  for (auto& compound : compounds) compound = std::make_unique<btCompoundShape>();
  for (std::size_t i = 0; i < links.size(); ++i) {
    const auto& link = links[i];
    const LinkFrames& f = frames_[i];
    RobotPart part;
    part.link = static_cast<int>(i);
    // Where the link's ground contact belongs: the centre of its first collision shape
    // (a wheel's tread, a caster's ball or skid), in the collider's frame.
    const Eigen::Vector3d shape_centre_L =
        link.shapes.empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(link.shapes.front().X_LS.translation());
    ContactCentre centre;
    centre.centre_B = f.X_BL * shape_centre_L;
    switch (link.role) {
      case LinkRole::left_wheel:
      case LinkRole::right_wheel:
        centre.axis_B = (f.X_LB.linear().transpose() * link.axis_L).normalized();
        centre.radius_m = description_.wheel_radius_m;
        part.wheel = centre;
        break;
      case LinkRole::caster:
        part.ground_coefficient = config.contact.caster_friction;
        // The robot's lateral axis (y of the chassis frame) in the collider's frame.
        centre.axis_B =
            (f.X_LB.linear().transpose() * link.X_CJ.linear().transpose() * Eigen::Vector3d::UnitY()).normalized();
        part.caster = centre;
        break;
      case LinkRole::chassis:
      case LinkRole::other:
        break;
    }
    const std::size_t c = static_cast<std::size_t>(f.collider);
    if (link_friction(link, config) != link_friction(links[static_cast<std::size_t>(collider_links[c])], config)) {
      part.own_friction = link_friction(link, config);
    }
    for (const auto& shape : link.shapes) {
      shapes_.push_back(make_collision_shape(shape));
      compounds[c]->addChildShape(to_bt(f.X_BL * shape.X_LS), shapes_.back().get());
      children[c].push_back(part);
    }
  }
  for (std::size_t c = 0; c < collider_links.size(); ++c) {
    const int first = collider_links[c];
    auto collider = std::make_unique<btMultiBodyLinkCollider>(body_.get(), static_cast<int>(c) - 1);
    collider->setCollisionShape(compounds[c].get());
    shapes_.push_back(std::move(compounds[c]));
    collider->setRestitution(0.0);
    collider->setActivationState(DISABLE_DEACTIVATION);
    set_link_friction(*collider, links[static_cast<std::size_t>(first)], frames_[static_cast<std::size_t>(first)].X_LB,
                      config);
    world_.bullet().addCollisionObject(collider.get(), kGroupRobot, kMaskRobot);
    contacts.add_robot_collider(collider.get(), std::move(children[c]));
    if (c == 0) {
      body_->setBaseCollider(collider.get());
    } else {
      body_->getLink(static_cast<int>(c) - 1).m_collider = collider.get();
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
    axle_C_[static_cast<std::size_t>(side)] = axis_C;
  }
}

DiffDriveRobot::~DiffDriveRobot() {
  world_.bullet().removeMultiBody(body_.get());
  for (auto& collider : colliders_) {
    world_.contacts().forget_robot_collider(collider.get());
    world_.bullet().removeCollisionObject(collider.get());
  }
}

void DiffDriveRobot::set_wheel_targets(const controllers::WheelSpeeds& targets) {
  motors_[0].set_target(targets.left_radps);
  motors_[1].set_target(targets.right_radps);
}

double DiffDriveRobot::joint_speed(int link_index) const {
  return body_->getJointVel(frames_[static_cast<std::size_t>(link_index)].bullet_link);
}

void DiffDriveRobot::apply_motor_torques(double dt_s) {
  const std::array<int, 2> index{description_.left_wheel, description_.right_wheel};
  for (int side = 0; side < 2; ++side) {
    const double speed = spin_sign_[side] * joint_speed(index[side]);
    const double torque = motors_[side].torque(speed, dt_s);
    body_->addJointTorque(frames_[static_cast<std::size_t>(index[side])].bullet_link, spin_sign_[side] * torque);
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
    body_->addJointTorque(frames_[static_cast<std::size_t>(index[side])].bullet_link, spin_sign_[side] * torque);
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
  const LinkFrames& f = frames_[static_cast<std::size_t>(link_index)];
  return from_bt(colliders_[static_cast<std::size_t>(f.collider)]->getWorldTransform()) * f.X_BL;
}

const DiffDriveRobot::Chassis& DiffDriveRobot::chassis() const {
  // The chassis moves only when the world steps: worked out once a step, however often
  // it is asked for (the sensor, the controllers, the rows, the checks).
  if (chassis_.step != world_.steps()) {
    chassis_.X_W_C = link_transform(0);
    const Eigen::Isometry3d& X = chassis_.X_W_C;
    chassis_.pose = {X.translation().x(), X.translation().y(), std::atan2(X.linear()(1, 0), X.linear()(0, 0))};
    chassis_.step = world_.steps();
  }
  return chassis_;
}

Eigen::Isometry3d DiffDriveRobot::chassis_transform() const { return chassis().X_W_C; }

controllers::Pose2 DiffDriveRobot::pose() const { return chassis().pose; }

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
    const Eigen::Vector3d axle_W = X_W_C.linear() * axle_C_[static_cast<std::size_t>(side)] * spin_sign_[side];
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
  const LinkFrames& f = frames_[static_cast<std::size_t>(link_index)];
  return world_.contacts().contact_of(colliders_[static_cast<std::size_t>(f.collider)].get(), link_index);
}

double DiffDriveRobot::joint_offset_error_m() const {
  // Checked every step: in Bullet's own arithmetic.
  const btTransform& X_W_B0 = colliders_[0]->getWorldTransform();
  double worst = 0.0;
  for (const LinkFrames& f : frames_) {
    if (f.bullet_link < 0) continue;  // part of the base
    const btTransform& X_W_Bi = colliders_[static_cast<std::size_t>(f.collider)]->getWorldTransform();
    worst = std::max(worst, static_cast<double>((X_W_B0 * f.pivot_in_parent_B - X_W_Bi * -f.pivot_to_com_B).length()));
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
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    if (frames_[i].bullet_link < 0) continue;  // part of the base: no joint speed
    const double speed = body_->getJointVel(frames_[i].bullet_link);
    if (!std::isfinite(speed)) return report("non-finite joint speed");
    if (std::abs(speed) >= clamp_radps) {
      return report("joint '" + description_.links[i].joint_name + "' running away at " + std::to_string(speed) +
                    " rad/s");
    }
  }
  if (w.norm() > kMaxBodyRateRadps) return report("chassis spinning at " + std::to_string(w.norm()) + " rad/s");
  if (v.norm() > max_speed_mps)
    return report("chassis speed " + std::to_string(v.norm()) + " m/s above physics.max_speed_mps");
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
