#include "controllers/avoiders/loop_detector.hpp"

#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "controllers/core/types.hpp"

using namespace protean::controllers;

namespace {
/// Walks a circle of radius r round the origin (counter-clockwise) in 1 cm steps for
/// `turns` turns; returns the first loop closed.
std::optional<ClosedLoop> walk_circle(LoopDetector& detector, double r, double turns) {
  const double step = 0.01 / r;
  for (double a = 0.0; a < turns * 2 * std::numbers::pi; a += step) {
    const Eigen::Vector2d p(r * std::cos(a), r * std::sin(a));
    const double t = a * r / 0.25;
    if (a == 0.0) {
      detector.start(p, a + std::numbers::pi / 2, t);
      continue;
    }
    if (auto loop = detector.update(p, wrap_angle(a + std::numbers::pi / 2), t)) return loop;
  }
  return std::nullopt;
}
}  // namespace

TEST_CASE("a loop closes when the path comes back on itself heading the same way", "[controllers][loop]") {
  LoopDetector detector;
  CHECK_FALSE(walk_circle(detector, 1.0, 0.9));
  LoopDetector again;
  const auto loop = walk_circle(again, 1.0, 1.5);
  REQUIRE(loop);
  // Closed within the return radius of a full turn (2 pi m).
  CHECK(loop->path_m > 2 * std::numbers::pi - 0.25);
  CHECK(loop->path_m <= 2 * std::numbers::pi + 0.01);
  CHECK(loop->since_s == 0.0);
}

TEST_CASE("no loop: a straight path, a path that comes back the other way, a small circle within the leave radius",
          "[controllers][loop]") {
  LoopDetector straight;
  straight.start({0, 0}, 0, 0);
  for (int i = 1; i < 1000; ++i) CHECK_FALSE(straight.update({0.01 * i, 0}, 0, i));

  // Out and back along a corridor 0.15 m wide: near its own track, heading the other way.
  LoopDetector back;
  back.start({0, 0}, 0, 0);
  bool closed = false;
  for (int i = 1; i <= 300; ++i) closed = closed || back.update({0.01 * i, 0}, 0, i).has_value();
  for (int i = 300; i >= 0; --i)
    closed = closed || back.update({0.01 * i, 0.15}, std::numbers::pi, 600 - i).has_value();
  CHECK_FALSE(closed);

  // Turning on the spot or circling within 0.3 m never left the start's neighbourhood.
  LoopDetector small;
  CHECK_FALSE(walk_circle(small, 0.25, 3.0));
}

TEST_CASE("stopping forgets the path, starting again watches afresh", "[controllers][loop]") {
  LoopDetector detector;
  CHECK_FALSE(detector.running());
  CHECK_FALSE(detector.update({0, 0}, 0, 0));
  detector.start({1, 0}, std::numbers::pi / 2, 0);
  CHECK(detector.running());
  detector.stop();
  CHECK_FALSE(detector.running());
}

TEST_CASE("going to and fro over the same ground is no loop: a loop goes round", "[controllers][loop]") {
  // Facing +x all the while: 1 m forward, 1 m back (creeping, as the speed guard's reflex
  // does), and forward again. The way it faces is the same at every point; backing, the
  // way it goes is not; forward again it repeats itself, but round no area.
  LoopDetector detector;
  detector.start({0, 0}, 0.0, 0.0);
  double t = 0.0;
  for (int pass = 0; pass < 4; ++pass) {
    for (int k = 1; k <= 400; ++k) {
      const double x = pass % 2 == 0 ? k * 0.0025 : 1.0 - k * 0.0025;
      CHECK_FALSE(detector.update({x, 0.0}, 0.0, t += 0.05));
    }
  }
  // A loop round a post, 0.35 m from it (0.38 m^2), is one.
  LoopDetector round;
  CHECK(walk_circle(round, 0.35, 1.5));
}
