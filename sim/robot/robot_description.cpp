#include "sim/robot/robot_description.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "sim/robot/mass_properties.hpp"
#include "sim/robot/mesh_uri.hpp"
#include "sim/text/scenario_error.hpp"
#include "sim/world/mesh_loader.hpp"

namespace protean::sim {

namespace {

/// A link whose lowest point is this near the wheels' ground line is a caster (m):
/// TurtleBot3's skid sits 1.5 mm above it, its base box 8.5 mm.
constexpr double kCasterReachM = 0.005;
/// A wheel axle is along the chassis y axis when the cosine of the angle between them
/// is at least this (TurtleBot3's `rpy="-1.57 0 0"` is 0.9999997).
constexpr double kAxleAlignment = 0.99;
/// A massless caster (a collision shape only) is given this mass, a 1 cm solid sphere's
/// inertia, so that Bullet can carry it as a link of its own (kg).
constexpr double kMasslessCasterKg = 1e-3;

[[noreturn]] void fail(const std::string& origin, std::string expected, std::string found) {
  throw sim::ScenarioError({origin, 0, 0}, "robot.urdf", std::move(expected), std::move(found));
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

std::string joint_type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

bool turns(const urdf::Joint& joint) {
  return joint.type == urdf::Joint::CONTINUOUS || joint.type == urdf::Joint::REVOLUTE;
}

std::string join(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + item;
  return text.empty() ? "none" : text;
}

struct ParseContext {
  std::string origin;
  std::filesystem::path urdf_dir;
  const RobotConfig& config;
  std::map<const urdf::Link*, std::vector<ShapeDescription>> shapes;  ///< each link's, read once
};

std::vector<ShapeDescription> read_shapes(const urdf::Link& link, ParseContext& context) {
  if (const auto it = context.shapes.find(&link); it != context.shapes.end()) return it->second;
  std::vector<ShapeDescription>& shapes = context.shapes[&link];
  const std::string& origin = context.origin;
  for (const auto& collision : link.collision_array) {
    if (!collision || !collision->geometry) continue;
    ShapeDescription shape;
    shape.X_LS = to_isometry(collision->origin);
    switch (collision->geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& box = dynamic_cast<const urdf::Box&>(*collision->geometry);
        shape.kind = ShapeDescription::Kind::box;
        shape.box_size_m = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
        if (!(shape.box_size_m.minCoeff() > 0.0))
          fail(origin, "positive box sizes on link '" + link.name + "'", "a size <= 0");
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
        if (!(shape.radius_m > 0.0))
          fail(origin, "a positive sphere radius on link '" + link.name + "'", "a radius <= 0");
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& mesh = dynamic_cast<const urdf::Mesh&>(*collision->geometry);
        const auto file = resolve_mesh_uri(mesh.filename, context.urdf_dir, context.config.package_paths);
        if (!file) {
          fail(origin, "the collision mesh '" + mesh.filename + "' of link '" + link.name + "'",
               "no such file (package:// URIs are looked up in robot.package_paths: " +
                   join(context.config.package_paths) + ")");
        }
        const TriangleMesh loaded = load_mesh_file(*file, 1.0, "robot.urdf: link '" + link.name + "' collision mesh");
        const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
        if (!(scale.minCoeff() > 0.0))
          fail(origin, "a positive mesh scale on link '" + link.name + "'", "a scale <= 0");
        shape.kind = ShapeDescription::Kind::mesh;
        for (const auto& v : loaded.vertices_m) shape.vertices_m.push_back(v.cwiseProduct(scale));
        shape.triangles = loaded.triangles;
        break;
      }
      default:
        fail(origin, "box, cylinder, sphere or mesh collision geometry on link '" + link.name + "'",
             "another geometry");
    }
    shapes.push_back(std::move(shape));
  }
  return shapes;
}

/// The link's inertial, or nothing for a massless frame. Negative or non-finite masses
/// and inertias that are not positive semi-definite are refused.
std::optional<MassPart> read_mass(const urdf::Link& link, const Eigen::Isometry3d& X_GL, const std::string& origin) {
  if (!link.inertial) return std::nullopt;
  const auto& in = *link.inertial;
  if (!std::isfinite(in.mass) || in.mass < 0.0) {
    fail(origin, "a positive mass for link '" + link.name + "' (or no <inertial>, for a massless frame)",
         std::to_string(in.mass));
  }
  if (in.mass == 0.0) return std::nullopt;
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(I);
  if (!I.allFinite() || eigen.eigenvalues().minCoeff() < -1e-12 * std::max(1e-30, I.trace())) {
    fail(origin, "a positive semi-definite inertia for link '" + link.name + "'", "one that is not");
  }
  const Eigen::Isometry3d X_GI = X_GL * to_isometry(in.origin);
  return MassPart{in.mass, X_GI.translation(), X_GI.linear() * I * X_GI.linear().transpose()};
}

/// A rigid group of URDF links: one link of the multibody.
struct Group {
  const urdf::Link* link = nullptr;                                      ///< the group's own link (its frame)
  std::vector<std::pair<const urdf::Link*, Eigen::Isometry3d>> members;  ///< with X_group_member
};

/// Mass properties and shapes of a group, in the group link's frame. A group of one
/// massive link keeps that link's inertial frame as given.
LinkDescription describe_group(const Group& group, ParseContext& context) {
  LinkDescription d;
  d.name = group.link->name;
  std::vector<MassPart> parts;
  const urdf::Link* single = nullptr;
  for (const auto& [link, X_GL] : group.members) {
    d.merged_links.push_back(link->name);
    for (auto shape : read_shapes(*link, context)) {
      shape.X_LS = X_GL * shape.X_LS;
      d.shapes.push_back(std::move(shape));
    }
    if (auto part = read_mass(*link, X_GL, context.origin)) {
      parts.push_back(*part);
      single = link;
    }
  }
  if (parts.size() == 1 && single == group.link) {
    const auto& in = *single->inertial;
    d.mass_kg = in.mass;
    d.X_LI = to_isometry(in.origin);
    d.inertia_I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  } else if (!parts.empty()) {
    const MassPart whole = combine_mass(parts);
    d.mass_kg = whole.mass_kg;
    d.inertia_I = whole.inertia;
    d.X_LI = Eigen::Isometry3d::Identity();
    d.X_LI.translation() = whole.com_m;
  }
  return d;
}

void require_rigid_body(const LinkDescription& link, const std::string& what, const std::string& origin) {
  if (!(link.mass_kg > 0.0)) {
    fail(origin, "a positive mass for link '" + link.name + "' (" + what + ": links " + join(link.merged_links) + ")",
         "no mass");
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(link.inertia_I);
  if (!link.inertia_I.allFinite() || eigen.eigenvalues().minCoeff() <= 0.0) {
    fail(origin, "a positive-definite inertia for link '" + link.name + "' (" + what + ")", "one that is not");
  }
}

const ShapeDescription* rolling_shape(const LinkDescription& link) {
  for (const auto& shape : link.shapes) {
    if (shape.kind == ShapeDescription::Kind::cylinder || shape.kind == ShapeDescription::Kind::sphere) return &shape;
  }
  return nullptr;
}

/// A wheel's inertia made symmetric about its axle when the URDF's is not quite (its
/// products of inertia are a CAD export's rounding): the axle moment is kept, the other
/// two averaged, so that the axle is a principal axis as Bullet's wheel friction needs.
void make_axle_principal(LinkDescription& wheel, std::vector<std::string>& notes) {
  const Eigen::Vector3d a = (wheel.X_LI.linear().transpose() * wheel.axis_L).normalized();
  const Eigen::Vector3d Ia = wheel.inertia_I * a;
  const double axle = a.dot(Ia);
  if ((Ia - axle * a).norm() <= 1e-9 * std::abs(axle)) return;
  const double across = 0.5 * (wheel.inertia_I.trace() - axle);
  wheel.inertia_I = axle * a * a.transpose() + across * (Eigen::Matrix3d::Identity() - a * a.transpose());
  notes.push_back("the inertia of wheel link '" + wheel.name +
                  "' was made symmetric about its axle (its axle moment kept)");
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
        if (shape.kind == ShapeDescription::Kind::cylinder || shape.kind == ShapeDescription::Kind::sphere) {
          shape.radius_m *= scale;
        }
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

/// Every link's frame in the root's at zero joint angles, and the joints that move.
struct TreeWalk {
  std::map<const urdf::Link*, Eigen::Isometry3d> X_CL;
  std::vector<const urdf::Joint*> moving;            ///< every non-fixed joint, in tree order
  std::map<const urdf::Joint*, bool> on_rigid_part;  ///< its parent link has only fixed joints above it
};

void walk(const urdf::Link& link, const Eigen::Isometry3d& X_CL, bool rigid, TreeWalk& tree,
          const std::string& origin) {
  tree.X_CL[&link] = X_CL;
  for (const auto& child : link.child_links) {
    const urdf::Joint& joint = *child->parent_joint;
    if (joint.type == urdf::Joint::FLOATING || joint.type == urdf::Joint::PLANAR) {
      fail(origin, "fixed, continuous, revolute or prismatic joints",
           "joint '" + joint.name + "' of type " + joint_type_name(joint.type));
    }
    const bool fixed = joint.type == urdf::Joint::FIXED;
    if (!fixed) {
      tree.moving.push_back(&joint);
      tree.on_rigid_part[&joint] = rigid;
    }
    walk(*child, X_CL * to_isometry(joint.parent_to_joint_origin_transform), rigid && fixed, tree, origin);
  }
}

Eigen::Vector3d axis_in_chassis(const urdf::Joint& joint, const TreeWalk& tree, const urdf::ModelInterface& model) {
  const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
  const auto child = model.getLink(joint.child_link_name);
  return tree.X_CL.at(child.get()).linear() * axis.normalized();
}

/// The two driven wheel joints: the ones the scenario names, else the turning joints on
/// the rigid part whose axles lie along the chassis y axis (narrowed, when there are more
/// than two, to those whose link can roll: a cylinder or sphere collision).
std::array<const urdf::Joint*, 2> find_wheels(const urdf::ModelInterface& model, const TreeWalk& tree,
                                              const RobotConfig& config, const std::string& origin) {
  std::vector<std::string> all_joints;
  for (const auto& [name, joint] : model.joints_)
    all_joints.push_back(name + " (" + joint_type_name(joint->type) + ")");
  if (config.left_wheel_joint.empty() != config.right_wheel_joint.empty()) {
    fail(origin, "both robot.left_wheel_joint and robot.right_wheel_joint, or neither", "only one");
  }
  if (!config.left_wheel_joint.empty()) {
    std::array<const urdf::Joint*, 2> named{};
    const std::array<std::string, 2> names{config.left_wheel_joint, config.right_wheel_joint};
    for (int side = 0; side < 2; ++side) {
      const auto joint = model.getJoint(names[side]);
      const std::string key = side == 0 ? "robot.left_wheel_joint" : "robot.right_wheel_joint";
      if (!joint) fail(origin, "a joint named '" + names[side] + "' (" + key + ")", "joints " + join(all_joints));
      if (!turns(*joint)) {
        fail(origin, "a continuous or revolute joint for " + key,
             "'" + names[side] + "' is " + joint_type_name(joint->type));
      }
      if (!tree.on_rigid_part.at(joint.get())) {
        fail(origin, "a wheel joint on the chassis (" + key + ")",
             "'" + names[side] + "' hangs below another moving joint");
      }
      named[side] = joint.get();
    }
    if (named[0] == named[1]) fail(origin, "two different wheel joints", "'" + names[0] + "' twice");
    return named;
  }
  std::vector<const urdf::Joint*> candidates;
  for (const urdf::Joint* joint : tree.moving) {
    if (!turns(*joint) || !tree.on_rigid_part.at(joint)) continue;
    if (!(Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z).norm() > 0.0)) {
      fail(origin, "a non-zero axis on joint '" + joint->name + "'", "zero");
    }
    if (std::abs(axis_in_chassis(*joint, tree, model).y()) >= kAxleAlignment) candidates.push_back(joint);
  }
  if (candidates.size() > 2) {
    std::vector<const urdf::Joint*> rolling;
    for (const urdf::Joint* joint : candidates) {
      const auto link = model.getLink(joint->child_link_name);
      for (const auto& c : link->collision_array) {
        if (c && c->geometry &&
            (c->geometry->type == urdf::Geometry::CYLINDER || c->geometry->type == urdf::Geometry::SPHERE)) {
          rolling.push_back(joint);
          break;
        }
      }
    }
    if (rolling.size() == 2) candidates = rolling;
  }
  if (candidates.size() != 2) {
    std::vector<std::string> names;
    for (const urdf::Joint* joint : candidates) names.push_back(joint->name);
    fail(origin,
         "exactly two driven wheels (continuous or revolute joints on the chassis, axles along its y axis), or "
         "robot.left_wheel_joint and robot.right_wheel_joint naming them",
         std::to_string(candidates.size()) + (candidates.empty() ? "" : " (" + join(names) + ")") + "; joints " +
             join(all_joints));
  }
  // The left wheel is the one on the chassis' +y side.
  const auto y_of = [&](const urdf::Joint* joint) {
    return tree.X_CL.at(model.getLink(joint->child_link_name).get()).translation().y();
  };
  if (y_of(candidates[0]) > y_of(candidates[1])) return {candidates[0], candidates[1]};
  return {candidates[1], candidates[0]};
}

/// The links of the subtree below `link` (itself included) with their frames in its frame.
void collect_subtree(const urdf::Link& link, const Eigen::Isometry3d& X_GL, Group& group) {
  group.members.emplace_back(&link, X_GL);
  for (const auto& child : link.child_links) {
    collect_subtree(*child, X_GL * to_isometry(child->parent_joint->parent_to_joint_origin_transform), group);
  }
}

double group_lowest_z(const LinkDescription& link, const Eigen::Isometry3d& X_CL) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& shape : link.shapes) lowest = std::min(lowest, lowest_point_z(shape, X_CL * shape.X_LS));
  return lowest;
}

}  // namespace

