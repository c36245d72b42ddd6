#include "controllers/avoiders/tangent_bug.hpp"

#include <catch2/catch.hpp>

#include "controllers/avoiders/bug.hpp"
#include "controllers/core/angles.hpp"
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

// The workspace [0, 12]^2 walled, and an avoider that knows it or not.
const controllers::Workspace kRoom{{0, 0}, {12, 12}};
std::vector<Polygon> room_walls() {
  return {box(6, -0.1, 12.4, 0.2), box(6, 12.1, 12.4, 0.2), box(-0.1, 6, 0.2, 12), box(12.1, 6, 0.2, 12)};
}
controllers::TangentBug tangent_bug_in(const std::optional<controllers::Workspace>& workspace) {
  return controllers::TangentBug({}, steering(), {}, workspace);
}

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

TEST_CASE("Bug0 is trapped by the same U: it is the local avoider that TangentBug improves on",
          "[controllers][avoider]") {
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
  const std::vector<Polygon> ring{box(5, 6, 0.2, 2.2), box(7, 5.3625, 0.2, 0.925), box(7, 6.6375, 0.2, 0.925),
                                  box(6, 5, 2.2, 0.2), box(6, 7, 2.2, 0.2)};
  const auto outcome = test::drive_kinematic(avoider, {1, 6, 0}, {6, 6}, 300.0, ring);
  CHECK_FALSE(outcome.reached);
  CHECK(outcome.unreachable);
}

TEST_CASE("an obstacle that vanishes while followed ends the following, the goal is reached",
          "[controllers][avoider]") {
  // A long wall across the way that exists for 20 s only (a long-lived FTO).
  auto avoider = tangent_bug();
  const std::vector<Polygon> wall{box(4, 6, 0.05, 7.0)};
  const std::vector<Polygon> none;
  bool followed_while_there = false;
  const auto outcome =
      test::drive_kinematic(avoider, {1, 6, 0}, {7, 6}, 200.0, [&](double t) -> const std::vector<Polygon>& {
        followed_while_there = followed_while_there || (t < 20.0 && avoider.mode() == "follow");
        return t < 20.0 ? wall : none;
      });
  CHECK(followed_while_there);
  CHECK(outcome.reached);
  // Straight on once it vanished: the goal is 6 m from the start, the detour short.
  CHECK(outcome.t_s < 45.0);
  CHECK_FALSE(outcome.unreachable);
}

TEST_CASE("knowing the workspace, TangentBug goes round an obstacle that meets the border by its open end",
          "[controllers][avoider][workspace]") {
  // An arm from the east wall across the way down x = 11, its west end at x = 10.2: the
  // gap between it and the wall is closed. First seen, the arm's two ends are where the
  // sensor's range cuts it, and the one toward the wall is the better; not knowing the
  // border, the robot goes that way, follows the wall and goes the long way round the
  // room (about 180 s).
  const std::vector<Polygon> world = [] {
    auto w = room_walls();
    w.push_back(box(11.1, 6, 1.8, 0.2));
    return w;
  }();
  for (const bool knows : {true, false}) {
    INFO((knows ? "knows the border" : "does not know the border"));
    auto avoider = tangent_bug_in(knows ? std::optional(kRoom) : std::nullopt);
    const auto outcome = test::drive_kinematic(avoider, {11.0, 8.5, -std::numbers::pi / 2}, {11.3, 3.5}, 120.0, world);
    CHECK(outcome.min_distance_m > 0.2);
    CHECK(outcome.reached == knows);
    if (knows) CHECK(outcome.t_s < 40.0);  // 5 m, and round the arm's west end
  }
}

TEST_CASE("TangentBug follows an obstacle through a gap by the border, not the border beyond it",
          "[controllers][avoider][workspace]") {
  // A wall from the south wall up to y = 11.3: the only way east is the 0.7 m gap at its
  // top. Through it, the robot follows the wall down its far side, not the north wall.
  const std::vector<Polygon> world = [] {
    auto w = room_walls();
    w.push_back(box(4, 5.65, 0.2, 11.3));
    return w;
  }();
  auto avoider = tangent_bug_in(kRoom);
  const auto outcome = test::drive_kinematic(avoider, {2, 6, 0}, {6, 6}, 200.0, world);
  CHECK(outcome.reached);
  CHECK(outcome.min_distance_m > 0.2);
  // Down the wall to where it meets the south wall, turned back there, up, through and
  // down its far side: about 100 s. Along the north wall it would have gone east of x = 7.
  CHECK(outcome.t_s < 150.0);
  double east_m = 0.0;
  for (const auto& pose : outcome.path) east_m = std::max(east_m, pose.x_m);
  CHECK(east_m < 7.0);
}

