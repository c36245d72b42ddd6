#include "sim/robot/robot_description.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "sim/text/scenario_error.hpp"
#include "tests/support/tiny_world.hpp"

using namespace protean;
using Catch::Matchers::WithinAbs;

namespace {

sim::RobotConfig default_robot() { return test::scenario_from("").robot; }

std::string error_of(const std::string& urdf) {
  try {
    sim::parse_robot_description(urdf, "bad.urdf", default_robot());
  } catch (const sim::ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

const std::string kWheel = R"(
  <link name="NAME"><inertial><mass value="0.2"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.05" length="0.02"/></geometry></collision></link>
  <joint name="NAME_joint" type="continuous"><parent link="base"/><child link="NAME"/>
    <origin xyz="0 Y 0"/><axis xyz="0 1 0"/><limit effort="0.5" velocity="20"/></joint>)";

std::string wheel(const std::string& name, const std::string& y) {
  std::string text = kWheel;
  for (std::size_t at; (at = text.find("NAME")) != std::string::npos;) text.replace(at, 4, name);
  text.replace(text.find("Y"), 1, y);
  return text;
}

const std::string kBase =
    R"(<link name="base"><inertial><mass value="2"/><inertia ixx="0.01" iyy="0.01" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial>
  <collision><geometry><box size="0.3 0.2 0.1"/></geometry></collision></link>)";

}  // namespace

TEST_CASE("the default patrol robot reads as a two-wheeled drive with a caster", "[sim][urdf]") {
  const auto robot = sim::load_robot_description(default_robot());
  REQUIRE(robot.links.size() == 4);
  CHECK(robot.links[0].name == "base_link");
  CHECK(robot.links[robot.left_wheel].X_CJ.translation().y() > 0);
  CHECK(robot.links[robot.right_wheel].X_CJ.translation().y() < 0);
  CHECK_THAT(robot.wheel_radius_m, WithinAbs(0.05, 1e-12));
  CHECK_THAT(robot.track_width_m, WithinAbs(0.285, 1e-12));
  CHECK(robot.torque_limit_nm == 0.5);
  CHECK(robot.max_wheel_speed_radps == 20.0);
  CHECK_THAT(robot.total_mass_kg(), WithinAbs(2.45, 1e-12));
  int casters = 0;
  for (const auto& link : robot.links) casters += link.role == sim::LinkRole::caster;
  CHECK(casters == 1);
}

TEST_CASE("scenario overrides change mass, wheel radius and motor limits", "[sim][urdf]") {
  auto config = default_robot();
  config.chassis_mass_kg = 4.0;
  config.wheel_radius_m = 0.06;
  config.motor.torque_limit_nm = 0.2;
  const auto robot = sim::load_robot_description(config);
  CHECK(robot.links[0].mass_kg == 4.0);
  CHECK_THAT(robot.links[0].inertia_I(2, 2), WithinAbs(0.0246 * 2.0, 1e-12));
  CHECK(robot.wheel_radius_m == 0.06);
  CHECK(robot.torque_limit_nm == 0.2);
  // The axle rises with the radius so the chassis stays level.
  CHECK_THAT(robot.links[robot.left_wheel].X_CJ.translation().z(), WithinAbs(-0.02 + 0.01, 1e-12));
}

TEST_CASE("malformed robots are refused with the file and what is wrong", "[sim][urdf]") {
  CHECK_THAT(error_of("<robot name='x'><link name='a'>"),
             Catch::Contains("bad.urdf: robot.urdf: expected a valid URDF"));
  CHECK_THAT(error_of("not xml at all"), Catch::Contains("parse error"));
  CHECK_THAT(error_of("<robot name='r'>" + kBase + wheel("left", "0.1") + "</robot>"),
             Catch::Contains("exactly two driven wheels"));
  std::string no_mass = "<robot name='r'>" + kBase + wheel("left", "0.1") + wheel("right", "-0.1") + "</robot>";
  no_mass.replace(no_mass.find("<mass value=\"0.2\"/>"), 19, "<mass value=\"0\"/>");
  CHECK_THAT(error_of(no_mass), Catch::Contains("positive mass"));
  CHECK(error_of("<robot name='r'>" + kBase + wheel("left", "0.1") + wheel("right", "-0.1") + "</robot>") ==
        "no error");
}

