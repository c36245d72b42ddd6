#include "controllers/mission/workspace.hpp"

#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "controllers/mission/workspace_fence.hpp"

using namespace protean::controllers;
using Catch::Matchers::WithinAbs;

namespace {
const Workspace kW{{0.0, 0.0}, {12.0, 10.0}};
}  // namespace

TEST_CASE("a point's inside distance is to the nearest side, negative beyond it", "[controllers][workspace]") {
  CHECK_THAT(inside_distance_m(kW, {1.0, 5.0}), WithinAbs(1.0, 1e-12));
  CHECK_THAT(inside_distance_m(kW, {6.0, 9.7}), WithinAbs(0.3, 1e-12));
  CHECK_THAT(inside_distance_m(kW, {12.4, 5.0}), WithinAbs(-0.4, 1e-12));
  CHECK_THAT(inside_distance_m(kW, {-0.1, -0.3}), WithinAbs(-0.3, 1e-12));  // beyond two sides: the farther
}

TEST_CASE("the footprint's inside distance is its worst corner's", "[controllers][workspace]") {
  const BodyFootprint body{0.15, 0.10, 0.2, 0.05};
  // Heading +x at x = 0.5: the rear corners are 0.4 m from the west side, the sides 0.2 m
  // from the robot's centre line; the south side is 5 m away.
  CHECK_THAT(footprint_inside_distance_m(kW, body, {0.5, 5.0, 0.0}), WithinAbs(0.4, 1e-12));
  // Heading +y at y = 9.9: the front corners are at y = 10.05, 5 cm beyond the north side.
  CHECK_THAT(footprint_inside_distance_m(kW, body, {6.0, 9.9, std::numbers::pi / 2}), WithinAbs(-0.05, 1e-12));
  // Turned 45 degrees at x = 0.3: the rear-left corner is at x = 0.3 - (0.1 + 0.2) / sqrt 2.
  CHECK_THAT(footprint_inside_distance_m(kW, body, {0.3, 5.0, std::numbers::pi / 4}),
             WithinAbs(0.3 - 0.3 / std::sqrt(2.0), 1e-12));
}

TEST_CASE("reach_inside_m: how far a point may move and keep a margin inside", "[controllers][workspace]") {
  // From (11, 5) along +x with a 0.5 m margin: to x = 11.5.
  CHECK_THAT(reach_inside_m(kW, {11.0, 5.0}, {1.0, 0.0}, 0.5), WithinAbs(0.5, 1e-12));
  // Diagonally from (11, 9) along (1, 1)/sqrt 2: the north side's margin comes first (at y = 9.5).
  CHECK_THAT(reach_inside_m(kW, {11.0, 9.0}, {std::sqrt(0.5), std::sqrt(0.5)}, 0.5),
             WithinAbs(0.5 * std::sqrt(2.0), 1e-12));
  // Along a side for ever.
  CHECK(std::isinf(reach_inside_m(kW, {6.0, 5.0}, {0.0, 0.0}, 0.5)));
  // A start already within the margin cannot move at all.
  CHECK(reach_inside_m(kW, {11.8, 5.0}, {-1.0, 0.0}, 0.5) < 0.0);
}

TEST_CASE("the border along a ray from inside", "[controllers][workspace]") {
  CHECK_THAT(distance_to_border_m(kW, {11.0, 5.0}, {1.0, 0.0}), WithinAbs(1.0, 1e-12));
  CHECK_THAT(distance_to_border_m(kW, {11.0, 9.5}, {std::sqrt(0.5), std::sqrt(0.5)}),
             WithinAbs(0.5 * std::sqrt(2.0), 1e-12));
  CHECK(distance_to_border_m(kW, {12.5, 5.0}, {-1.0, 0.0}) == 0.0);
}

TEST_CASE("the fence: every ray reads min(real, border), only near the border", "[controllers][workspace]") {
  RangeScan scan;
  scan.max_range_m = 0.5;
  scan.min_range_m = 0.02;
  for (int i = 0; i < 4; ++i) {
    scan.angle_rad.push_back(i * std::numbers::pi / 2);  // ahead, left, behind, right
    scan.range_m.push_back(0.5);
  }
  scan.range_m[2] = 0.1;  // a real hit behind, nearer than the border
  WorkspaceFence fence(kW);
  // The robot at (11.7, 5) heading +x: the border 0.3 m ahead, out of range elsewhere.
  RangeScan near = scan;
  fence.apply({0.0, {11.7, 5.0, 0.0}, {11.0, 1.0}}, near);
  CHECK_THAT(near.range_m[0], WithinAbs(0.3, 1e-12));
  CHECK(near.range_m[1] == 0.5);
  CHECK(near.range_m[2] == 0.1);  // the real obstacle stays
  CHECK(near.range_m[3] == 0.5);
  // Heading +y at (6, 9.8): the border 0.2 m along the ray ahead.
  RangeScan turned = scan;
  fence.apply({0.0, {6.0, 9.8, std::numbers::pi / 2}, {11.0, 1.0}}, turned);
  CHECK_THAT(turned.range_m[0], WithinAbs(0.2, 1e-12));
  // Far from the border nothing changes.
  RangeScan far = scan;
  fence.apply({0.0, {6.0, 5.0, 0.3}, {11.0, 1.0}}, far);
  CHECK(far.range_m == scan.range_m);
}
