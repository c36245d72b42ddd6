#include "controllers/geometry/closed_loop.hpp"

#include <limits>
#include <vector>

#include <catch2/catch.hpp>

using Catch::Matchers::WithinAbs;
using protean::controllers::geometry::ClosedLoop;

TEST_CASE("a closed loop by arc length: places, edges and nearest points", "[controllers][geometry]") {
  const std::vector<Eigen::Vector2d> square{{1, 1}, {1, 11}, {11, 11}, {11, 1}};
  const ClosedLoop loop(square);
  CHECK(loop.length_m() == 40.0);
  CHECK(loop.edge_at(0.0) == 0);
  CHECK(loop.edge_at(10.0) == 1);
  CHECK(loop.edge_at(39.9) == 3);
  CHECK(loop.point_at(13.0) == Eigen::Vector2d(4, 11));
  CHECK(loop.direction(2) == Eigen::Vector2d(0, -1));
  // (3, 5) is 2 m from the left side at y = 5 (s = 4) and farther from the others.
  CHECK_THAT(*loop.nearest_s({3, 5}, 10.0), WithinAbs(4.0, 1e-12));
  CHECK_FALSE(loop.nearest_s({6, 6}, 2.0));  // 5 m from every side
  CHECK_THROWS(ClosedLoop(std::vector<Eigen::Vector2d>{{1, 1}}));
}
