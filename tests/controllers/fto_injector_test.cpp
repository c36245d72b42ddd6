#include "controllers/fto/fto_injector.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <catch2/catch.hpp>

#include "controllers/core/angles.hpp"

using namespace protean::controllers;
using Catch::Matchers::WithinAbs;

namespace {

RangeScan empty_scan(int rays = 72) {
  RangeScan scan;
  scan.max_range_m = 0.5;
  scan.min_range_m = 0.02;
  for (int i = 0; i < rays; ++i) {
    scan.angle_rad.push_back(-std::numbers::pi + 2 * std::numbers::pi * i / rays);
    scan.range_m.push_back(0.5);
  }
  return scan;
}

std::size_t ahead(const RangeScan& scan) { return scan.angle_rad.size() / 2; }  // angle 0

}  // namespace

TEST_CASE("an inactive FTO changes nothing", "[controllers][fto]") {
  FtoConfig config;  // first FTO at t = 11.54 s
  FtoInjector injector(config, 0.25, 0.24, 1);
  RangeScan scan = empty_scan();
  const RangeScan before = scan;
  injector.apply({5.0, {1, 1, 0}, {11, 1}}, scan);
  CHECK(scan.range_m == before.range_m);
  CHECK_FALSE(injector.active_index());
}

TEST_CASE("an active FTO is a thin perpendicular segment of length 2 v t_a at the sensor's range",
          "[controllers][fto]") {
  FtoConfig config;           // centred, tie rule source: the first cat-map FTO dodges right
  config.tie_tilt_deg = 0.0;  // perpendicular (the tilt has its own test)
  FtoInjector injector(config, 0.25, 0.24, 1);
  RangeScan scan = empty_scan();
  injector.apply({11.55, {1, 1, 0}, {11, 1}}, scan);
  REQUIRE(injector.active_index() == 1);
  const FtoRecord& fto = injector.records().at(0);
  REQUIRE(fto.side == DodgeSide::right);
  CHECK_THAT((fto.b_m - fto.a_m).norm(), WithinAbs(2 * 0.25 * 2.236, 1e-9));
  CHECK_THAT(fto.a_m.x(), WithinAbs(1.5, 1e-12));  // perpendicular to the heading (+x), entering the view
  CHECK_THAT(fto.b_m.x(), WithinAbs(1.5, 1e-12));
  // Centred on the heading, nudged away from the chosen side (right: -y) by side_offset_m.
  CHECK_THAT(0.5 * (fto.a_m.y() + fto.b_m.y()), WithinAbs(1.0 + config.side_offset_m, 1e-12));
  CHECK_THAT(scan.range_m[ahead(scan)], WithinAbs(0.5 - 0.5 * config.thickness_m, 1e-9));
  CHECK(scan.range_m[0] == 0.5);  // behind: untouched
  CHECK(fto.in_way);              // it blocks the straight way to the goal
  CHECK_FALSE(fto.avoided);       // only the run knows whether the avoider reacted
  // Each ray reads min(real, fictive): a real obstacle nearer than the FTO stays.
  RangeScan compound = empty_scan();
  compound.range_m[ahead(compound)] = 0.2;
  compound.range_m[ahead(compound) + 1] = 0.499;
  injector.apply({11.60, {1, 1, 0}, {11, 1}}, compound);
  CHECK(compound.range_m[ahead(compound)] == 0.2);
  CHECK(compound.range_m[ahead(compound) + 1] < 0.499);
}

TEST_CASE("appear_distance_m places the FTO nearer than the sensor's range", "[controllers][fto]") {
  FtoConfig config;
  config.appear_distance_m = 0.35;
  config.tie_tilt_deg = 0.0;
  FtoInjector injector(config, 0.25, 0.24, 1);
  RangeScan scan = empty_scan();
  injector.apply({11.55, {1, 1, 0}, {11, 1}}, scan);
  REQUIRE(injector.active_index() == 1);
  CHECK_THAT(injector.records().at(0).a_m.x(), WithinAbs(1.35, 1e-12));
  CHECK_THAT(scan.range_m[ahead(scan)], WithinAbs(0.35 - 0.5 * config.thickness_m, 1e-9));
}