namespace {

/// A robot as ROS ships them: a massless base_footprint root, base_link on a fixed
/// joint, wheel frames turned by rpy -1.5708 about x spinning about z, a box skid caster,
/// a massless imu frame and a light laser link. CHASSIS_GEOMETRY and WHEEL_GEOMETRY are
/// replaced by the test.
const std::string kRosRobot = R"(<robot name="ros_style">
  <link name="base_footprint"/>
  <joint name="base_joint" type="fixed"><parent link="base_footprint"/><child link="base_link"/><origin xyz="0 0 0.010"/></joint>
  <link name="base_link">
    <inertial><origin xyz="-0.032 0 0.070"/><mass value="0.8"/><inertia ixx="0.0027" iyy="0.0027" izz="0.0026" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="-0.032 0 0.070"/><geometry>CHASSIS_GEOMETRY</geometry></collision>
    <visual><geometry><mesh filename="package://ros_style_description/meshes/base.stl"/></geometry></visual>
  </link>
  <joint name="wheel_left_joint" type="continuous"><parent link="base_link"/><child link="wheel_left_link"/>
    <origin xyz="0 0.08 0.023" rpy="-1.57 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="wheel_left_link">
    <inertial><mass value="0.0285"/><inertia ixx="1.1175580e-05" ixy="-4.2369783e-11" ixz="-5.9381719e-09" iyy="1.1192413e-05" iyz="-1.4400107e-11" izz="2.0712558e-05"/></inertial>
    <collision><geometry>WHEEL_GEOMETRY</geometry></collision></link>
  <joint name="wheel_right_joint" type="continuous"><parent link="base_link"/><child link="wheel_right_link"/>
    <origin xyz="0 -0.08 0.023" rpy="-1.57 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="wheel_right_link">
    <inertial><mass value="0.0285"/><inertia ixx="1.1175580e-05" ixy="-4.2369783e-11" ixz="-5.9381719e-09" iyy="1.1192413e-05" iyz="-1.4400107e-11" izz="2.0712558e-05"/></inertial>
    <collision><geometry><cylinder length="0.018" radius="0.033"/></geometry></collision></link>
  <joint name="caster_back_joint" type="fixed"><parent link="base_link"/><child link="caster_back_link"/>
    <origin xyz="-0.081 0 -0.004" rpy="-1.57 0 0"/></joint>
  <link name="caster_back_link">
    <inertial><mass value="0.005"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0.001 0"/><geometry><box size="0.030 0.009 0.020"/></geometry></collision></link>
  <joint name="imu_joint" type="fixed"><parent link="base_link"/><child link="imu_link"/><origin xyz="-0.032 0 0.068"/></joint>
  <link name="imu_link"/>
  <joint name="scan_joint" type="fixed"><parent link="base_link"/><child link="base_scan"/><origin xyz="-0.032 0 0.172"/></joint>
  <link name="base_scan">
    <inertial><mass value="0.114"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0.015 0 -0.0065"/><geometry><cylinder length="0.0315" radius="0.055"/></geometry></collision></link>
</robot>)";

std::string ros_robot(const std::string& chassis = R"(<box size="0.140 0.140 0.143"/>)",
                      const std::string& wheel = R"(<cylinder length="0.018" radius="0.033"/>)") {
  std::string text = kRosRobot;
  text.replace(text.find("CHASSIS_GEOMETRY"), 16, chassis);
  text.replace(text.find("WHEEL_GEOMETRY"), 14, wheel);
  return text;
}

sim::RobotConfig with_limits() {
  auto config = default_robot();
  config.motor.torque_limit_nm = 1.0;
  config.motor.max_wheel_speed_radps = 6.5;
  return config;
}