TEST_CASE("a goal shut off by an obstacle and the border is found unreachable", "[controllers][avoider][workspace]") {
  // A ring round (11, 6) whose east side stands 0.1 m from the east wall: the ring and the
  // wall close the goal in. Following the ring, the robot is turned back at the wall on
  // one side, then on the other, and back at the first with no nearer point found.
  const std::vector<Polygon> world = [] {
    auto w = room_walls();
    for (const auto& b :
         {box(10.2, 6, 0.2, 1.8), box(11.8, 6, 0.2, 1.8), box(11, 5.2, 1.8, 0.2), box(11, 6.8, 1.8, 0.2)}) {
      w.push_back(b);
    }
    return w;
  }();
  auto avoider = tangent_bug_in(kRoom);
  const auto outcome = test::drive_kinematic(avoider, {7, 6, 0}, {11, 6}, 300.0, world);
  CHECK_FALSE(outcome.reached);
  REQUIRE(outcome.unreachable);
  CHECK(outcome.t_s < 100.0);
  CHECK(outcome.min_distance_m > 0.2);
}

TEST_CASE("put by a dodge between a wall's end and a block, TangentBug goes round the wall's end, not the block",
          "[controllers][avoider]") {
  // A generated world's corner (patrol_1169, its obstacles as generated): a block, a wall
  // beside its west side joined to it by two arms, whose top end stands 0.25 m above the
  // block's, and a second wall farther west. A dodge has put the robot about 0.3 m from
  // the wall's corner with the goal 1.2 m away to the west-north-west: the wall's end is
  // the best way round, but its corridor is closed by that corner; the only open end is
  // the block's top, the long way round the block (about 128 s from each of these starts
  // without the rule). It follows round the wall's end. Nine starts a few centimetres and
  // degrees apart, as the rays sample the corner differently from each.
  const std::vector<Polygon> world{
      box(3.905, 7.994, 2.602, 11.706), box(0.905, 12.294, 0.2, 3.615), box(2.319, 12.294, 0.2, 3.615),
      box(2.918, 12.832, 1.054, 0.2),   box(2.918, 11.43, 1.054, 0.2),  box(4, -0.1, 8.4, 0.2),
      box(4, 16.1, 8.4, 0.2),           box(-0.1, 8, 0.2, 16),          box(8.1, 8, 0.2, 16)};
  for (const double x : {2.70, 2.74, 2.78}) {
    for (const double yaw : {-2.7, -2.8, -2.9}) {
      INFO("start (" << x << ", 14.22), yaw " << yaw << " rad");
      auto avoider = tangent_bug();
      const auto outcome = test::drive_kinematic(avoider, {x, 14.22, yaw}, {1.612, 14.839}, 150.0, world);
      CHECK(outcome.reached);
      CHECK(outcome.t_s < 30.0);
      CHECK(outcome.min_distance_m > 0.2);
      double east_m = 0.0;
      for (const auto& pose : outcome.path) east_m = std::max(east_m, pose.x_m);
      CHECK(east_m < 3.5);
    }
  }
}