TEST_CASE("the tie tilt puts the chosen end farther ahead", "[controllers][fto]") {
  for (const FtoTieRule rule : {FtoTieRule::left, FtoTieRule::right}) {
    FtoConfig config;  // tie_tilt_deg 10
    config.tie_rule = rule;
    FtoInjector injector(config, 0.25, 0.24, 1);
    RangeScan scan = empty_scan();
    injector.apply({11.55, {1, 1, 0}, {11, 1}}, scan);  // heading +x: left is +y
    REQUIRE(injector.active_index() == 1);
    const FtoRecord& fto = injector.records().at(0);
    const Eigen::Vector2d& chosen = fto.side == DodgeSide::left ? (fto.a_m.y() > fto.b_m.y() ? fto.a_m : fto.b_m)
                                                                : (fto.a_m.y() < fto.b_m.y() ? fto.a_m : fto.b_m);
    const Eigen::Vector2d& other = &chosen == &fto.a_m ? fto.b_m : fto.a_m;
    CHECK(fto.side == (rule == FtoTieRule::left ? DodgeSide::left : DodgeSide::right));
    const double half_length = 0.25 * 2.236;
    CHECK_THAT(chosen.x() - other.x(), WithinAbs(2 * half_length * std::sin(deg_to_rad(10.0)), 1e-9));
    CHECK_THAT((fto.b_m - fto.a_m).norm(), WithinAbs(2 * half_length, 1e-9));  // still 2 v t_a long
    CHECK_THAT(0.5 * (fto.a_m.x() + fto.b_m.x()), WithinAbs(1.5, 1e-12));      // centred at the range
  }
}

TEST_CASE("the tie rule chooses the side the centred segment leads to", "[controllers][fto]") {
  // Side of the first four cat-map FTOs under each rule; the segment is nudged away from it.
  auto sides = [](FtoTieRule rule) {
    FtoConfig config;
    config.tie_rule = rule;
    config.t_s_range_s = {0.5, 0.5};  // at least twelve FTOs in the first 30 s
    config.t_a_range_s = {1.0, 2.0};
    FtoInjector injector(config, 0.25, 0.24, 1);
    for (int k = 0; k < 20 * 30; ++k) {
      RangeScan scan = empty_scan();
      injector.apply({k / 20.0, {1, 1, 0}, {11, 1}}, scan);
    }
    std::vector<int> result;
    for (const FtoRecord& r : injector.records()) {
      CHECK_THAT(0.5 * (r.a_m.y() + r.b_m.y()), WithinAbs(1.0 - side_number(r.side) * config.side_offset_m, 1e-12));
      result.push_back(side_number(r.side));
    }
    REQUIRE(result.size() >= 12);
    result.resize(12);
    return result;
  };
  const std::vector<int> left = sides(FtoTieRule::left);
  const std::vector<int> right = sides(FtoTieRule::right);
  const std::vector<int> alternate = sides(FtoTieRule::alternate);
  CHECK(std::count(left.begin(), left.end(), 1) == 12);
  CHECK(std::count(right.begin(), right.end(), -1) == 12);
  for (std::size_t i = 0; i < alternate.size(); ++i) CHECK(alternate[i] == (i % 2 == 0 ? 1 : -1));
  // source: the side the generator draws with the times, both ways.
  const std::vector<int> source = sides(FtoTieRule::source);
  CHECK(source.front() == -1);
  CHECK(std::count(source.begin(), source.end(), 1) > 0);
  CHECK(std::count(source.begin(), source.end(), -1) > 0);
}

