#include "controllers/avoiders/scan_geometry.hpp"

#include <catch2/catch.hpp>

#include "controllers/avoiders/boundary_follower.hpp"
#include "tests/support/kinematic_world.hpp"

using namespace protean;
using Catch::Matchers::WithinAbs;
using controllers::Pose2;
using test::box;

TEST_CASE("seen through: a place where a boundary was is seen through once it is gone", "[controllers][scan]") {
  const Pose2 pose{0, 0, 0};
  const std::vector<test::Polygon> wall{box(0.3, 0, 0.05, 2)};
  const Eigen::Vector2d on_wall(0.275, 0.05);
  CHECK_FALSE(controllers::seen_through(test::scan_points(pose, wall), on_wall));  // still there
  CHECK(controllers::seen_through(test::scan_points(pose, {}), on_wall));          // vanished
  // Out of range, or behind another obstacle: cannot tell, so not seen through.
  CHECK_FALSE(controllers::seen_through(test::scan_points(pose, {}), {0.48, 0.0}));
  CHECK_FALSE(controllers::seen_through(test::scan_points(pose, {box(0.15, 0, 0.05, 0.4)}), on_wall));
}

TEST_CASE("d_reach counts a way only through a gap the robot's corridor fits", "[controllers][scan]") {
  // A wall across x = 0.3 with a gap at y in [-g/2, g/2]; the goal straight ahead, 5 m away.
  auto wall_with_gap = [](double gap) {
    return std::vector<test::Polygon>{box(0.3, 1 + gap / 2, 0.05, 2), box(0.3, -1 - gap / 2, 0.05, 2)};
  };
  const Pose2 pose{0, 0, 0};
  const Eigen::Vector2d goal(5, 0);
  const double half_width = 0.24;
  // Through a 1 m gap the free space reaches the range: d_reach = 5 - 0.5.
  CHECK_THAT(controllers::reach_distance(test::scan_points(pose, wall_with_gap(1.0)), goal, half_width),
             WithinAbs(4.5, 1e-6));
  // A 0.3 m gap: rays pass, the robot does not; the way stops short of the wall (x = 0.275).
  const double narrow = controllers::reach_distance(test::scan_points(pose, wall_with_gap(0.3)), goal, half_width);
  CHECK(narrow > 5.0 - 0.275);
}

TEST_CASE("free arc length: how far a path keeps its clearance", "[controllers][scan]") {
  const Pose2 pose{0, 0, 0};
  const auto points = test::scan_points(pose, {box(0.45, 0, 0.05, 2)});  // wall face at x = 0.425
  // Straight at it with a 0.2 m clearance: free until 0.225 m.
  CHECK_THAT(controllers::free_arc_length(points, {{0, 0}, 0.0, 0.0, 0.4}, 0.2), WithinAbs(0.225, 0.021));
  // Turning away hard (radius 0.2 m) keeps clear for the whole length.
  CHECK(controllers::free_arc_length(points, {{0, 0}, 0.0, 5.0, 0.4}, 0.2) == 0.4);
  // Already nearer than the clearance: nothing is free.
  CHECK(controllers::free_arc_length(points, {{0, 0}, 0.0, 0.0, 0.4}, 0.5) == 0.0);
}

TEST_CASE("the closest point of one obstacle to the goal, not of everything sensed", "[controllers][scan]") {
  const Pose2 pose{0, 0, 0};
  // A wall on the left, and a post on the right nearer the goal.
  const auto points = test::scan_points(pose, {box(0, 0.35, 0.6, 0.05), box(0.2, -0.3, 0.05, 0.05)});
  std::size_t left = 0;
  for (std::size_t i = 0; i < points.point_W.size(); ++i) {
    if (points.hit[i] && points.point_W[i].y() > 0.3 && std::abs(points.point_W[i].x()) < 0.05) left = i;
  }
  REQUIRE(points.hit[left]);
  const Eigen::Vector2d goal(0.3, -3);
  const double wall = controllers::obstacle_closest_distance(points, left, 0.15, goal);
  CHECK(wall > 3.2);                                             // the wall is at y = 0.33
  CHECK(controllers::closest_hit_distance(points, goal) < 2.8);  // the post is at y = -0.3
}
