#include "sim/robot/robot_description.hpp"

#include <catch2/catch.hpp>

#include "sim/scenario/scenario_error.hpp"
#include "tests/support/tiny_world.hpp"

using namespace protean;
using Catch::Matchers::WithinAbs;

namespace {

sim::RobotConfig default_robot() { return test::scenario_from("").robot; }

std::string error_of(const std::string& urdf) {
  try {
    sim::parse_robot_description(urdf, "bad.urdf", default_robot());
  } catch (const sim::scenario::ScenarioError& e) {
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

const std::string kBase = R"(<link name="base"><inertial><mass value="2"/><inertia ixx="0.01" iyy="0.01" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial>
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
  CHECK_THAT(error_of("<robot name='x'><link name='a'>"), Catch::Contains("bad.urdf: robot.urdf: expected a valid URDF"));
  CHECK_THAT(error_of("not xml at all"), Catch::Contains("parse error"));
  CHECK_THAT(error_of("<robot name='r'>" + kBase + wheel("left", "0.1") + "</robot>"),
             Catch::Contains("exactly two driven wheels"));
  std::string no_mass = "<robot name='r'>" + kBase + wheel("left", "0.1") + wheel("right", "-0.1") + "</robot>";
  no_mass.replace(no_mass.find("<mass value=\"0.2\"/>"), 19, "<mass value=\"0\"/>");
  CHECK_THAT(error_of(no_mass), Catch::Contains("positive mass"));
  CHECK(error_of("<robot name='r'>" + kBase + wheel("left", "0.1") + wheel("right", "-0.1") + "</robot>") == "no error");
}