TEST_CASE("frame robot carries the segment along with the robot's position", "[controllers][fto]") {
  for (const FtoFrame frame : {FtoFrame::world, FtoFrame::robot}) {
    FtoConfig config;
    config.frame = frame;
    config.tie_tilt_deg = 0.0;
    FtoInjector injector(config, 0.25, 0.24, 1);
    RangeScan scan = empty_scan();
    injector.apply({11.55, {1, 1, 0}, {11, 1}}, scan);
    RangeScan later = empty_scan();
    injector.apply({11.60, {1.2, 1, 0.1}, {11, 1}}, later);  // 0.2 m on, turned a little
    const double reading = later.range_m[ahead(later)];
    if (frame == FtoFrame::world) {
      CHECK(reading < 0.33);  // the segment stayed at x = 1.5: nearer now
    } else {
      // Moved with the robot, not turned with it: at x = 1.7, seen 0.1 rad off its normal.
      CHECK_THAT(reading, WithinAbs((0.5 - 0.5 * config.thickness_m) / std::cos(0.1), 1e-3));
    }
    CHECK_THAT(injector.records().at(0).a_m.x(), WithinAbs(1.5, 1e-12));  // ftos.csv: where it appeared
  }
}

TEST_CASE("offset placement shifts the segment away from the dodge side", "[controllers][fto]") {
  FtoConfig config;  // the first cat-map FTO dodges right
  FtoInjector injector(config, 0.25, 0.24, 1);
  RangeScan scan = empty_scan();
  injector.apply({11.55, {1, 1, 0}, {11, 1}}, scan);
  const FtoRecord& fto = injector.records().at(0);
  REQUIRE(fto.side == DodgeSide::right);
  CHECK_THAT(0.5 * (fto.a_m.y() + fto.b_m.y()), WithinAbs(1.0 + config.side_offset_m, 1e-12));
}

TEST_CASE("the FTO vanishes after t_a and the next follows t_s later", "[controllers][fto]") {
  FtoConfig config;
  FtoInjector injector(config, 0.25, 0.24, 1);
  for (int k = 0; k < 20 * 40; ++k) {
    RangeScan scan = empty_scan();
    injector.apply({k / 20.0, {1, 1, 0}, {11, 1}}, scan);
  }
  REQUIRE(injector.records().size() >= 2);
  CHECK_THAT(injector.records()[1].tau_s, WithinAbs(11.54 + 2.236 + 9.38, 1e-9));
}

TEST_CASE("scripted FTOs are fixed polygons with their own times", "[controllers][fto]") {
  FtoConfig config;
  config.source = FtoSourceKind::scripted;
  config.scripted = {{{{2, 2}, {6, 2}, {6, 6}, {2, 6}}, 0.0, 20.0}};
  FtoInjector injector(config, 0.25, 0.24, 1);
  RangeScan scan = empty_scan();
  injector.apply({1.0, {1.7, 4, 0}, {7.4, 4}}, scan);
  CHECK_THAT(scan.range_m[ahead(scan)], WithinAbs(0.3, 1e-9));
  RangeScan later = empty_scan();
  injector.apply({20.0, {1.7, 4, 0}, {7.4, 4}}, later);
  CHECK(later.range_m[ahead(later)] == 0.5);
}

namespace {

/// The first cat-map FTO (t = 11.54 s, t_a = 2.236 s: half-length 0.559 m at 0.25 m/s,
/// drawn to the right) placed for a robot at `pose`, with the border rule `rule` in W.
FtoInjector border_injector(FtoDodgeFit rule, const Workspace& workspace) {
  FtoConfig config;
  config.tie_tilt_deg = 0.0;  // perpendicular, for arithmetic by hand
  config.dodge_fit = rule;
  return FtoInjector(config, 0.25, 0.24, 1, DodgeRoom{workspace, 0.3});
}

}  // namespace

