#include "sim/robot/robot_description.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <fstream>
#include <mutex>
#include <sstream>

#include "sim/scenario/scenario_error.hpp"

namespace protean::sim {

namespace {

[[noreturn]] void fail(const std::string& origin, std::string expected, std::string found) {
  throw scenario::ScenarioError({origin, 0, 0}, "robot.urdf", std::move(expected), std::move(found));
}

/// Collects urdfdom's console messages while it parses, instead of printing them.
class CapturingOutputHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

LinkDescription describe_link(const urdf::Link& link, const std::string& origin) {
  LinkDescription d;
  d.name = link.name;
  if (!link.inertial || !(link.inertial->mass > 0.0) || !std::isfinite(link.inertial->mass)) {
    fail(origin, "an <inertial> with a positive mass for link '" + link.name + "'", "none");
  }
  d.mass_kg = link.inertial->mass;
  d.X_LI = to_isometry(link.inertial->origin);
  const auto& in = *link.inertial;
  d.inertia_I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(d.inertia_I);
  if (!d.inertia_I.allFinite() || eigen.eigenvalues().minCoeff() <= 0.0) {
    fail(origin, "a positive-definite inertia for link '" + link.name + "'", "one that is not");
  }
  for (const auto& collision : link.collision_array) {
    if (!collision || !collision->geometry) continue;
    ShapeDescription shape;
    shape.X_LS = to_isometry(collision->origin);
    switch (collision->geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& box = dynamic_cast<const urdf::Box&>(*collision->geometry);
        shape.kind = ShapeDescription::Kind::box;
        shape.box_size_m = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
        if (!(shape.box_size_m.minCoeff() > 0.0)) fail(origin, "positive box sizes on link '" + link.name + "'", "a size <= 0");
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = dynamic_cast<const urdf::Cylinder&>(*collision->geometry);
        shape.kind = ShapeDescription::Kind::cylinder;
        shape.radius_m = cylinder.radius;
        shape.length_m = cylinder.length;
        if (!(shape.radius_m > 0.0 && shape.length_m > 0.0)) {
          fail(origin, "a positive cylinder radius and length on link '" + link.name + "'", "a value <= 0");
        }
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& sphere = dynamic_cast<const urdf::Sphere&>(*collision->geometry);
        shape.kind = ShapeDescription::Kind::sphere;
        shape.radius_m = sphere.radius;
        if (!(shape.radius_m > 0.0)) fail(origin, "a positive sphere radius on link '" + link.name + "'", "a radius <= 0");
        break;
      }
      default:
        fail(origin, "box, cylinder or sphere collision geometry on link '" + link.name + "'", "a mesh or other geometry");
    }
    d.shapes.push_back(shape);
  }
  return d;
}

const ShapeDescription* first_shape(const LinkDescription& link, ShapeDescription::Kind kind) {
  for (const auto& shape : link.shapes) {
    if (shape.kind == kind) return &shape;
  }
  return nullptr;
}

void apply_overrides(RobotDescription& robot, const RobotConfig& config, const std::string& origin) {
  LinkDescription& chassis = robot.links[0];
  if (config.chassis_mass_kg) {
    chassis.inertia_I *= *config.chassis_mass_kg / chassis.mass_kg;
    chassis.mass_kg = *config.chassis_mass_kg;
  }
  chassis.X_LI.translation() += config.chassis_com_offset_m;
  if (config.wheel_radius_m) {
    const double scale = *config.wheel_radius_m / robot.wheel_radius_m;
    for (const int index : {robot.left_wheel, robot.right_wheel}) {
      LinkDescription& wheel = robot.links[index];
      for (auto& shape : wheel.shapes) {
        if (shape.kind == ShapeDescription::Kind::cylinder) shape.radius_m *= scale;
      }
      wheel.inertia_I *= scale * scale;
      // Keep the ride height: the axle rises by as much as the radius grows.
      wheel.X_CJ.translation().z() += *config.wheel_radius_m - robot.wheel_radius_m;
    }
    robot.wheel_radius_m = *config.wheel_radius_m;
  }
  if (config.motor.torque_limit_nm) robot.torque_limit_nm = *config.motor.torque_limit_nm;
  if (config.motor.max_wheel_speed_radps) robot.max_wheel_speed_radps = *config.motor.max_wheel_speed_radps;
  if (!(robot.torque_limit_nm > 0.0)) {
    fail(origin, "a wheel joint <limit effort> > 0, or robot.motor.torque_limit_nm", "none");
  }
  if (!(robot.max_wheel_speed_radps > 0.0)) {
    fail(origin, "a wheel joint <limit velocity> > 0, or robot.motor.max_wheel_speed_radps", "none");
  }
}

}  // namespace

