#include "sim/metrics/team_ambusher.hpp"

#include <functional>
#include <vector>

#include <catch2/catch.hpp>

using namespace protean::sim::metrics;
using Catch::Matchers::WithinAbs;

namespace {

/// Drives `laps` laps of `loop` at 1 m/s past `ambusher`, each side at the offset
/// offset(lap, side) to the left of its line.
void drive(Ambusher& ambusher, const std::vector<Eigen::Vector2d>& loop, std::int64_t laps,
           const std::function<double(std::int64_t, std::size_t)>& offset) {
  double t = 0.0;
  for (std::int64_t lap = 1; lap <= laps; ++lap) {
    for (std::size_t side = 0; side < loop.size(); ++side) {
      const Eigen::Vector2d a = loop[side], b = loop[(side + 1) % loop.size()];
      const Eigen::Vector2d u = (b - a) / (b - a).norm(), left(-u.y(), u.x());
      for (int k = 0; k <= 80; ++k, t += 0.05)
        ambusher.observe(a + u * 0.05 * k + left * offset(lap, side), t, (side + 1) % loop.size(), lap);
    }
  }
}

}  // namespace

TEST_CASE("the ambusher who watches a team of two, worked by hand", "[metrics][adversary][ambush][team]") {
  // A 4 m square, sections every 0.5 m from 1 m to 3 m of each side: 20. Robot 1 goes the
  // same way round from the opposite corner, so its sides are robot 0's and its sections
  // too. Robot 0 does 3 laps: laps 1 and 2 on the line, lap 3 0.7 m to the left. Robot 1
  // does 4: 0.7 m to the left but on the line in lap 2, and in lap 3 on its second side
  // (robot 0's last, from (4, 0) to (0, 0)); its lap 4, on the line, is past the 3 rounds
  // every robot completed and does not count.
  const std::vector<Eigen::Vector2d> loop0{{0, 0}, {0, 4}, {4, 4}, {4, 0}};
  const std::vector<Eigen::Vector2d> loop1{{4, 4}, {4, 0}, {0, 0}, {0, 4}};
  Ambusher a0({loop0, 0.5, 1.0, 0.3}), a1({loop1, 0.5, 1.0, 0.3});
  drive(a0, loop0, 3, [](std::int64_t lap, std::size_t) { return lap == 3 ? 0.7 : 0.0; });
  drive(a1, loop1, 4, [](std::int64_t lap, std::size_t side) {
    if (lap == 2 || lap == 4 || (lap == 3 && side == 1)) return 0.0;
    return 0.7;
  });
  const std::vector<const Ambusher*> ambushers{&a0, &a1};
  const std::vector<std::int64_t> laps{3, 4};
  const TeamAmbushReport report = team_ambush_report(ambushers, laps);
  CHECK(report.sections == 20);
  REQUIRE(report.in_sample);
  REQUIRE(report.out_of_sample);
  // In sample, at most sections the crossings are 0, 0, 0.7 (robot 0) and 0.7, 0, 0.7
  // (robot 1): three and three, and the spot nearest the line is at 0. Rounds 1 and 2
  // are hit, round 3 is not: 2/3; 3 of the 6 passages: 1/2. On robot 0's last side robot
  // 1 crosses on the line in round 3 too: every round is hit, and 4 of 6 passages. The
  // weakest is that side's first section, 1 m from (4, 0); the median is 2/3 (15 of 20).
  CHECK(report.in_sample->weakest_round_hit == 1.0);
  CHECK_THAT(report.in_sample->weakest_passage_hit, WithinAbs(4.0 / 6.0, 1e-12));
  CHECK_THAT(report.in_sample->median_round_hit, WithinAbs(2.0 / 3.0, 1e-12));
  CHECK((report.in_sample->weakest_m - Eigen::Vector2d(3.0, 0.0)).norm() < 1e-12);
  // Out of sample: learnt on round 1 (0 and 0.7: the spot at 0), scored on rounds 2 and 3.
  // Most sections: round 2 hit, round 3 not (1/2), and 2 of 4 passages (1/2); robot 0's
  // last side: both rounds, 3 of 4 passages.
  CHECK(report.out_of_sample->weakest_round_hit == 1.0);
  CHECK_THAT(report.out_of_sample->weakest_passage_hit, WithinAbs(0.75, 1e-12));
  CHECK_THAT(report.out_of_sample->median_round_hit, WithinAbs(0.5, 1e-12));
}

TEST_CASE("the team's ambusher with one robot scores that robot's laps", "[metrics][adversary][ambush][team]") {
  // A robot alone: a round is its lap, so the round hit and the passage hit are the
  // single-robot ambusher's weakest hit.
  const std::vector<Eigen::Vector2d> loop{{0, 0}, {0, 4}, {4, 4}, {4, 0}};
  Ambusher a({loop, 0.5, 1.0, 0.3});
  drive(a, loop, 4, [](std::int64_t lap, std::size_t side) { return lap >= 2 && side <= 2 ? 0.7 : 0.0; });
  const std::vector<const Ambusher*> ambushers{&a};
  const std::vector<std::int64_t> laps{4};
  const TeamAmbushReport team = team_ambush_report(ambushers, laps);
  const AmbushReport alone = ambush_report(a, {0.0, 16.0, 32.0, 48.0});
  REQUIRE(team.in_sample);
  REQUIRE(alone.in_sample);
  CHECK(team.in_sample->weakest_round_hit == alone.in_sample->weakest_hit);
  CHECK(team.in_sample->weakest_passage_hit == alone.in_sample->weakest_hit);
  CHECK(team.in_sample->median_round_hit == alone.in_sample->median_hit);
  CHECK(team.out_of_sample->weakest_round_hit == alone.out_of_sample->weakest_hit);
  CHECK(team.out_of_sample->median_round_hit == alone.out_of_sample->median_hit);
  // No laps, no score.
  const std::vector<std::int64_t> none{0};
  CHECK_FALSE(team_ambush_report(ambushers, none).in_sample);
}