double lowest_point_z(const ShapeDescription& shape, const Eigen::Isometry3d& X_CS) {
  double z = X_CS.translation().z();
  switch (shape.kind) {
    case ShapeDescription::Kind::sphere:
      return z - shape.radius_m;
    case ShapeDescription::Kind::cylinder: {
      // Lowest point of a cylinder: its axis tilt decides between rim and end cap.
      const Eigen::Vector3d axis = X_CS.linear().col(2);
      const double radial = std::sqrt(std::max(0.0, 1.0 - axis.z() * axis.z()));
      return z - shape.radius_m * radial - 0.5 * shape.length_m * std::abs(axis.z());
    }
    case ShapeDescription::Kind::box: {
      const Eigen::Vector3d half = 0.5 * shape.box_size_m;
      const Eigen::Matrix3d& R = X_CS.linear();
      return z - std::abs(R(2, 0)) * half.x() - std::abs(R(2, 1)) * half.y() - std::abs(R(2, 2)) * half.z();
    }
    case ShapeDescription::Kind::mesh: {
      double lowest = std::numeric_limits<double>::infinity();
      for (const auto& v : shape.vertices_m) lowest = std::min(lowest, (X_CS * v).z());
      return lowest;
    }
  }
  return z;
}

double LinkDescription::axle_inertia_kgm2() const {
  const Eigen::Vector3d a = axis_L.normalized();
  const Eigen::Matrix3d I_L = X_LI.linear() * inertia_I * X_LI.linear().transpose();
  const Eigen::Vector3d c = X_LI.translation();
  return a.dot(I_L * a) + mass_kg * c.cross(a).squaredNorm();
}