double RobotDescription::total_mass_kg() const {
  double mass = 0.0;
  for (const auto& link : links) mass += link.mass_kg;
  return mass;
}

RobotDescription parse_robot_description(const std::string& urdf_xml, const std::string& origin,
                                         const RobotConfig& config) {
  urdf::ModelInterfaceSharedPtr model;
  {
    // console_bridge's handler is process-wide: one parse at a time.
    static std::mutex mutex;
    const std::lock_guard lock(mutex);
    CapturingOutputHandler handler;
    console_bridge::useOutputHandler(&handler);
    model = urdf::parseURDF(urdf_xml);
    console_bridge::restorePreviousOutputHandler();
    if (!model) fail(origin, "a valid URDF robot", "a parse error (" + (handler.messages.empty() ? "unknown" : handler.messages) + ")");
  }
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) fail(origin, "a URDF with a root link", "none");

  RobotDescription robot;
  robot.name = model->getName();
  robot.links.push_back(describe_link(*root, origin));
  robot.links[0].role = LinkRole::chassis;
  if (robot.links[0].shapes.empty()) fail(origin, "collision geometry on the chassis link '" + root->name + "'", "none");

  std::vector<int> wheels;
  for (const auto& child : root->child_links) {
    if (!child->child_links.empty()) {
      fail(origin, "wheels and casters attached directly to the chassis", "link '" + child->child_links.front()->name +
                                                                              "' attached to '" + child->name + "'");
    }
    LinkDescription link = describe_link(*child, origin);
    const auto& joint = *child->parent_joint;
    link.joint_name = joint.name;
    link.X_CJ = to_isometry(joint.parent_to_joint_origin_transform);
    if (joint.type == urdf::Joint::CONTINUOUS || joint.type == urdf::Joint::REVOLUTE) {
      link.revolute = true;
      link.axis_L = Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
      if (!(link.axis_L.norm() > 0.0)) fail(origin, "a non-zero axis on joint '" + joint.name + "'", "zero");
      link.axis_L.normalize();
      if (!first_shape(link, ShapeDescription::Kind::cylinder)) {
        fail(origin, "a cylinder collision on wheel link '" + link.name + "'", "none");
      }
      if (joint.limits) {
        robot.torque_limit_nm = joint.limits->effort;
        robot.max_wheel_speed_radps = joint.limits->velocity;
      }
      wheels.push_back(static_cast<int>(robot.links.size()));
    } else if (joint.type == urdf::Joint::FIXED) {
      if (first_shape(link, ShapeDescription::Kind::sphere)) link.role = LinkRole::caster;
    } else {
      fail(origin, "continuous wheel joints and fixed caster joints", "joint '" + joint.name + "' of another type");
    }
    robot.links.push_back(std::move(link));
  }
  if (wheels.size() != 2) {
    fail(origin, "exactly two driven wheels (continuous joints)", std::to_string(wheels.size()));
  }
  // The left wheel is the one on the chassis' +y side.
  const bool first_is_left = robot.links[wheels[0]].X_CJ.translation().y() > robot.links[wheels[1]].X_CJ.translation().y();
  robot.left_wheel = first_is_left ? wheels[0] : wheels[1];
  robot.right_wheel = first_is_left ? wheels[1] : wheels[0];
  robot.links[robot.left_wheel].role = LinkRole::left_wheel;
  robot.links[robot.right_wheel].role = LinkRole::right_wheel;

  const LinkDescription& left = robot.links[robot.left_wheel];
  const LinkDescription& right = robot.links[robot.right_wheel];
  for (const LinkDescription* wheel : {&left, &right}) {
    const Eigen::Vector3d axis_C = wheel->X_CJ.linear() * wheel->axis_L;
    if (std::abs(axis_C.y()) < 0.999) {
      fail(origin, "wheel axles along the chassis y axis", "joint '" + wheel->joint_name + "' axis elsewhere");
    }
  }
  robot.wheel_radius_m = first_shape(left, ShapeDescription::Kind::cylinder)->radius_m;
  const double right_radius = first_shape(right, ShapeDescription::Kind::cylinder)->radius_m;
  if (std::abs(robot.wheel_radius_m - right_radius) > 1e-9) {
    fail(origin, "two wheels of the same radius", std::to_string(robot.wheel_radius_m) + " and " + std::to_string(right_radius));
  }
  robot.track_width_m = std::abs(left.X_CJ.translation().y() - right.X_CJ.translation().y());
  apply_overrides(robot, config, origin);
  return robot;
}

RobotDescription load_robot_description(const RobotConfig& config) {
  std::ifstream in(config.urdf_file);
  if (!in) fail(config.urdf_file, "a readable URDF file", "no such file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_robot_description(text.str(), config.urdf_file, config);
}

}  // namespace protean::sim
