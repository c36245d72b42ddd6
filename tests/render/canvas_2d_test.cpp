#include "render/canvas_2d.hpp"

#include <cmath>
#include <cstdlib>

#include <catch2/catch.hpp>

#include "tests/render/colour_near.hpp"

using namespace protean::render;
using protean::test::near;

namespace {

constexpr Rgba kWhite{255, 255, 255, 255};
constexpr Rgba kBlue{20, 60, 200, 255};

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

TEST_CASE("text is set in DejaVu Sans, anti-aliased, and measured as drawn", "[render]") {
  Canvas2D canvas(200, 60, 2);
  canvas.clear({255, 255, 255, 255});
  canvas.text({10, 10}, "FTO -0.5 m", {0, 0, 0, 255}, 2.0);
  const double width = canvas.text_width("FTO -0.5 m", 2.0);
  const Image image = canvas.finish();
  int left = 200, right = -1, top = 60, bottom = -1, partial = 0;
  for (int y = 0; y < 60; ++y) {
    for (int x = 0; x < 200; ++x) {
      const Rgba p = image.at(x, y);
      if (p.r < 200) {
        left = std::min(left, x);
        right = std::max(right, x);
        top = std::min(top, y);
        bottom = std::max(bottom, y);
      }
      partial += p.r > 20 && p.r < 235;
    }
  }
  CHECK(left >= 10);
  CHECK(left <= 12);
  CHECK(right <= 10 + width + 1);
  CHECK(right >= 10 + width - 6);
  // Capitals 14 px tall at scale 2, their tops at y = 10.
  CHECK(top >= 9);
  CHECK(top <= 11);
  CHECK(bottom >= 23);
  CHECK(partial > 30);
  // A letter O is wider than a digit 0: a real typeface, not a bitmap font.
  CHECK(canvas.text_width("O", 2.0) > canvas.text_width("0", 2.0));
}
