// The plain rigid-body robot that bench measures our model's cost against must be a
// working robot, or its cost says nothing: it drives at the speed its wheels are told,
// and turns the way they are told. burger_bot is left out: built this way its 28 g
// wheels on hinges under a 0.9 kg chassis drive 1.3 m where 2 m are asked (Gauss-Seidel
// over a chain of very unequal masses converges slowly at 10 iterations), which is what
// a multibody with joint coordinates avoids.
#include "sim/bench/rigid_body_robot.hpp"

#include <cmath>
#include <string>

#include <catch2/catch.hpp>

#include "sim/robot/robot_description.hpp"
#include "tests/support/tiny_world.hpp"

using namespace protean;

TEST_CASE("the plain rigid-body robot drives the distance its wheel targets ask for", "[sim][bench]") {
  for (const std::string urdf : {"robots/patrol_bot.urdf", "robots/cargo_bot.urdf"}) {
    INFO(urdf);
    const sim::Scenario scenario = test::scenario_from("robot: {urdf: " + urdf + ", start: {position_m: [1, 1]}}");
    const double radius_m = sim::load_robot_description(scenario.robot).wheel_radius_m;
    const double speed_mps = 0.2;
    // 10 s of targets at 20 Hz: straight at 0.2 m/s.
    const std::vector<sim::bench::WheelTargets> straight(200, {speed_mps / radius_m, speed_mps / radius_m});
    const auto run = sim::bench::run_rigid_body_robot(scenario, straight, 20, 240);
    CHECK(run.steps == 2400);
    CHECK(run.sim_time_s == Approx(10.0));
    CHECK(run.wall_time_s > 0.0);
    // The wheel loop reaches its target in well under a second (it starts from rest).
    CHECK(run.path_m > 0.95 * speed_mps * 10.0);
    CHECK(run.path_m < 1.03 * speed_mps * 10.0);  // measured 1.1 % over: the hinges are not exact
    // Wheels told to turn opposite ways turn the robot in place: it hardly travels.
    const std::vector<sim::bench::WheelTargets> spin(200, {-speed_mps / radius_m, speed_mps / radius_m});
    CHECK(sim::bench::run_rigid_body_robot(scenario, spin, 20, 240).path_m < 0.1 * speed_mps * 10.0);
  }
}
