#pragma once
// The learning ambusher of ambusher.hpp facing a whole team: one ambusher at each
// cross-section who learns from the crossings of every robot that passes there and is
// hit by any of them.
//
// A section is a place on a side of the contour, matched between robots by its place
// exactly (the side's two waypoints and the distance along it: a robot's waypoints are
// the loop's, started elsewhere, so its sections are robot 0's). The rounds are the laps
// 1..L that every robot completed (L the fewest laps of any robot); round l holds each
// robot's crossing in its lap l. At a section, with the robots that have it:
// * the spot is best_aim of the learning rounds' crossings, pooled over the robots;
// * the round hit is the share of the scored rounds in which any robot's crossing lies
//   within the spot;
// * the passage hit is the share of the scored robot-laps whose crossing lies within the
//   spot (a robot-lap with no crossing is missed).
// In sample: learnt and scored on rounds 1..L. Out of sample: learnt on 1..L/2 and scored
// on L/2 + 1..L. The weakest section is the first of the highest round hit. Worked by
// hand in tests/sim/team_ambusher_test.cpp; definitions in docs/metrics.md.

#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "sim/metrics/ambusher.hpp"

namespace protean::sim::metrics {

struct TeamAmbushReport {
  std::size_t sections = 0;  ///< sections that at least one robot has
  struct Score {
    double weakest_round_hit = 0.0;    ///< the highest round hit of any section
    double weakest_passage_hit = 0.0;  ///< the passage hit at that section
    double median_round_hit = 0.0;     ///< the median round hit over the sections
    Eigen::Vector2d weakest_m{0.0, 0.0};
  };
  std::optional<Score> in_sample, out_of_sample;
};

/// `ambushers[k]` watched robot k, who completed `laps[k]` laps.
TeamAmbushReport team_ambush_report(std::span<const Ambusher* const> ambushers, std::span<const std::int64_t> laps);

}  // namespace protean::sim::metrics