double RobotDescription::total_mass_kg() const {
  double mass = 0.0;
  for (const auto& link : links) mass += link.mass_kg;
  return mass;
}

controllers::BodyFootprint RobotDescription::footprint() const {
  double front = -std::numeric_limits<double>::infinity();
  double back = front;
  double side = front;
  const auto extend = [&](const Eigen::Vector3d& p, double pad_m) {
    front = std::max(front, p.x() + pad_m);
    back = std::max(back, pad_m - p.x());
    side = std::max(side, std::abs(p.y()) + pad_m);
  };
  for (std::size_t i = 0; i < links.size(); ++i) {
    const Eigen::Isometry3d X_CL = i == 0 ? Eigen::Isometry3d::Identity() : links[i].X_CJ;
    for (const auto& shape : links[i].shapes) {
      const Eigen::Isometry3d X = X_CL * shape.X_LS;
      if (shape.kind == ShapeDescription::Kind::sphere) {
        extend(X.translation(), shape.radius_m);
      } else if (shape.kind == ShapeDescription::Kind::mesh) {
        for (const auto& v : shape.vertices_m) extend(X * v, 0.0);
      } else {
        // The corners of the shape's box (a cylinder's bounding box contains it).
        const Eigen::Vector3d half = shape.kind == ShapeDescription::Kind::box
                                         ? Eigen::Vector3d(0.5 * shape.box_size_m)
                                         : Eigen::Vector3d(shape.radius_m, shape.radius_m, 0.5 * shape.length_m);
        for (int k = 0; k < 8; ++k) {
          extend(X * Eigen::Vector3d((k & 1 ? 1 : -1) * half.x(), (k & 2 ? 1 : -1) * half.y(),
                                     (k & 4 ? 1 : -1) * half.z()),
                 0.0);
        }
      }
    }
  }
  controllers::BodyFootprint footprint;
  footprint.front_m = front;
  footprint.back_m = back;
  footprint.half_width_m = side;
  footprint.turn_centre_x_m =
      0.5 * (links[left_wheel].X_CJ.translation().x() + links[right_wheel].X_CJ.translation().x());
  return footprint;
}

