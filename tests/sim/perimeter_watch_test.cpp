// Penetration detection and section idleness from recorded centres, on cases worked by
// hand (docs/metrics.md, "Penetration detection and section idleness").
#include "sim/metrics/perimeter_watch.hpp"

#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

using namespace protean::sim::metrics;
using Catch::Matchers::WithinAbs;

namespace {

/// A robot going round the square (0,0)-(4,4) counter-clockwise from (0,0) at 1 m/s,
/// starting `head_m` along it, sampled every 0.05 s from 0 to `end_s`.
RobotTrack round_square(double head_m, double end_s) {
  RobotTrack track;
  for (int i = 0; i * 0.05 <= end_s + 1e-9; ++i) {
    const double t = i * 0.05;
    const double s = std::fmod(head_m + t, 16.0);
    const int side = static_cast<int>(s / 4.0);
    const double u = s - 4.0 * side;
    const Eigen::Vector2d corners[] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
    const Eigen::Vector2d along[] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    track.push_back({t, corners[side] + u * along[side]});
  }
  return track;
}

const std::vector<Eigen::Vector2d> kSquare{{0, 0}, {4, 0}, {4, 4}, {0, 4}};

}  // namespace

TEST_CASE("perimeter watch: a pass by a place is one watch, and overlapping robots' are merged", "[metrics][team]") {
  // Along y = 0 at 1 m/s, t = x + 5: within 0.55 m of (0, 0.3) while |x| <= 0.461, so the
  // samples at x = -0.4 .. 0.4 (t = 4.6 .. 5.4), closest at x = 0.
  RobotTrack line;
  for (int i = 0; i <= 100; ++i) line.push_back({0.1 * i, {-5.0 + 0.1 * i, 0.0}});
  const std::vector<RobotTrack> one{line};
  const auto w = watches_of({0.0, 0.3}, one, 0.55);
  REQUIRE(w.size() == 1);
  CHECK_THAT(w[0].from_s, WithinAbs(4.6, 1e-9));
  CHECK_THAT(w[0].to_s, WithinAbs(5.4, 1e-9));
  CHECK_THAT(w[0].closest_s, WithinAbs(5.0, 1e-9));
  CHECK_THAT(w[0].closest_m, WithinAbs(0.3, 1e-9));
  // A second robot 0.5 s behind on y = 0.1, within range while |x| <= 0.512 (t = 5.0 ..
  // 6.0): its watch overlaps, so one watch, to 6.0 s, and its closer pass (0.2 m) is the
  // closest.
  RobotTrack behind;
  for (int i = 0; i <= 100; ++i) behind.push_back({0.1 * i, {-5.5 + 0.1 * i, 0.1}});
  const std::vector<RobotTrack> two{line, behind};
  const auto m = watches_of({0.0, 0.3}, two, 0.55);
  REQUIRE(m.size() == 1);
  CHECK_THAT(m[0].to_s, WithinAbs(6.0, 1e-9));
  CHECK_THAT(m[0].closest_s, WithinAbs(5.5, 1e-9));
  CHECK_THAT(m[0].closest_m, WithinAbs(0.2, 1e-9));
}

TEST_CASE("perimeter watch: the two intruders' detection worked by hand", "[metrics][team]") {
  const std::vector<Watch> w{{10, 11, 10.5, 0}, {30, 31, 30.5, 0}, {33, 34, 33.5, 0}};
  // Random start on [0, 45] (T = 5): detected on [5, 11], [25, 31] and [28, 34]: 6 + 9.
  CHECK_THAT(*ppd_random_start(w, 0, 50, 5), WithinAbs(15.0 / 45.0, 1e-12));
  // T = 25: every start in [0, 25] meets a watch.
  CHECK_THAT(*ppd_random_start(w, 0, 50, 25), WithinAbs(1.0, 1e-12));
  CHECK_FALSE(ppd_random_start(w, 0, 50, 50));
  // Full knowledge, T = 5: starts at 11 (next at 30: missed), 31 (next at 33: caught) and
  // 34 (none after it: missed).
  CHECK_THAT(*ppd_full_knowledge(w, 0, 50, 5), WithinAbs(1.0 / 3.0, 1e-12));
  // T = 19: 11 is caught too; 34 + 19 > 50 is past the span and not counted.
  CHECK_THAT(*ppd_full_knowledge(w, 0, 50, 19), WithinAbs(1.0, 1e-12));
  CHECK_FALSE(ppd_full_knowledge({}, 0, 50, 5));
}

TEST_CASE("perimeter watch: sections of a square contour", "[metrics][team]") {
  const auto s = contour_sections(kSquare, 0.5);
  REQUIRE(s.size() == 32);
  CHECK_THAT(s[0].place_m.x(), WithinAbs(0.25, 1e-12));
  CHECK_THAT(s[8].place_m.x(), WithinAbs(4.0, 1e-12));
  CHECK_THAT(s[8].place_m.y(), WithinAbs(0.25, 1e-12));
  CHECK_THAT(s[31].place_m.y(), WithinAbs(0.25, 1e-12));
  CHECK(contour_sections(kSquare, 0.6).size() == 27);  // round(16 / 0.6)
  CHECK_THROWS(contour_sections(std::vector<Eigen::Vector2d>{{0, 0}}, 0.5));
}

