#include "render/scene_renderer.hpp"

#include <set>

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

TEST_CASE("a 3D frame is antialiased and carries the time, lap and FTO state over a grid", "[render][3d]") {
  const sim::Scenario scenario =
      test::scenario_from("robot: {start: {position_m: [6, 6], yaw_deg: 30}}\nfto: {enabled: false}\n");
  sim::Simulation simulation(scenario);
  for (int i = 0; i < 60; ++i) simulation.engine().step();
  SceneRenderer renderer(scenario, 640, 480, CameraMode::chase);
  const Image image = renderer.draw(simulation, {});
  // The overlay: a light box top left holding dark text.
  int dark = 0, light = 0, partial = 0;
  for (int y = 6; y < 30; ++y) {
    for (int x = 6; x < 200; ++x) {
      const Rgba p = image.at(x, y);
      dark += p.r < 80;
      light += p.r > 230;
      partial += p.r >= 80 && p.r <= 230;
    }
  }
  CHECK(dark > 50);
  CHECK(light > 1000);
  CHECK(partial > 20);  // anti-aliased glyph edges
  // Supersampled: below the robot only the flat-lit floor and its grid lines show, and
  // the lines' edges fade into the floor through in-between shades rather than jumping
  // between two colours.
  std::set<int> shades;
  for (int y = 440; y < 480; ++y) {
    for (int x = 0; x < 640; ++x) shades.insert(image.at(x, y).r);
  }
  INFO(shades.size() << " shades");
  CHECK(shades.size() > 3);  // measured: 5 shades supersampled, 2 without
}