std::string error_with(const std::string& urdf, const sim::RobotConfig& config) {
  try {
    sim::parse_robot_description(urdf, "ros.urdf", config);
  } catch (const sim::ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("a URDF as ROS ships it loads: massless root and frames merged, the skid a caster", "[sim][urdf]") {
  const auto robot = sim::parse_robot_description(ros_robot(), "ros.urdf", with_limits());
  REQUIRE(robot.links.size() == 4);  // chassis, two wheels, caster
  const auto& chassis = robot.links[0];
  CHECK(chassis.name == "base_footprint");
  CHECK(chassis.merged_links == std::vector<std::string>{"base_footprint", "base_link", "imu_link", "base_scan"});
  CHECK(chassis.shapes.size() == 2);  // base box and laser cylinder
  // Mass and centre of mass combined (base 0.8 kg at z 0.08, laser 0.114 kg at z 0.182).
  CHECK_THAT(chassis.mass_kg, WithinAbs(0.914, 1e-12));
  CHECK_THAT(chassis.X_LI.translation().z(), WithinAbs((0.8 * 0.08 + 0.114 * 0.182) / 0.914, 1e-12));
  // Parallel axes: ixx about the combined COM.
  const double d_base = 0.08 - chassis.X_LI.translation().z();
  const double d_scan = 0.182 - chassis.X_LI.translation().z();
  CHECK_THAT(chassis.inertia_I(0, 0),
             WithinAbs(0.0027 + 0.001 + 0.8 * d_base * d_base + 0.114 * d_scan * d_scan, 1e-12));
  CHECK(robot.links[robot.left_wheel].name == "wheel_left_link");
  CHECK(robot.links[robot.right_wheel].name == "wheel_right_link");
  CHECK_THAT(robot.wheel_radius_m, WithinAbs(0.033, 1e-12));
  CHECK_THAT(robot.track_width_m, WithinAbs(0.16, 1e-12));
  int casters = 0;
  for (const auto& link : robot.links) casters += link.role == sim::LinkRole::caster;
  CHECK(casters == 1);
  // The wheels' CAD products of inertia are rounded away, the axle moment kept.
  CHECK_THAT(robot.links[robot.left_wheel].axle_inertia_kgm2(), WithinAbs(2.0712558e-05, 1e-12));
  std::string notes;
  for (const auto& note : robot.notes) notes += note + "\n";
  CHECK_THAT(notes, Catch::Contains("merged into the chassis") && Catch::Contains("visual mesh") &&
                        Catch::Contains("symmetric about its axle"));
  // Its footprint for the controllers: the base box back to x = -0.102, wheels to 0.089.
  const auto footprint = robot.footprint();
  CHECK_THAT(footprint.back_m, WithinAbs(0.102, 1e-9));
  CHECK_THAT(footprint.half_width_m, WithinAbs(0.089, 1e-4));  // rpy -1.57 tilts the wheels a hair
  CHECK_THAT(footprint.turn_centre_x_m, WithinAbs(0.0, 1e-12));
}

TEST_CASE("patrol_bot's footprint is the controllers' default one", "[sim][urdf]") {
  const auto footprint = sim::load_robot_description(default_robot()).footprint();
  const controllers::BodyFootprint defaults;
  CHECK(footprint.front_m == defaults.front_m);
  CHECK(footprint.back_m == defaults.back_m);
  CHECK(footprint.half_width_m == defaults.half_width_m);
  CHECK(footprint.turn_centre_x_m == defaults.turn_centre_x_m);
}

TEST_CASE("wheels are found by joint and axle, or named, what cannot drive is refused", "[sim][urdf]") {
  // A wheel that cannot roll.
  CHECK_THAT(
      error_with(ros_robot(R"(<box size="0.14 0.14 0.143"/>)", R"(<box size="0.06 0.06 0.018"/>)"), with_limits()),
      Catch::Contains("a cylinder or sphere collision on wheel link 'wheel_left_link'"));
  // Four wheels on axles along y: the two cannot be told apart without names.
  std::string four = ros_robot();
  const std::string extra = R"(
  <joint name="rear_left_joint" type="continuous"><parent link="base_link"/><child link="rear_left"/>
    <origin xyz="-0.1 0.08 0.023" rpy="-1.57 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="rear_left"><inertial><mass value="0.03"/><inertia ixx="1e-5" iyy="1e-5" izz="2e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><cylinder length="0.018" radius="0.033"/></geometry></collision></link>
  <joint name="rear_right_joint" type="continuous"><parent link="base_link"/><child link="rear_right"/>
    <origin xyz="-0.1 -0.08 0.023" rpy="-1.57 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="rear_right"><inertial><mass value="0.03"/><inertia ixx="1e-5" iyy="1e-5" izz="2e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><cylinder length="0.018" radius="0.033"/></geometry></collision></link>
</robot>)";
  four.replace(four.rfind("</robot>"), 8, extra);
  const std::string refused = error_with(four, with_limits());
  CHECK_THAT(refused, Catch::Contains("robot.left_wheel_joint") && Catch::Contains("rear_left_joint"));
  // Named, the other two are locked and ride along as casters.
  auto named = with_limits();
  named.left_wheel_joint = "wheel_left_joint";
  named.right_wheel_joint = "wheel_right_joint";
  const auto robot = sim::parse_robot_description(four, "ros.urdf", named);
  CHECK(robot.links[robot.left_wheel].joint_name == "wheel_left_joint");
  int casters = 0;
  for (const auto& link : robot.links) casters += link.role == sim::LinkRole::caster;
  CHECK(casters == 3);
  std::string notes;
  for (const auto& note : robot.notes) notes += note + "\n";
  CHECK_THAT(notes, Catch::Contains("locked") && Catch::Contains("rear_left_joint"));
  // A name that is not a joint, and a name for only one side.
  named.left_wheel_joint = "no_such_joint";
  CHECK_THAT(error_with(four, named), Catch::Contains("a joint named 'no_such_joint'"));
  named.right_wheel_joint.clear();
  CHECK_THAT(error_with(four, named), Catch::Contains("or neither"));
}

TEST_CASE("collision meshes load from package:// URIs in robot.package_paths", "[sim][urdf]") {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / ("protean_pkg_" + std::to_string(::getpid()));
  fs::create_directories(root / "ros_style_description" / "meshes");
  {
    // An ASCII STL tetrahedron standing in for the base: 0.14 m across, 0.14 m tall.
    std::ofstream stl(root / "ros_style_description" / "meshes" / "base.stl");
    stl << "solid base\n";
    const double p[4][3] = {{-0.07, -0.07, -0.07}, {0.07, -0.07, -0.07}, {0, 0.07, -0.07}, {0, 0, 0.07}};
    const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
    for (const auto& f : faces) {
      stl << "facet normal 0 0 0\nouter loop\n";
      for (const int v : f) stl << "vertex " << p[v][0] << " " << p[v][1] << " " << p[v][2] << "\n";
      stl << "endloop\nendfacet\n";
    }
    stl << "endsolid base\n";
  }
  const std::string mesh = R"(<mesh filename="package://ros_style_description/meshes/base.stl"/>)";
  CHECK_THAT(
      error_with(ros_robot(mesh), with_limits()),
      Catch::Contains("package://ros_style_description/meshes/base.stl") && Catch::Contains("robot.package_paths"));
  for (const fs::path& folder : {root, root / "ros_style_description"}) {
    auto config = with_limits();
    config.package_paths = {folder.string()};
    const auto robot = sim::parse_robot_description(ros_robot(mesh), "ros.urdf", config);
    REQUIRE(robot.links[0].shapes[0].kind == sim::ShapeDescription::Kind::mesh);
    CHECK(robot.links[0].shapes[0].vertices_m.size() == 12);
    CHECK(robot.links[0].shapes[0].triangles.size() == 4);
  }
  fs::remove_all(root);
}

TEST_CASE("the shipped ROS-style robots load as they are", "[sim][urdf]") {
  for (const std::string name : {"burger_bot", "cargo_bot"}) {
    INFO(name);
    auto config = default_robot();
    config.urdf_file = (sim::scenario::worlds_dir() / "robots" / (name + ".urdf")).string();
    const auto robot = sim::load_robot_description(config);
    CHECK(robot.links[0].name == "base_footprint");
    CHECK(robot.links.size() == 4);
    CHECK(robot.torque_limit_nm > 0.0);
  }
}
