#include "sim/metrics/ambusher.hpp"

#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

using namespace protean::sim::metrics;
using Catch::Matchers::WithinAbs;

TEST_CASE("the ambusher's spot covers the most crossings, nearest the line among equals",
          "[metrics][adversary][ambush]") {
  // Radius 0.3: [-0.5, 0.1] covers -0.5, -0.1, 0 (centre -0.25); [-0.1, 0.5] covers -0.1,
  // 0, 0.2 (centre 0.05); no spot covers four. The second is nearer the line.
  const auto aim = best_aim({0.9, 0.2, -0.1, 0.0, -0.5}, 0.3);
  REQUIRE(aim);
  CHECK(aim->covered == 3);
  CHECK_THAT(aim->offset_m, WithinAbs(0.05, 1e-12));
  CHECK_FALSE(best_aim({}, 0.3));
}

TEST_CASE("an ambusher on a scripted square patrol, worked by hand", "[metrics][adversary][ambush]") {
  // A 4 m square, sections from 1 m to 3 m every 0.5 m: 5 per side, 20 in all. Four laps
  // at 1 m/s starting at 0, 20, 45 and 65 s. Lap 1 drives on the line; laps 2-4 drive
  // their first three sides 0.7 m to the left of it and the last side on it.
  const std::vector<Eigen::Vector2d> square{{0, 0}, {0, 4}, {4, 4}, {4, 0}};
  Ambusher ambusher({square, 0.5, 1.0, 0.3});
  REQUIRE(ambusher.sections().size() == 20);
  CHECK(ambusher.sections()[6].side == 1);
  CHECK_THAT(ambusher.sections()[6].along_m, WithinAbs(1.5, 1e-12));
  CHECK((ambusher.sections()[6].point_m - Eigen::Vector2d(1.5, 4.0)).norm() < 1e-12);
  const std::vector<double> lap_start_s{0.0, 20.0, 45.0, 65.0};
  for (std::int64_t lap = 1; lap <= 4; ++lap) {
    for (std::size_t side = 0; side < 4; ++side) {
      const Eigen::Vector2d a = square[side], b = square[(side + 1) % 4];
      const Eigen::Vector2d u = (b - a) / 4.0, left(-u.y(), u.x());
      const double offset = lap >= 2 && side <= 2 ? 0.7 : 0.0;
      for (int k = 0; k <= 80; ++k) {
        const double s = 0.05 * k;
        ambusher.observe(a + u * s + left * offset, lap_start_s[lap - 1] + 4.0 * side + s, (side + 1) % 4, lap);
      }
    }
  }
  const AmbushReport report = ambush_report(ambusher, lap_start_s);
  CHECK(report.sections == 20);
  REQUIRE(report.in_sample);
  REQUIRE(report.out_of_sample);
  // In-sample, on the first three sides the offsets are 0, 0.7, 0.7, 0.7: the spot at 0.7
  // holds 3 of 4 (0.75); the last side's hit all 4. Weakest: the first with the highest,
  // side 3 at 1 m; median of fifteen 0.75 and five 1: 0.75.
  CHECK(report.in_sample->weakest_hit == 1.0);
  CHECK(report.in_sample->median_hit == 0.75);
  CHECK(report.in_sample->weakest.side == 3);
  CHECK(report.in_sample->weakest.along_m == 1.0);
  // Out-of-sample: learnt on laps 1-2 (0 and 0.7 tie: the aim nearest the line, 0),
  // scored on laps 3-4, both at 0.7: the first three sides hit none, the last both.
  CHECK(report.out_of_sample->weakest_hit == 1.0);
  CHECK(report.out_of_sample->median_hit == 0.0);
  CHECK(report.out_of_sample->weakest.side == 3);
  // Arrival times: every lap reaches each section the same time after its start (sd 0);
  // the times between passes are 20, 25, 20 s: sd sqrt(((5/3)^2 * 2 + (10/3)^2) / 2).
  CHECK_THAT(*report.arrival_sd_median_s, WithinAbs(0.0, 1e-9));
  CHECK_THAT(*report.interval_sd_median_s, WithinAbs(std::sqrt((2.0 * 25.0 / 9.0 + 100.0 / 9.0) / 2.0), 1e-9));
  CHECK_THAT(*report.weakest_interval_sd_s, WithinAbs(2.886751, 1e-6));
}

TEST_CASE(
    "an ambusher counts a lap's first forward crossing of a section and scores the miss of a lap that never crosses",
    "[metrics][adversary][ambush]") {
  // One side from (0,0) to (0,4) with a section at 2 m (margin 2, so only that one). Lap 1
  // crosses at x = -0.1, backs over it and crosses again at x = -0.9: the first counts.
  // Lap 2 never reaches the section. In-sample the aim holds lap 1 only: 1/2.
  Ambusher ambusher({{{0, 0}, {0, 4}}, 0.5, 2.0, 0.3});
  REQUIRE(ambusher.sections().size() == 2);  // one on each direction of the two-waypoint contour
  ambusher.observe({0.1, 1.9}, 1.0, 1, 1);
  ambusher.observe({0.1, 2.1}, 2.0, 1, 1);  // crosses at x = 0.1: offset -0.1 (left of +y is -x)
  ambusher.observe({0.9, 1.8}, 3.0, 1, 1);
  ambusher.observe({0.9, 2.2}, 4.0, 1, 1);  // crosses again at x = 0.9: not counted
  ambusher.observe({0.0, 1.0}, 5.0, 1, 2);
  const auto& passes = ambusher.passes()[0];
  REQUIRE(passes.size() == 1);
  CHECK_THAT(passes[0].offset_m, WithinAbs(-0.1, 1e-12));
  CHECK_THAT(passes[0].t_s, WithinAbs(1.5, 1e-12));
  const AmbushReport report = ambush_report(ambusher, {0.0, 4.5});
  CHECK(report.in_sample->weakest_hit == 0.5);
  CHECK(report.out_of_sample->weakest_hit == 0.0);  // learnt on lap 1, lap 2 has no crossing
}
