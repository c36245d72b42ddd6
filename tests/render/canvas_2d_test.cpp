#include "render/canvas_2d.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>

using namespace protean::render;

namespace {

constexpr Rgba kWhite{255, 255, 255, 255};
constexpr Rgba kBlue{20, 60, 200, 255};

bool near(Rgba a, Rgba b, int tolerance = 40) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance && std::abs(a.b - b.b) <= tolerance;
}

}  // namespace

TEST_CASE("a canvas taller than one raster strip draws across the strip seams", "[render]") {
  // 2x supersampled 600 x 3000: several strips of the 1200-pixel-wide buffer.
  Canvas2D canvas(600, 3000, 2);
  canvas.clear(kWhite);
  canvas.polyline({{100.0, 0.0}, {100.0, 3000.0}}, kBlue, 4.0);
  canvas.polygon({{300.0, 500.0}, {500.0, 500.0}, {500.0, 2500.0}, {300.0, 2500.0}}, kBlue);
  const Image image = canvas.finish();
  REQUIRE(image.width == 600);
  REQUIRE(image.height == 3000);
  int missing = 0;
  for (int y = 0; y < 3000; ++y) {
    if (!near(image.at(100, y), kBlue)) ++missing;
    if (y > 505 && y < 2495 && !near(image.at(400, y), kBlue)) ++missing;
    if (!near(image.at(200, y), kWhite, 0)) ++missing;
  }
  CHECK(missing == 0);
}

TEST_CASE("long paths are simplified without moving them off their pixels", "[render]") {
  // A recorded path: a slow sine with a point every 0.8 px, as a 40-lap run has.
  std::vector<Eigen::Vector2d> path;
  for (double x = 20.0; x < 780.0; x += 0.8) path.emplace_back(x, 300.0 + 120.0 * std::sin(x / 60.0));
  Canvas2D canvas(800, 600, 2);
  canvas.clear(kWhite);
  canvas.polyline(path, kBlue, 3.0);
  // Unsimplified: two triangles a segment.
  CHECK(canvas.triangle_count() < path.size() / 2);
  const Image image = canvas.finish();
  int off_path = 0;
  for (const auto& p : path) {
    // The pixel holding the point: its centre is within 0.71 px of the path's centre line.
    if (!near(image.at(static_cast<int>(p.x()), static_cast<int>(p.y())), kBlue, 60)) ++off_path;
  }
  CHECK(off_path == 0);
  // And nothing drawn well away from it.
  CHECK(near(image.at(400, static_cast<int>(300.0 + 120.0 * std::sin(400.0 / 60.0)) + 6), kWhite, 0));
}