namespace {

/// The URDF parsed, its parser's complaints turned into one ScenarioError.
urdf::ModelInterfaceSharedPtr parse_urdf_model(const std::string& urdf_xml, const std::string& origin) {
  // The models this process has parsed, by their text: runs that share a robot read its
  // URDF once (the description is still derived from each run's robot settings).
  constexpr std::size_t kKept = 8;
  static std::mutex kept_mutex;
  static std::deque<std::pair<std::string, urdf::ModelInterfaceSharedPtr>> kept;
  {
    const std::lock_guard lock(kept_mutex);
    for (const auto& [text, parsed] : kept) {
      if (text == urdf_xml) return parsed;
    }
  }
  urdf::ModelInterfaceSharedPtr model;
  {
    // console_bridge's handler is process-wide: one parse at a time.
    static std::mutex mutex;
    const std::lock_guard lock(mutex);
    CapturingOutputHandler handler;
    console_bridge::useOutputHandler(&handler);
    model = urdf::parseURDF(urdf_xml);
    console_bridge::restorePreviousOutputHandler();
    if (!model)
      fail(origin, "a valid URDF robot",
           "a parse error (" + (handler.messages.empty() ? "unknown" : handler.messages) + ")");
  }
  const std::lock_guard lock(kept_mutex);
  kept.emplace_back(urdf_xml, model);
  if (kept.size() > kKept) kept.pop_front();
  return model;
}

/// One driven wheel: its link with everything below it, locked; its joint's limits
/// bound the robot's torque and speed. The links it took are added to `in_wheels`.
LinkDescription describe_wheel(const urdf::ModelInterface& model, const urdf::Joint& joint, LinkRole role,
                               const TreeWalk& tree, ParseContext& context, std::vector<const urdf::Link*>& in_wheels,
                               RobotDescription& robot) {
  const std::string& origin = context.origin;
  const auto link = model.getLink(joint.child_link_name);
  Group group{link.get(), {}};
  collect_subtree(*link, Eigen::Isometry3d::Identity(), group);
  for (const auto& member : group.members) in_wheels.push_back(member.first);
  LinkDescription wheel = describe_group(group, context);
  wheel.role = role;
  wheel.joint_name = joint.name;
  wheel.revolute = true;
  wheel.X_CJ = tree.X_CL.at(link.get());
  wheel.axis_L = Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
  if (!(wheel.axis_L.norm() > 0.0)) fail(origin, "a non-zero axis on joint '" + joint.name + "'", "zero");
  wheel.axis_L.normalize();
  const ShapeDescription* tyre = rolling_shape(wheel);
  if (!tyre) fail(origin, "a cylinder or sphere collision on wheel link '" + wheel.name + "'", "none");
  if (tyre->kind == ShapeDescription::Kind::cylinder &&
      std::abs(tyre->X_LS.linear().col(2).dot(wheel.axis_L)) < kAxleAlignment) {
    fail(origin, "the collision cylinder of wheel link '" + wheel.name + "' along its joint's axis",
         "a cylinder across it");
  }
  require_rigid_body(wheel, "a wheel", origin);
  make_axle_principal(wheel, robot.notes);
  if (joint.limits) {
    const double effort = joint.limits->effort;
    const double velocity = joint.limits->velocity;
    if (effort > 0.0)
      robot.torque_limit_nm = robot.torque_limit_nm > 0.0 ? std::min(robot.torque_limit_nm, effort) : effort;
    if (velocity > 0.0) {
      robot.max_wheel_speed_radps =
          robot.max_wheel_speed_radps > 0.0 ? std::min(robot.max_wheel_speed_radps, velocity) : velocity;
    }
  }
  return wheel;
}

/// The two wheels as a drive: axles along the chassis y axis, left on +y, one radius;
/// sets the robot's wheel radius and track.
void check_wheel_pair(const std::array<LinkDescription, 2>& wheels, const std::string& origin,
                      RobotDescription& robot) {
  for (const LinkDescription* wheel : {&wheels[0], &wheels[1]}) {
    const Eigen::Vector3d axis_C = wheel->X_CJ.linear() * wheel->axis_L;
    if (std::abs(axis_C.y()) < kAxleAlignment) {
      fail(origin, "wheel axles along the chassis y axis", "joint '" + wheel->joint_name + "' axis elsewhere");
    }
  }
  if (!(wheels[0].X_CJ.translation().y() > wheels[1].X_CJ.translation().y())) {
    fail(origin, "the left wheel on the chassis' +y side and the right on its -y side",
         "'" + wheels[0].joint_name + "' at y = " + std::to_string(wheels[0].X_CJ.translation().y()) + ", '" +
             wheels[1].joint_name + "' at y = " + std::to_string(wheels[1].X_CJ.translation().y()));
  }
  robot.wheel_radius_m = rolling_shape(wheels[0])->radius_m;
  const double right_radius = rolling_shape(wheels[1])->radius_m;
  if (std::abs(robot.wheel_radius_m - right_radius) > 1e-9) {
    fail(origin, "two wheels of the same radius",
         std::to_string(robot.wheel_radius_m) + " and " + std::to_string(right_radius));
  }
  robot.track_width_m = std::abs(wheels[0].X_CJ.translation().y() - wheels[1].X_CJ.translation().y());
}

/// Everything not a wheel, rigid with the chassis (moving joints locked at zero): links
/// that reach the wheels' ground line are casters, the rest merge into the chassis.
struct ChassisAndCasters {
  LinkDescription chassis;
  std::vector<LinkDescription> casters;
  std::vector<std::string> locked;  ///< the moving joints locked, for the notes
};

ChassisAndCasters describe_chassis_and_casters(const urdf::ModelInterface& model, const urdf::Link& root_link,
                                               const TreeWalk& tree,
                                               const std::array<const urdf::Joint*, 2>& wheel_joints,
                                               const std::vector<const urdf::Link*>& in_wheels, double ground_z,
                                               ParseContext& context, RobotDescription& robot) {
  const std::string& origin = context.origin;
  const urdf::Link* const root = &root_link;
  ChassisAndCasters out;
  Group chassis_group{root, {}};
  std::vector<LinkDescription>& casters = out.casters;
  std::vector<std::string>& locked = out.locked;
  for (const urdf::Joint* joint : tree.moving) {
    if (joint != wheel_joints[0] && joint != wheel_joints[1] &&
        std::find(in_wheels.begin(), in_wheels.end(), model.getLink(joint->child_link_name).get()) == in_wheels.end()) {
      locked.push_back("'" + joint->name + "' (" + joint_type_name(joint->type) + ")");
    }
  }
  // In tree order (the walk's map is keyed by pointer): depth first from the root.
  std::vector<const urdf::Link*> order;
  std::vector<const urdf::Link*> stack{root};
  while (!stack.empty()) {
    const urdf::Link* link = stack.back();
    stack.pop_back();
    if (std::find(in_wheels.begin(), in_wheels.end(), link) != in_wheels.end()) continue;
    order.push_back(link);
    for (auto it = link->child_links.rbegin(); it != link->child_links.rend(); ++it) stack.push_back(it->get());
  }
  // The heaviest of them is the body itself, never a caster, however low it hangs.
  const urdf::Link* body = root;
  for (const urdf::Link* link : order) {
    const double mass = link->inertial ? link->inertial->mass : 0.0;
    if (mass > (body->inertial ? body->inertial->mass : 0.0)) body = link;
  }
  for (const urdf::Link* link : order) {
    const Eigen::Isometry3d& X_CL = tree.X_CL.at(link);
    if (link != root && link != body) {
      Group single{link, {{link, Eigen::Isometry3d::Identity()}}};
      LinkDescription part = describe_group(single, context);
      if (!part.shapes.empty() && group_lowest_z(part, X_CL) <= ground_z + kCasterReachM) {
        part.role = LinkRole::caster;
        part.joint_name = link->parent_joint->name;
        part.X_CJ = X_CL;
        if (!(part.mass_kg > 0.0)) {
          part.mass_kg = kMasslessCasterKg;
          part.inertia_I = Eigen::Matrix3d::Identity() * 0.4 * kMasslessCasterKg * 0.01 * 0.01;
          robot.notes.push_back("caster link '" + link->name + "' has no mass: given 1 g");
        }
        require_rigid_body(part, "a caster", origin);
        casters.push_back(std::move(part));
        continue;
      }
    }
    chassis_group.members.emplace_back(link, X_CL);
  }
  LinkDescription chassis = describe_group(chassis_group, context);
  chassis.role = LinkRole::chassis;
  if (chassis.shapes.empty()) {
    fail(origin, "collision geometry on the chassis (links " + join(chassis.merged_links) + ")", "none");
  }
  require_rigid_body(chassis, "the chassis", origin);
  out.chassis = std::move(chassis);
  return out;
}

/// Notes the visual meshes, which are not read (images draw the collision shapes).
void note_visual_meshes(const urdf::ModelInterface& model, RobotDescription& robot) {
  int visual_meshes = 0;
  for (const auto& [name, link] : model.links_) {
    for (const auto& visual : link->visual_array) {
      visual_meshes += visual && visual->geometry && visual->geometry->type == urdf::Geometry::MESH;
    }
  }
  if (visual_meshes > 0) {
    robot.notes.push_back(std::to_string(visual_meshes) +
                          " visual mesh(es) not read: images draw the collision shapes");
  }
}

/// Description order: chassis, then the links in URDF child order (patrol_bot: wheels,
/// then caster), so the multibody is built the same whatever the merging did.
void order_links(const urdf::ModelInterface& model, const urdf::Link& root_link, LinkDescription chassis,
                 std::array<LinkDescription, 2> wheels, std::vector<LinkDescription> casters, RobotDescription& robot) {
  const urdf::Link* const root = &root_link;
  robot.links.push_back(std::move(chassis));
  std::vector<std::pair<std::size_t, LinkDescription>> rest;
  const auto position = [&](const std::string& name) {
    const auto link = model.getLink(name);
    for (std::size_t i = 0; i < root->child_links.size(); ++i) {
      if (root->child_links[i] == link) return i;
    }
    return root->child_links.size() + std::size_t(1);
  };
  for (auto& wheel : wheels) rest.emplace_back(position(wheel.name), std::move(wheel));
  for (auto& caster : casters) rest.emplace_back(position(caster.name), std::move(caster));
  std::stable_sort(rest.begin(), rest.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [at, link] : rest) {
    (void)at;
    if (link.role == LinkRole::left_wheel) robot.left_wheel = static_cast<int>(robot.links.size());
    if (link.role == LinkRole::right_wheel) robot.right_wheel = static_cast<int>(robot.links.size());
    robot.links.push_back(std::move(link));
  }
}

}  // namespace

