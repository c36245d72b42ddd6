#include "controllers/geometry/arc.hpp"

#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

using namespace protean::controllers::geometry;
using Catch::Matchers::WithinAbs;

TEST_CASE("an arc's points: straight, and a quarter circle left and right", "[controllers][geometry]") {
  const Arc straight{{1, 2}, std::numbers::pi / 2, 0.0, 1.0};
  CHECK_THAT(straight.point_at(0.5).x(), WithinAbs(1.0, 1e-12));
  CHECK_THAT(straight.point_at(0.5).y(), WithinAbs(2.5, 1e-12));
  // Radius 0.5 to the left from the origin heading +x: a quarter turn ends at (0.5, 0.5).
  const Arc left{{0, 0}, 0.0, 2.0, std::numbers::pi / 4};
  CHECK_THAT(left.point_at(left.length_m).x(), WithinAbs(0.5, 1e-12));
  CHECK_THAT(left.point_at(left.length_m).y(), WithinAbs(0.5, 1e-12));
  const Arc right{{0, 0}, 0.0, -2.0, std::numbers::pi / 4};
  CHECK_THAT(right.point_at(right.length_m).y(), WithinAbs(-0.5, 1e-12));
  // Every point of a circle is at its radius from the centre.
  for (double s = 0.0; s < 3.0; s += 0.1)
    CHECK_THAT((left.point_at(s) - Eigen::Vector2d(0, 0.5)).norm(), WithinAbs(0.5, 1e-12));
}