TEST_CASE("perimeter watch: one robot and two round a square, worked by hand", "[metrics][team]") {
  // Lap 16 s. Within 0.32 m of a mid-side place for 0.6 s of each lap (samples every
  // 0.05 s at +-0.3 s of the pass). Section 4 lies at s = 2.25 m: passes at 2.25, 18.25
  // and 34.25 s of [0, 48].
  const std::vector<RobotTrack> one{round_square(0.0, 48.0)};
  const auto a = perimeter_watch(kSquare, 0.5, one, 0.32, 4.0, 0.0, 48.0);
  const auto& s4 = a.sections[4];
  CHECK(s4.watches == 3);
  CHECK_THAT(*s4.idleness_mean_s, WithinAbs(16.0, 1e-9));
  CHECK_THAT(*s4.idleness_worst_s, WithinAbs(16.0, 1e-9));
  // Random start on [0, 44]: detected on [0, 2.55], [13.95, 18.55], [29.95, 34.55].
  CHECK_THAT(*s4.ppd_random, WithinAbs((2.55 + 4.6 + 4.6) / 44.0, 1e-9));
  // Full knowledge: each pass is followed by 15.4 s unwatched, more than T = 4.
  CHECK(*s4.ppd_full_knowledge == 0.0);
  const auto longer = perimeter_watch(kSquare, 0.5, one, 0.32, 16.0, 0.0, 48.0);
  CHECK(*longer.sections[4].ppd_full_knowledge == 1.0);  // 15.4 s < 16 s
  CHECK_THAT(*a.idleness_worst_s, WithinAbs(16.0, 1e-9));
  CHECK(a.unwatched_sections == 0);
  // Two robots half a lap apart: every section is passed every 8 s, and a full-knowledge
  // intruder who needs 8 s is always caught (7.4 s unwatched).
  const std::vector<RobotTrack> team{round_square(0.0, 48.0), round_square(8.0, 48.0)};
  const auto b = perimeter_watch(kSquare, 0.5, team, 0.32, 8.0, 0.0, 48.0);
  CHECK_THAT(*b.idleness_mean_s, WithinAbs(8.0, 1e-9));
  CHECK_THAT(*b.idleness_worst_s, WithinAbs(8.0, 1e-9));
  CHECK(*b.ppd_full_knowledge == 1.0);
  // No robot: nothing watched, PPD 0 for both intruders.
  const std::vector<RobotTrack> none{RobotTrack{{0.0, {10, 10}}, {48.0, {10, 10}}}};
  const auto c = perimeter_watch(kSquare, 0.5, none, 0.32, 4.0, 0.0, 48.0);
  CHECK(*c.ppd_random == 0.0);
  CHECK(*c.ppd_full_knowledge == 0.0);
  CHECK(c.unwatched_sections == 32);
  CHECK_FALSE(c.idleness_worst_s);
}

TEST_CASE("perimeter watch: a pass is timed where the centre's nearest point on the loop crosses a middle",
          "[metrics][team]") {
  // 1 m outside the square's bottom side, along it at 1 m/s: the nearest points run along
  // the side, so sections 0 .. 7 (middles at x = 0.25 .. 3.75) are passed at t = x, as a
  // dodge off the contour still passes them. 3 m out, beyond the 2 m corridor: no pass.
  RobotTrack beside, far;
  for (int i = 0; i <= 40; ++i) {
    beside.push_back({0.1 * i, {0.1 * i, -1.0}});
    far.push_back({0.1 * i, {0.1 * i, -3.0}});
  }
  const std::vector<RobotTrack> one{beside};
  const auto passes = section_passes(kSquare, 32, one, kPassCorridorM);
  for (int k = 0; k < 8; ++k) {
    REQUIRE(passes[k].size() == 1);
    CHECK_THAT(passes[k][0], WithinAbs(0.25 + 0.5 * k, 1e-9));
  }
  for (int k = 8; k < 32; ++k) CHECK(passes[k].empty());
  const std::vector<RobotTrack> none{far};
  for (const auto& p : section_passes(kSquare, 32, none, kPassCorridorM)) CHECK(p.empty());
  // Back the other way, and across the loop's start: from x = 0.9 on the bottom side to
  // the corner (0, 0) and up the left side to y = 1.1 (s from 0.9 down through 0 to 14.9
  // m, the short way round): sections 1, 0, 31 and 30 (middles 0.75, 0.25, 15.75 and
  // 15.25 m) are passed at 0.15, 0.65, 1.15 and 1.65 s.
  RobotTrack back;
  for (int i = 0; i <= 20; ++i) {
    const double s = 0.9 - 0.1 * i;
    back.push_back({0.1 * i, s >= 0 ? Eigen::Vector2d(s, 0) : Eigen::Vector2d(0, -s)});
  }
  const std::vector<RobotTrack> round{back};
  const auto turned = section_passes(kSquare, 32, round, kPassCorridorM);
  REQUIRE((turned[1].size() == 1 && turned[0].size() == 1 && turned[31].size() == 1 && turned[30].size() == 1));
  CHECK_THAT(turned[1][0], WithinAbs(0.15, 1e-9));
  CHECK_THAT(turned[0][0], WithinAbs(0.65, 1e-9));
  CHECK_THAT(turned[31][0], WithinAbs(1.15, 1e-9));
  CHECK_THAT(turned[30][0], WithinAbs(1.65, 1e-9));
}