RobotDescription parse_robot_description(const std::string& urdf_xml, const std::string& origin,
                                         const RobotConfig& config) {
  const urdf::ModelInterfaceSharedPtr model = parse_urdf_model(urdf_xml, origin);
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) fail(origin, "a URDF with a root link", "none");

  RobotDescription robot;
  robot.name = model->getName();
  ParseContext context{origin, std::filesystem::path(origin).parent_path(), config, {}};
  TreeWalk tree;
  walk(*root, Eigen::Isometry3d::Identity(), true, tree, origin);
  const auto wheel_joints = find_wheels(*model, tree, config, origin);

  std::vector<const urdf::Link*> in_wheels;
  std::array<LinkDescription, 2> wheels{
      describe_wheel(*model, *wheel_joints[0], LinkRole::left_wheel, tree, context, in_wheels, robot),
      describe_wheel(*model, *wheel_joints[1], LinkRole::right_wheel, tree, context, in_wheels, robot)};
  check_wheel_pair(wheels, origin, robot);
  double ground_z = std::numeric_limits<double>::infinity();
  for (const auto& wheel : wheels) ground_z = std::min(ground_z, group_lowest_z(wheel, wheel.X_CJ));

  ChassisAndCasters rest =
      describe_chassis_and_casters(*model, *root, tree, wheel_joints, in_wheels, ground_z, context, robot);
  if (rest.chassis.merged_links.size() > 1) {
    robot.notes.push_back("merged into the chassis: " + join(rest.chassis.merged_links));
  }
  if (!rest.locked.empty()) robot.notes.push_back("joints locked at their zero position: " + join(rest.locked));
  note_visual_meshes(*model, robot);
  order_links(*model, *root, std::move(rest.chassis), std::move(wheels), std::move(rest.casters), robot);
  apply_overrides(robot, config, origin);
  return robot;
}

double lowest_point_z(const RobotDescription& robot) {
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    const auto& link = robot.links[i];
    const Eigen::Isometry3d X_CL = i == 0 ? Eigen::Isometry3d::Identity() : link.X_CJ;
    for (const auto& shape : link.shapes) lowest = std::min(lowest, lowest_point_z(shape, X_CL * shape.X_LS));
  }
  return lowest;
}

RobotDescription load_robot_description(const RobotConfig& config) {
  std::ifstream in(config.urdf_file);
  if (!in) fail(config.urdf_file, "a readable URDF file", "no such file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_robot_description(text.str(), config.urdf_file, config);
}

}  // namespace protean::sim
