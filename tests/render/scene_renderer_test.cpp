#include "render/scene_renderer.hpp"

#include <catch2/catch.hpp>

#include "tests/support/tiny_world.hpp"

using namespace protean;
using namespace protean::render;

TEST_CASE("a 3D frame shows the robot where the camera model puts it", "[render][3d]") {
  const sim::Scenario scenario = test::scenario_from(
      "robot: {start: {position_m: [6, 6], yaw_deg: 30}}\nfto: {enabled: false}\n"
      "output: {frame_size_px: [320, 240]}");
  sim::Simulation simulation(scenario);
  for (int i = 0; i < 60; ++i) simulation.engine().step();  // settle on the ground
  for (const auto mode : {CameraMode::chase, CameraMode::overview}) {
    SceneRenderer renderer(scenario, 320, 240, mode);
    const Image image = renderer.draw(simulation, {});
    REQUIRE(image.width == 320);
    REQUIRE(image.height == 240);
    const Camera camera = renderer.camera_for(simulation);
    // The middle of the chassis' top face.
    const Eigen::Vector3d top = simulation.engine().chassis_transform() * Eigen::Vector3d(-0.05, 0.0, 0.05);
    const auto px = camera.project(top, 320, 240);
    REQUIRE(px);
    INFO("projected to " << px->transpose());
    REQUIRE(px->x() >= 0);
    REQUIRE(px->x() < 320);
    const Rgba seen = image.at(static_cast<int>(px->x()), static_cast<int>(px->y()));
    INFO("pixel (" << int(seen.r) << ", " << int(seen.g) << ", " << int(seen.b) << ")");
    // The chassis' orange, shaded by the light: red dominant over green over blue.
    CHECK(seen.r > 120);
    CHECK(seen.r > seen.g + 30);
    CHECK(seen.g > seen.b);
    // A corner of the image is sky or ground, not robot.
    const Rgba corner = image.at(2, 2);
    CHECK_FALSE((corner.r > corner.g + 30 && corner.g > corner.b));
  }
}
