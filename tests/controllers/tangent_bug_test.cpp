#include "controllers/avoiders/tangent_bug.hpp"

#include <catch2/catch.hpp>

#include "controllers/avoiders/bug.hpp"
#include "tests/support/kinematic_world.hpp"

using namespace protean;
using controllers::Pose2;
using test::box;
using test::Polygon;

namespace {

controllers::GoToGoalConfig steering() {
  controllers::GoToGoalConfig config;
  config.max_yaw_rate_radps = std::numbers::pi / 2;
  return config;
}

controllers::TangentBug tangent_bug() { return controllers::TangentBug({}, steering()); }

// A U whose 1.6 m pocket faces a robot at (1, 6) heading +x; its bottom at x = 5.2.
const std::vector<Polygon> kU{box(5.2, 6, 0.2, 2.0), box(4.2, 6.9, 2.2, 0.2), box(4.2, 5.1, 2.2, 0.2)};
// A closed square ring round (6, 6).
const std::vector<Polygon> kRing{box(5, 6, 0.2, 2.2), box(7, 6, 0.2, 2.2), box(6, 5, 2.2, 0.2), box(6, 7, 2.2, 0.2)};

}  // namespace

TEST_CASE("TangentBug gets out of a U facing it and reaches the goal behind it", "[controllers][avoider]") {
  auto avoider = tangent_bug();
  const auto outcome = test::drive_kinematic(avoider, {1, 6, 0}, {8.3, 6}, 200.0, kU);
  CHECK(outcome.reached);
  CHECK_FALSE(outcome.unreachable);
  CHECK(outcome.min_distance_m > 0.2);  // the body's radius: never touched
  CHECK(outcome.t_s < 90.0);
}

TEST_CASE("Bug0 is trapped by the same U: it is the local avoider that TangentBug improves on", "[controllers][avoider]") {
  controllers::BugAvoider bug0(controllers::BugAvoider::Variant::bug0, {}, steering());
  const auto outcome = test::drive_kinematic(bug0, {1, 6, 0}, {8.3, 6}, 200.0, kU);
  CHECK_FALSE(outcome.reached);
}

TEST_CASE("TangentBug follows a wall many sensor ranges long to its end", "[controllers][avoider]") {
  auto avoider = tangent_bug();
  const auto outcome = test::drive_kinematic(avoider, {1, 6, 0}, {7, 6.3}, 200.0, {box(4, 6, 0.2, 7.0)});
  CHECK(outcome.reached);
  CHECK(outcome.min_distance_m > 0.2);
}

TEST_CASE("a goal inside a closed ring is found unreachable after one loop", "[controllers][avoider]") {
  auto avoider = tangent_bug();
  const auto outcome = test::drive_kinematic(avoider, {1, 6, 0}, {6, 6}, 300.0, kRing);
  CHECK_FALSE(outcome.reached);
  REQUIRE(outcome.unreachable);
  // One loop round the ring at the clearance: about 4 x 2.2 m plus the corners.
  CHECK(outcome.unreachable->loop_m > 8.0);
  CHECK(outcome.unreachable->loop_m < 16.0);
  CHECK(outcome.t_s < 100.0);
  CHECK(outcome.min_distance_m > 0.2);
}

TEST_CASE("a gap narrower than the robot's clearance does not open a ring", "[controllers][avoider]") {
  // The east wall has a 0.35 m gap: rays see through it, the robot cannot pass.
  auto avoider = tangent_bug();
  const std::vector<Polygon> ring{box(5, 6, 0.2, 2.2), box(7, 5.3625, 0.2, 0.925), box(7, 6.6375, 0.2, 0.925), box(6, 5, 2.2, 0.2),
                                  box(6, 7, 2.2, 0.2)};
  const auto outcome = test::drive_kinematic(avoider, {1, 6, 0}, {6, 6}, 300.0, ring);
  CHECK_FALSE(outcome.reached);
  CHECK(outcome.unreachable);
}

TEST_CASE("an obstacle that vanishes while followed ends the following; the goal is reached", "[controllers][avoider]") {
  // A long wall across the way that exists for 20 s only (a long-lived FTO).
  auto avoider = tangent_bug();
  const std::vector<Polygon> wall{box(4, 6, 0.05, 7.0)};
  const std::vector<Polygon> none;
  bool followed_while_there = false;
  const auto outcome = test::drive_kinematic(avoider, {1, 6, 0}, {7, 6}, 200.0, [&](double t) -> const std::vector<Polygon>& {
    followed_while_there = followed_while_there || (t < 20.0 && avoider.mode() == "follow");
    return t < 20.0 ? wall : none;
  });
  CHECK(followed_while_there);
  CHECK(outcome.reached);
  // Straight on once it vanished: the goal is 6 m from the start, the detour short.
  CHECK(outcome.t_s < 45.0);
  CHECK_FALSE(outcome.unreachable);
}
