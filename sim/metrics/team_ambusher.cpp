#include "sim/metrics/team_ambusher.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "sim/metrics/statistics.hpp"

namespace protean::sim::metrics {

namespace {

/// A section's place: its side's two waypoints and its distance along the side.
using Place = std::array<double, 5>;

struct PooledSection {
  Eigen::Vector2d point_m{0.0, 0.0};
  std::vector<const std::vector<AmbushPass>*> passes;  ///< each robot's that has the section
};

/// The round and passage hits at one section: learnt on the rounds 1..learn_to, scored on
/// score_from..score_to.
std::array<double, 2> hits_at(const PooledSection& section, double hit_radius_m, std::int64_t learn_to,
                              std::int64_t score_from, std::int64_t score_to) {
  std::vector<double> learnt;
  for (const auto* passes : section.passes) {
    for (const AmbushPass& p : *passes) {
      if (p.lap <= learn_to) learnt.push_back(p.offset_m);
    }
  }
  const auto aim = best_aim(learnt, hit_radius_m);
  std::int64_t passage_hits = 0;
  std::vector<bool> round_hit(static_cast<std::size_t>(score_to - score_from + 1), false);
  for (const auto* passes : section.passes) {
    for (const AmbushPass& p : *passes) {
      if (!aim || p.lap < score_from || p.lap > score_to || std::abs(p.offset_m - aim->offset_m) > hit_radius_m)
        continue;
      ++passage_hits;
      round_hit[static_cast<std::size_t>(p.lap - score_from)] = true;
    }
  }
  const auto rounds = static_cast<double>(round_hit.size());
  const auto round_hits = static_cast<double>(std::count(round_hit.begin(), round_hit.end(), true));
  return {round_hits / rounds,
          static_cast<double>(passage_hits) / (rounds * static_cast<double>(section.passes.size()))};
}

TeamAmbushReport::Score score_of(const std::vector<PooledSection>& sections, double hit_radius_m, std::int64_t learn_to,
                                 std::int64_t score_from, std::int64_t score_to) {
  TeamAmbushReport::Score score;
  std::vector<double> rounds;
  for (const PooledSection& s : sections) {
    const auto [round, passage] = hits_at(s, hit_radius_m, learn_to, score_from, score_to);
    if (rounds.empty() || round > score.weakest_round_hit) {
      score.weakest_round_hit = round;
      score.weakest_passage_hit = passage;
      score.weakest_m = s.point_m;
    }
    rounds.push_back(round);
  }
  score.median_round_hit = *median(rounds);
  return score;
}

}  // namespace

TeamAmbushReport team_ambush_report(std::span<const Ambusher* const> ambushers, std::span<const std::int64_t> laps) {
  TeamAmbushReport report;
  if (ambushers.empty() || laps.size() != ambushers.size()) return report;
  const std::int64_t rounds = *std::min_element(laps.begin(), laps.end());
  std::map<Place, std::size_t> index;
  std::vector<PooledSection> sections;
  for (const Ambusher* a : ambushers) {
    const auto& waypoints = a->settings().waypoints_m;
    for (std::size_t i = 0; i < a->sections().size(); ++i) {
      const AmbushSection& s = a->sections()[i];
      const Eigen::Vector2d& from = waypoints[s.side];
      const Eigen::Vector2d& to = waypoints[(s.side + 1) % waypoints.size()];
      const Place place{from.x(), from.y(), to.x(), to.y(), s.along_m};
      const auto [it, added] = index.emplace(place, sections.size());
      if (added) sections.push_back({s.point_m, {}});
      sections[it->second].passes.push_back(&a->passes()[i]);
    }
  }
  report.sections = sections.size();
  if (sections.empty() || rounds <= 0) return report;
  const double r = ambushers.front()->settings().hit_radius_m;
  report.in_sample = score_of(sections, r, rounds, 1, rounds);
  if (rounds >= 2) report.out_of_sample = score_of(sections, r, rounds / 2, rounds / 2 + 1, rounds);
  return report;
}

}  // namespace protean::sim::metrics