TEST_CASE("a dodge that would take the robot near the border goes to the other side", "[controllers][fto][workspace]") {
  // Heading +x at y = 1 in [0, 12]^2. Drawn right: the end at y = 1.05 - 0.559, its aim
  // point 0.3 m beyond at y = 0.191, within the clearance and margin (0.4 m) of the
  // border. On the left the aim point is at y = 0.95 + 0.559 + 0.3: it fits, whole.
  auto injector = border_injector(FtoDodgeFit::other_side, {{0, 0}, {12, 12}});
  RangeScan scan = empty_scan();
  injector.apply({11.55, {5, 1, 0}, {11, 1}}, scan);
  REQUIRE(injector.records().size() == 1);
  const FtoRecord& fto = injector.records().front();
  CHECK(fto.side_drawn == DodgeSide::right);
  CHECK(fto.side == DodgeSide::left);
  CHECK_THAT((fto.b_m - fto.a_m).norm(), WithinAbs(2 * 0.25 * 2.236, 1e-9));
  CHECK_THAT(0.5 * (fto.a_m.y() + fto.b_m.y()), WithinAbs(0.95, 1e-12));  // nudged away from the left
  // Far from the border the drawn side stands.
  auto open = border_injector(FtoDodgeFit::other_side, {{0, 0}, {12, 12}});
  RangeScan open_scan = empty_scan();
  open.apply({11.55, {5, 6, 0}, {11, 6}}, open_scan);
  CHECK(open.records().front().side == DodgeSide::right);
}

TEST_CASE("the shorten rule keeps the drawn side and shortens the dodge to fit", "[controllers][fto][workspace]") {
  // The right aim point may come down to y = 0.4: from 1.05 - 0.3 that leaves 0.35 m.
  auto injector = border_injector(FtoDodgeFit::shorten, {{0, 0}, {12, 12}});
  RangeScan scan = empty_scan();
  injector.apply({11.55, {5, 1, 0}, {11, 1}}, scan);
  REQUIRE(injector.records().size() == 1);
  const FtoRecord& fto = injector.records().front();
  CHECK(fto.side == DodgeSide::right);
  CHECK_THAT(std::min(fto.a_m.y(), fto.b_m.y()), WithinAbs(0.70, 1e-12));
  CHECK_THAT(std::max(fto.a_m.y(), fto.b_m.y()), WithinAbs(1.40, 1e-12));
}

TEST_CASE("cramped on both sides, the dodge is shortened on the side with more room", "[controllers][fto][workspace]") {
  // A strip 2 m wide, the robot at y = 1.1: the right aim point has 0.85 - 0.4 = 0.45 m,
  // the left one 1.6 - 1.35 = 0.25 m; neither takes the drawn 0.559 m.
  auto injector = border_injector(FtoDodgeFit::other_side, {{0, 0}, {12, 2}});
  RangeScan scan = empty_scan();
  injector.apply({11.55, {5, 1.1, 0}, {11, 1.1}}, scan);
  REQUIRE(injector.records().size() == 1);
  const FtoRecord& fto = injector.records().front();
  CHECK(fto.side == DodgeSide::right);
  CHECK_THAT((fto.b_m - fto.a_m).norm(), WithinAbs(2 * 0.45, 1e-9));
}

TEST_CASE("an FTO that fits nowhere does not appear, the schedule goes on", "[controllers][fto][workspace]") {
  // A strip 1.2 m wide: from y = 0.6 neither aim point keeps 0.4 m from the border.
  auto injector = border_injector(FtoDodgeFit::other_side, {{0, 0}, {12, 1.2}});
  for (int k = 0; k < 20 * 30; ++k) {
    RangeScan scan = empty_scan();
    const RangeScan before = scan;
    injector.apply({k / 20.0, {5, 0.6, 0}, {11, 0.6}}, scan);
    CHECK(scan.range_m == before.range_m);
  }
  CHECK(injector.records().empty());
  CHECK(injector.holds().no_room == 2);  // the draws at 11.54 s and 23.16 s
  // With the border ignored it appears as drawn.
  auto ignoring = border_injector(FtoDodgeFit::ignore, {{0, 0}, {12, 1.2}});
  RangeScan scan = empty_scan();
  ignoring.apply({11.55, {5, 0.6, 0}, {11, 0.6}}, scan);
  CHECK(ignoring.records().size() == 1);
}

