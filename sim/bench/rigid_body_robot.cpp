#include "sim/bench/rigid_body_robot.hpp"

#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletDynamics/ConstraintSolver/btFixedConstraint.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <memory>

#include "controllers/core/angles.hpp"
#include "sim/robot/collision_shape.hpp"
#include "sim/robot/link_friction.hpp"
#include "sim/robot/mass_properties.hpp"
#include "sim/robot/robot_description.hpp"
#include "sim/robot/wheel_gains.hpp"
#include "sim/world/bullet_convert.hpp"
#include "sim/world/collision_groups.hpp"
#include "sim/world/obstacle_shapes.hpp"
#include "sim/world/workspace_walls.hpp"

namespace protean::sim::bench {

namespace {

/// A Bullet world of plain rigid bodies and everything its objects point into.
struct RigidWorld {
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<ObstacleShape> obstacle_shapes;
  std::vector<std::unique_ptr<btCollisionObject>> scenery;
  std::vector<std::unique_ptr<btRigidBody>> bodies;  ///< the robot's links, in description order
  std::vector<std::unique_ptr<btTypedConstraint>> joints;

  ~RigidWorld() {
    for (auto& joint : joints) world.removeConstraint(joint.get());
    for (auto& body : bodies) world.removeRigidBody(body.get());
    for (auto& object : scenery) world.removeCollisionObject(object.get());
  }
};

void add_scenery(RigidWorld& w, const Scenario& scenario) {
  w.shapes.push_back(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0));
  auto ground = std::make_unique<btCollisionObject>();
  ground->setCollisionShape(w.shapes.back().get());
  ground->setFriction(scenario.ground.friction);  // friction patches are not modelled here
  ground->setRollingFriction(scenario.ground.rolling_friction);
  w.world.addCollisionObject(ground.get(), kGroupGround, kMaskGround);
  w.scenery.push_back(std::move(ground));
  const std::vector<ObstacleConfig> obstacles = solid_obstacles(scenario.workspace, scenario.obstacles);
  w.obstacle_shapes.reserve(obstacles.size());
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    w.obstacle_shapes.push_back(build_obstacle_shape(obstacles[i], i));
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(w.obstacle_shapes.back().shape.get());
    object->setWorldTransform(w.obstacle_shapes.back().transform);
    object->setFriction(kObstacleFriction);
    w.world.addCollisionObject(object.get(), kGroupObstacle, kMaskObstacle);
    w.scenery.push_back(std::move(object));
  }
}

/// A caster as a ball on a point joint: its own ball, or for another shape (a skid) a
/// ball of kCasterBallRadiusM touching the ground where the shape's lowest point is. A
/// light link fixed on a stiff joint makes Gauss-Seidel converge slowly (burger_bot's
/// 5 g skid let the chassis sag onto the ground), and a ball that rolls is what a caster
/// is for.
struct CasterBall {
  Eigen::Vector3d centre_L{0, 0, 0};  ///< in the caster's link frame
  double radius_m = 0.0;
};
constexpr double kCasterBallRadiusM = 0.01;

CasterBall caster_ball(const LinkDescription& link) {
  const ShapeDescription& shape = link.shapes.front();
  if (shape.kind == ShapeDescription::Kind::sphere) return {shape.X_LS.translation(), shape.radius_m};
  const Eigen::Isometry3d X_C_S = link.X_CJ * shape.X_LS;
  const Eigen::Vector3d centre_C(X_C_S.translation().x(), X_C_S.translation().y(),
                                 lowest_point_z(shape, X_C_S) + kCasterBallRadiusM);
  return {link.X_CJ.inverse() * centre_C, kCasterBallRadiusM};
}

}  // namespace

