#include "controllers/geometry/polygon.hpp"

#include <cmath>

#include <catch2/catch.hpp>

using namespace protean::controllers::geometry;

TEST_CASE("ear clipping covers convex and concave polygons exactly", "[controllers][geometry]") {
  const std::vector<Eigen::Vector2d> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<Eigen::Vector2d> u_shape{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  std::vector<Eigen::Vector2d> clockwise(u_shape.rbegin(), u_shape.rend());
  const std::vector<const std::vector<Eigen::Vector2d>*> polygons{&square, &u_shape, &clockwise};
  for (const auto* polygon : polygons) {
    const auto triangles = triangulate(*polygon);
    REQUIRE(triangles.size() == polygon->size() - 2);
    double area = 0.0;
    for (const auto& t : triangles) {
      const std::vector<Eigen::Vector2d> triangle{(*polygon)[t[0]], (*polygon)[t[1]], (*polygon)[t[2]]};
      const double a = signed_area2(triangle);
      CHECK(a > 0);  // counter-clockwise
      area += a;
    }
    CHECK(area == Approx(std::abs(signed_area2(*polygon))));
  }
  CHECK(is_convex(square));
  CHECK_FALSE(is_convex(u_shape));
}

TEST_CASE("self-crossing and degenerate outlines are not simple", "[controllers][geometry]") {
  CHECK(is_simple({{0, 0}, {1, 0}, {0, 1}}));
  CHECK_FALSE(is_simple({{0, 0}, {1, 1}, {1, 0}, {0, 1}}));  // bow tie
  CHECK_FALSE(is_simple({{0, 0}, {1, 0}, {1, 0}, {0, 1}}));  // repeated vertex
  CHECK_FALSE(is_simple({{0, 0}, {1, 0}, {2, 0}}));          // no area
}
