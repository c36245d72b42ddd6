// The following guard (controllers/team/following_guard.hpp), worked by hand with
// patrol_bot's body: 0.15 m front and back, 0.155 m half width; a lane 2 x 0.155 + 0.1 =
// 0.41 m across; slowing from a 1 m gap, stopped at 0.2 m.
#include "controllers/team/following_guard.hpp"

#include <numbers>
#include <vector>

#include <catch2/catch.hpp>

using namespace protean::controllers;
using Catch::Matchers::WithinAbs;

namespace {
const BodyFootprint kPatrolBot{};
const team::FollowingSettings kGuard{};
constexpr double kPi = std::numbers::pi;
}  // namespace

TEST_CASE("a team robot slows for the robot ahead in its lane, by the gap between the bodies", "[team]") {
  const Pose2 self{0.0, 0.0, 0.0};
  const auto factor = [&](Pose2 other) {
    const std::vector<Pose2> others{other};
    return team::following_factor(self, kPatrolBot, others, kGuard);
  };
  // 0.8 m ahead: a gap of 0.8 - 0.3 = 0.5 m, (0.5 - 0.2) / (1 - 0.2) = 0.375.
  CHECK_THAT(factor({0.8, 0.0, 0.0}), WithinAbs(0.375, 1e-12));
  // 0.5 m ahead: a gap of 0.2 m, stopped; 1.5 m ahead: a gap of 1.2 m, full speed.
  CHECK(factor({0.5, 0.0, 0.0}) == 0.0);
  CHECK(factor({1.5, 0.0, 0.0}) == 1.0);
  // Out of the lane (0.45 m across > 0.41 m) or behind: not followed.
  CHECK(factor({0.8, 0.45, 0.0}) == 1.0);
  CHECK(factor({-0.8, 0.0, 0.0}) == 1.0);
  CHECK(team::ahead_in_lane(self, kPatrolBot, {0.8, 0.4, 0.0}, kGuard));
  CHECK_FALSE(team::ahead_in_lane(self, kPatrolBot, {0.8, 0.45, 0.0}, kGuard));
}

TEST_CASE("of two robots each ahead in the other's lane, the one ahead along the loop goes on", "[team]") {
  // A at (0, 0) facing +x, B 0.6 m on facing A: each is ahead in the other's lane, with a
  // gap of 0.3 m, a factor of (0.3 - 0.2) / 0.8 = 0.125 for the one that waits.
  const std::vector<Pose2> facing{{0.0, 0.0, 0.0}, {0.6, 0.0, kPi}};
  // On a 40 m loop with B 0.6 m ahead of A in the direction of travel: A waits, B goes.
  const std::vector<double> places{10.0, 10.6};
  auto f = team::following_factors(facing, places, 40.0, +1, kPatrolBot, kGuard);
  CHECK_THAT(f[0], WithinAbs(0.125, 1e-12));
  CHECK(f[1] == 1.0);
  // Travelling the other way, A is the one ahead: B waits.
  f = team::following_factors(facing, places, 40.0, -1, kPatrolBot, kGuard);
  CHECK(f[0] == 1.0);
  CHECK_THAT(f[1], WithinAbs(0.125, 1e-12));
  // Across the loop's start: B at 0.4 m is 0.6 m ahead of A at 39.8 m.
  const std::vector<double> wrapped{39.8, 0.4};
  f = team::following_factors(facing, wrapped, 40.0, +1, kPatrolBot, kGuard);
  CHECK_THAT(f[0], WithinAbs(0.125, 1e-12));
  CHECK(f[1] == 1.0);
  // One behind the other, both facing +x: only A has the other ahead; as following_factor.
  const std::vector<Pose2> queue{{0.0, 0.0, 0.0}, {0.6, 0.0, 0.0}};
  f = team::following_factors(queue, places, 40.0, +1, kPatrolBot, kGuard);
  CHECK_THAT(f[0], WithinAbs(0.125, 1e-12));
  CHECK(f[1] == 1.0);
  // Not each in the other's lane, the loop's order does not count: A, with B ahead in its
  // lane, waits even where it leads B along the loop.
  const std::vector<double> reversed{10.6, 10.0};
  f = team::following_factors(queue, reversed, 40.0, +1, kPatrolBot, kGuard);
  CHECK_THAT(f[0], WithinAbs(0.125, 1e-12));
  CHECK(f[1] == 1.0);
}
