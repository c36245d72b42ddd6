#include "render/trajectory_plot.hpp"

#include <cstdlib>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

#include "render/offscreen_context.hpp"
#include "tests/render/colour_near.hpp"

using namespace protean::render;
using protean::test::near;

namespace {

std::string describe(Rgba c) {
  return "(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + ")";
}

long resident_kib() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return 0;
}

}  // namespace

TEST_CASE("offscreen contexts are created and destroyed repeatedly without leaking", "[render]") {
  // Mesa and the allocator keep about 2 MB of caches over the first contexts (measured:
  // +2.1 MB after 50, then flat to 400); after that, contexts must cost nothing. A leaked
  // 300 KB pixel buffer per context would be 60 MB over the 200 measured.
  for (int i = 0; i < 100; ++i) OffscreenContext warm_up(320, 240);
  const long before = resident_kib();
  for (int i = 0; i < 200; ++i) {
    OffscreenContext context(320, 240);
    CHECK(context.size_bytes() == 320u * 240u * 4u);
    CHECK(context.pixels() != nullptr);
  }
  const long grown_kib = resident_kib() - before;
  INFO("resident memory grew by " << grown_kib << " KiB over 200 contexts after 100");
  CHECK(grown_kib < 1024);
  CHECK_THROWS(OffscreenContext(0, 10));
}

TEST_CASE("a trajectory image puts each thing where it is, in its colour", "[render]") {
  TrajectoryPlotData data;
  data.title = "known";
  data.workspace_min_m = {0, 0};
  data.workspace_max_m = {10, 10};
  data.obstacles_m = {{{6, 6}, {8, 6}, {8, 8}, {6, 8}}};
  data.waypoints_m = {};
  data.cross_point_m = {9, 9};
  data.ftos = {{1, {{2, 4.995}, {4, 4.995}, {4, 5.005}, {2, 5.005}}}};
  data.laps = {{1, {{1, 2}, {9, 2}}, {}, ""}};
  TrajectoryPlotOptions options;
  options.width_px = 1200;
  options.height_px = 900;
  const Image image = plot_trajectory(data, options);
  REQUIRE(image.width == 1200);
  REQUIRE(image.height == 900);
  const WorldView view = trajectory_plot_view(data, options);
  auto pixel = [&](double x, double y) {
    const Eigen::Vector2d p = view.to_px({x, y});
    return image.at(static_cast<int>(std::lround(p.x() - 0.5)), static_cast<int>(std::lround(p.y() - 0.5)));
  };
  const Rgba empty = pixel(4.55, 7.55);  // between grid lines, nothing drawn
  INFO("empty " << describe(empty));
  CHECK(near(empty, palette::kBackground, 5));
  const Rgba obstacle = pixel(7, 7);
  INFO("obstacle " << describe(obstacle));
  CHECK(near(obstacle, palette::kObstacle, 5));
  const Rgba lap = pixel(5.05, 2);
  INFO("lap " << describe(lap));
  CHECK(near(lap, palette::lap(1)));
  const Rgba fto = pixel(3.05, 5);
  INFO("fto " << describe(fto));
  CHECK(near(fto, palette::kFto));
  CHECK(near(image.at(3, 3), palette::kBackground, 5));  // the corner margin
}

TEST_CASE("the slip overlay colours the path by slip", "[render]") {
  TrajectoryPlotData data;
  data.workspace_max_m = {10, 10};
  data.laps = {{1, {{1, 2}, {5, 2}, {9, 2}}, {0.0, 0.0, 1.0}, ""}};
  TrajectoryPlotOptions options;
  options.width_px = 1200;
  options.height_px = 900;
  options.slip_overlay = true;
  options.slip_full_scale = 0.5;
  const Image image = plot_trajectory(data, options);
  const WorldView view = trajectory_plot_view(data, options);
  auto pixel = [&](double x, double y) {
    const Eigen::Vector2d p = view.to_px({x, y});
    return image.at(static_cast<int>(std::lround(p.x() - 0.5)), static_cast<int>(std::lround(p.y() - 0.5)));
  };
  CHECK(near(pixel(3.05, 2), palette::slip(0.0)));
  CHECK(near(pixel(7.05, 2), palette::slip(1.0)));
}