TEST_CASE("rocking to and fro in a pocket it cannot turn in, the robot plans its way out and reaches the goal",
          "[controllers][avoider]") {
  // A generated world's corner (patrol_11135, its obstacles as generated, walls on): the
  // top of a U's arm and the back of a second U, 8 cm apart, with the robot between them
  // and its right side 2 cm from the arm's corner, nearer than the 3 cm a turn keeps.
  // Each way the reflex creeps runs out within a few centimetres, and no turn keeps the
  // margin: the robot rocks to and fro, more than the 3 cm that counts as standing still,
  // so it was never wedged (without the confinement rule, 3 of these 4 starts stay for
  // the 60 s; in the run, 120 s and `stuck`). Confined within 0.15 m for 30 s it plans a
  // way out, with the margin it has where it stands (with the full 3 cm there is none),
  // and reaches the goal behind it. Driven about the axle as the robot turns.
  const std::vector<Polygon> world{
      box(7.55, 5.865, 9.739, 7.352), box(8.001, 8.648, 2.0, 0.2),    box(7.102, 9.155, 0.2, 1.014),
      box(8.901, 9.155, 0.2, 1.014),  box(9.184, 10.655, 0.2, 2.309), box(9.697, 9.601, 1.026, 0.2),
      box(9.697, 11.71, 1.026, 0.2),  box(7, -0.1, 14.4, 0.2),        box(7, 12.1, 14.4, 0.2),
      box(-0.1, 6, 0.2, 12),          box(14.1, 6, 0.2, 12)};
  for (const double x : {8.75, 8.78}) {
    for (const double yaw : {0.6, 0.7}) {
      INFO("start (" << x << ", 9.85), yaw " << yaw << " rad");
      auto avoider = tangent_bug_in(controllers::Workspace{{0, 0}, {14, 12}});
      const auto outcome = test::drive_kinematic(avoider, {x, 9.85, yaw}, {7.5, 10.5}, 60.0, world,
                                                 controllers::BodyFootprint{}.turn_centre_x_m);
      CHECK(outcome.reached);
      CHECK(outcome.min_distance_m > 0.17);
    }
  }
}

TEST_CASE("turning on the spot beside a U's arm, TangentBug does not flip between the goal and following",
          "[controllers][avoider]") {
  // A generated world's corner (patrol_11028, its obstacles as generated): the robot just
  // east of the end of a U's arm, the goal 3.6 m to the south and the way to it clear, the
  // arm's corner beside the robot's rear. Turning on the spot about the axle (6 cm ahead of
  // the pose point) swings the pose point, and with it the corridor test's back edge (5 cm
  // behind the pose point): the arm's corner fell inside it and out again, the mode flipped
  // between motion to the goal and following 5 to 17 times in this half turn and back
  // (tick by tick, in the run: the robot stood turning to and fro for 120 s and ended
  // `stuck`). Driving to the goal, only hits ahead of the pose point count: at most the
  // two switches of a real decision and its end.
  const std::vector<Polygon> world{test::rotated_box(4.797, 5.266, 1.662, 0.2, -std::numbers::pi / 2),
                                   test::rotated_box(5.592, 5.997, 0.2, 1.591, -std::numbers::pi / 2),
                                   test::rotated_box(5.592, 4.535, 0.2, 1.591, -std::numbers::pi / 2),
                                   test::rotated_box(4.826, 1.731, 2.198, 0.2, std::numbers::pi),
                                   test::rotated_box(6.512, 6.073, 0.289, 0.575, controllers::deg_to_rad(-48.03))};
  const double axle_m = controllers::BodyFootprint{}.turn_centre_x_m;
  for (const double x : {6.60, 6.62, 6.64}) {
    for (const double y : {4.40, 4.42}) {
      INFO("start (" << x << ", " << y << "), yaw 1.4 rad");
      auto avoider = tangent_bug_in(controllers::Workspace{{0, 0}, {8, 9}});
      const Eigen::Vector2d axle = Eigen::Vector2d(x, y) + axle_m * Eigen::Vector2d(std::cos(1.4), std::sin(1.4));
      // From 1.4 rad down to -1.45 rad (the goal's bearing) in 100 ticks, and back.
      int switches = 0;
      std::string last(avoider.mode());
      for (int k = 0; k <= 200; ++k) {
        const double yaw = 1.4 - 0.0285 * (k <= 100 ? k : 200 - k);
        const Pose2 pose{axle.x() - axle_m * std::cos(yaw), axle.y() - axle_m * std::sin(yaw), yaw};
        avoider.step(pose, test::synthetic_scan(pose, world), {7.064, 0.878}, k * 0.05);
        const std::string mode(avoider.mode());
        if (mode != last) ++switches;
        last = mode;
      }
      CHECK(switches <= 2);
    }
  }
}