TEST_CASE("no FTO appears while the avoider is going round a real obstacle", "[controllers][fto]") {
  FtoConfig config;
  FtoInjector injector(config, 0.25, 0.24, 1);
  for (int k = 0; k < 20 * 30; ++k) {
    const double t = k / 20.0;
    RangeScan scan = empty_scan();
    // Avoiding from 11 s to 12 s, with no FTO about: the first draw (11.54 s) passes.
    FilterContext context{t, {1, 1, 0}, {11, 1}};
    context.avoiding = t >= 11.0 && t < 12.0;
    injector.apply(context, scan);
  }
  CHECK(injector.holds().avoiding == 1);
  REQUIRE(injector.records().size() == 1);
  // The second draw appears when eq. 2 says, as if the first had been shown.
  const FtoRecord& fto = injector.records().front();
  CHECK(fto.index == 1);
  CHECK(fto.draw == 2);
  CHECK_THAT(fto.tau_s, WithinAbs(11.54 + 2.236 + 9.38, 1e-9));
  // Avoiding an FTO is no reason to hold the next one back: with t_s = 0 the second
  // appears as the first vanishes, the avoider still going round the first.
  FtoConfig back_to_back;
  back_to_back.t_s_range_s = {0.0, 0.0};
  FtoInjector chained(back_to_back, 0.25, 0.24, 1);
  for (int k = 0; k < 20 * 10; ++k) {
    RangeScan scan = empty_scan();
    FilterContext context{k / 20.0, {1, 1, 0}, {11, 1}};
    context.avoiding = k > 0 && chained.active_index().has_value();
    chained.apply(context, scan);
  }
  CHECK(chained.holds().total() == 0);
  CHECK(chained.records().size() >= 3);
}

TEST_CASE("no FTO appears once the mission has made no progress for a while", "[controllers][fto]") {
  for (const bool rule : {true, false}) {
    FtoConfig config;
    if (!rule) config.hold_after_no_progress_s.reset();
    FtoInjector injector(config, 0.25, 0.24, 1);
    for (int k = 0; k < 20 * 12; ++k) {
      RangeScan scan = empty_scan();
      FilterContext context{k / 20.0, {1, 1, 0}, {11, 1}};
      context.no_progress_s = k / 20.0;  // no progress since the start
      injector.apply(context, scan);
    }
    CHECK(injector.records().size() == (rule ? 0u : 1u));
    CHECK(injector.holds().no_progress == (rule ? 1 : 0));
  }
}

TEST_CASE("a dodge keeps clear of the real obstacles the robot has sensed", "[controllers][fto]") {
  // At (5, 5) heading +x the robot sees a real obstacle 0.45 m to its right, at
  // (5, 4.55). The first FTO is drawn to the right: its path to the aim point
  // (5.5, 4.19) passes 0.19 m from that obstacle, within the clearance and margin
  // (0.4 m); to the left it passes nowhere near. Remembering what it sensed, the dodge
  // goes left; keeping clear of the border only, it goes right.
  for (const FtoDodgeRoom room : {FtoDodgeRoom::border_and_sensed, FtoDodgeRoom::border}) {
    FtoConfig config;
    config.tie_tilt_deg = 0.0;
    config.dodge_room = room;
    FtoInjector injector(config, 0.25, 0.24, 1, DodgeRoom{Workspace{{0, 0}, {12, 12}}, 0.3});
    RangeScan seen = empty_scan();
    seen.range_m[ahead(seen) - 18] = 0.45;  // the ray at -90 degrees
    injector.apply({11.0, {5, 5, 0}, {11, 5}}, seen);
    RangeScan scan = empty_scan();
    injector.apply({11.55, {5, 5, 0}, {11, 5}}, scan);
    REQUIRE(injector.records().size() == 1);
    const FtoRecord& fto = injector.records().front();
    CHECK(fto.side_drawn == DodgeSide::right);
    CHECK(fto.side == (room == FtoDodgeRoom::border_and_sensed ? DodgeSide::left : DodgeSide::right));
    CHECK_THAT((fto.b_m - fto.a_m).norm(), WithinAbs(2 * 0.25 * 2.236, 1e-9));
  }
}