RigidBodyRobotResult run_rigid_body_robot(const Scenario& scenario, const std::vector<WheelTargets>& targets,
                                          std::int64_t targets_hz, std::int64_t physics_hz) {
  const double dt_s = 1.0 / static_cast<double>(physics_hz);
  const RobotDescription robot = load_robot_description(scenario.robot);
  const RobotConfig& config = scenario.robot;
  RigidWorld w;
  w.world.setGravity(btVector3(0, 0, -scenario.physics.gravity_mps2));
  btContactSolverInfo& info = w.world.getSolverInfo();
  info.m_numIterations = static_cast<int>(scenario.physics.solver_iterations);
  info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
  add_scenery(w, scenario);

  // Each link a rigid body in its principal frame B (X_LB in its link frame L), placed
  // with the wheels at zero angle and the lowest point 0.5 mm above the floor.
  Eigen::Isometry3d X_W_C = Eigen::Isometry3d::Identity();
  X_W_C.translation() =
      Eigen::Vector3d(config.start_position_m.x(), config.start_position_m.y(), -lowest_point_z(robot) + 0.0005);
  X_W_C.linear() =
      Eigen::AngleAxisd(controllers::deg_to_rad(config.start_yaw_deg), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::vector<Eigen::Isometry3d> X_LB(robot.links.size());
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    const LinkDescription& link = robot.links[i];
    const PrincipalFrame frame = principal_frame(link.X_LI, link.inertia_I);
    X_LB[i] = frame.X_FB;
    auto compound = std::make_unique<btCompoundShape>();
    if (link.role == LinkRole::caster && !link.revolute && !link.shapes.empty()) {
      const CasterBall ball = caster_ball(link);
      w.shapes.push_back(std::make_unique<btSphereShape>(ball.radius_m));
      Eigen::Isometry3d X_B_ball = Eigen::Isometry3d::Identity();
      X_B_ball.translation() = X_LB[i].inverse() * ball.centre_L;
      compound->addChildShape(to_bt(X_B_ball), w.shapes.back().get());
    } else {
      for (const auto& shape : link.shapes) {
        w.shapes.push_back(make_collision_shape(shape));
        compound->addChildShape(to_bt(X_LB[i].inverse() * shape.X_LS), w.shapes.back().get());
      }
    }
    btRigidBody::btRigidBodyConstructionInfo body_info(link.mass_kg, nullptr, compound.get(),
                                                       to_bt(frame.inertia_diagonal));
    w.shapes.push_back(std::move(compound));
    auto body = std::make_unique<btRigidBody>(body_info);
    const Eigen::Isometry3d X_C_L = i == 0 ? Eigen::Isometry3d::Identity() : link.X_CJ;
    body->setWorldTransform(to_bt(X_W_C * X_C_L * X_LB[i]));
    body->setActivationState(DISABLE_DEACTIVATION);
    body->setRestitution(0.0);
    set_link_friction(*body, link, X_LB[i], config);
    w.world.addRigidBody(body.get(), kGroupRobot, kMaskRobot);
    w.bodies.push_back(std::move(body));
  }

  // Joints to the chassis: hinges for the wheels, a point joint for a caster's ball,
  // fixed for anything else.
  btRigidBody& chassis = *w.bodies[0];
  const Eigen::Isometry3d X_B0_C = X_LB[0].inverse();
  for (std::size_t i = 1; i < robot.links.size(); ++i) {
    const LinkDescription& link = robot.links[i];
    btRigidBody& body = *w.bodies[i];
    const Eigen::Isometry3d X_Bi_L = X_LB[i].inverse();
    std::unique_ptr<btTypedConstraint> joint;
    if (link.revolute) {
      joint = std::make_unique<btHingeConstraint>(
          chassis, body, to_bt(Eigen::Vector3d(X_B0_C * link.X_CJ.translation())),
          to_bt(Eigen::Vector3d(X_Bi_L.translation())),
          to_bt(Eigen::Vector3d(X_B0_C.linear() * link.X_CJ.linear() * link.axis_L)),
          to_bt(Eigen::Vector3d(X_Bi_L.linear() * link.axis_L)));
    } else if (link.role == LinkRole::caster && !link.shapes.empty()) {
      const Eigen::Vector3d ball_L = caster_ball(link).centre_L;
      joint = std::make_unique<btPoint2PointConstraint>(
          chassis, body, to_bt(Eigen::Vector3d(X_B0_C * link.X_CJ * ball_L)), to_bt(Eigen::Vector3d(X_Bi_L * ball_L)));
    } else {
      joint = std::make_unique<btFixedConstraint>(chassis, body, to_bt(X_B0_C * link.X_CJ * X_LB[i]),
                                                  btTransform::getIdentity());
    }
    w.world.addConstraint(joint.get(), true);
    w.joints.push_back(std::move(joint));
  }

  const MotorGains gains = design_wheel_gains(robot, config, dt_s);
  std::array<WheelMotor, 2> motors{WheelMotor(wheel_motor_config(robot, gains)),
                                   WheelMotor(wheel_motor_config(robot, gains))};
  const std::array<int, 2> wheel_index{robot.left_wheel, robot.right_wheel};
  std::array<btVector3, 2> forward_axle_B0;  // the wheel's axis that turns it forward, in the chassis body frame
  for (int side = 0; side < 2; ++side) {
    const LinkDescription& link = robot.links[wheel_index[side]];
    const Eigen::Vector3d axis_C = link.X_CJ.linear() * link.axis_L;
    forward_axle_B0[side] =
        to_bt(Eigen::Vector3d(X_B0_C.linear() * (axis_C.y() >= 0 ? axis_C : Eigen::Vector3d(-axis_C))));
  }

  RigidBodyRobotResult result;
  result.physics_hz = physics_hz;
  const auto steps = static_cast<std::int64_t>(targets.size()) * physics_hz / targets_hz;
  // The path of the point midway between the wheels, sampled at 20 Hz like a run's.
  const Eigen::Vector3d axle_mid_B0 =
      X_B0_C * Eigen::Vector3d(0.5 * (robot.links[robot.left_wheel].X_CJ.translation() +
                                      robot.links[robot.right_wheel].X_CJ.translation()));
  const std::int64_t sample_every = std::max<std::int64_t>(1, physics_hz / 20);
  auto axle_mid_W = [&] { return from_bt(chassis.getWorldTransform() * to_bt(axle_mid_B0)); };
  Eigen::Vector3d last_m = axle_mid_W();
  const auto start = std::chrono::steady_clock::now();
  for (std::int64_t n = 0; n < steps; ++n) {
    const WheelTargets& target = targets[static_cast<std::size_t>(n * targets_hz / physics_hz)];
    motors[0].set_target(target.left_radps);
    motors[1].set_target(target.right_radps);
    const btMatrix3x3& R_W_B0 = chassis.getWorldTransform().getBasis();
    for (int side = 0; side < 2; ++side) {
      btRigidBody& wheel = *w.bodies[static_cast<std::size_t>(wheel_index[side])];
      const btVector3 axle_W = R_W_B0 * forward_axle_B0[side];
      const double speed_radps = (wheel.getAngularVelocity() - chassis.getAngularVelocity()).dot(axle_W);
      const btVector3 torque_W = axle_W * motors[side].torque(speed_radps, dt_s);
      wheel.applyTorque(torque_W);
      chassis.applyTorque(-torque_W);
    }
    w.world.stepSimulation(dt_s, 0, dt_s);
    if ((n + 1) % sample_every == 0) {
      const Eigen::Vector3d now_m = axle_mid_W();
      result.path_m += (now_m - last_m).head<2>().norm();
      last_m = now_m;
    }
  }
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.steps = steps;
  result.sim_time_s = static_cast<double>(steps) * dt_s;
  return result;
}

}  // namespace protean::sim::bench
