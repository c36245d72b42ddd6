#include "sim/metrics/ambusher.hpp"

#include <algorithm>
#include <cmath>

#include "sim/metrics/statistics.hpp"

namespace protean::sim::metrics {

namespace {

/// Hit probabilities per section: the aim learnt on laps [learn_from, learn_to], scored
/// on laps [score_from, score_to] (a lap without a crossing is a miss).
std::vector<double> hit_probabilities(const Ambusher& ambusher, std::int64_t learn_from, std::int64_t learn_to,
                                      std::int64_t score_from, std::int64_t score_to) {
  const double r = ambusher.settings().hit_radius_m;
  std::vector<double> probabilities;
  for (const auto& passes : ambusher.passes()) {
    std::vector<double> learnt;
    for (const auto& p : passes) {
      if (p.lap >= learn_from && p.lap <= learn_to) learnt.push_back(p.offset_m);
    }
    const auto aim = best_aim(learnt, r);
    std::int64_t hits = 0;
    for (const auto& p : passes) {
      if (aim && p.lap >= score_from && p.lap <= score_to && std::abs(p.offset_m - aim->offset_m) <= r) ++hits;
    }
    probabilities.push_back(static_cast<double>(hits) / static_cast<double>(score_to - score_from + 1));
  }
  return probabilities;
}

AmbushReport::Score score_of(const Ambusher& ambusher, const std::vector<double>& probabilities) {
  AmbushReport::Score score;
  const auto weakest = std::max_element(probabilities.begin(), probabilities.end());  // the first of the highest
  score.weakest_hit = *weakest;
  score.weakest = ambusher.sections()[static_cast<std::size_t>(weakest - probabilities.begin())];
  score.median_hit = *median(probabilities);
  return score;
}

}  // namespace

std::optional<AmbushAim> best_aim(std::vector<double> offsets_m, double hit_radius_m) {
  if (offsets_m.empty()) return std::nullopt;
  std::sort(offsets_m.begin(), offsets_m.end());
  std::optional<AmbushAim> best;
  std::size_t j = 0;
  for (std::size_t i = 0; i < offsets_m.size(); ++i) {
    j = std::max(j, i);
    while (j + 1 < offsets_m.size() && offsets_m[j + 1] - offsets_m[i] <= 2.0 * hit_radius_m) ++j;
    const AmbushAim aim{0.5 * (offsets_m[i] + offsets_m[j]), j - i + 1};
    if (!best || aim.covered > best->covered ||
        (aim.covered == best->covered && std::abs(aim.offset_m) < std::abs(best->offset_m))) {
      best = aim;
    }
  }
  return best;
}

Ambusher::Ambusher(AmbushSettings settings) : settings_(std::move(settings)) {
  const std::size_t n = settings_.waypoints_m.size();
  for (std::size_t side = 0; side < n && n >= 2; ++side) {
    first_section_.push_back(sections_.size());
    const Eigen::Vector2d a = settings_.waypoints_m[side];
    const Eigen::Vector2d b = settings_.waypoints_m[(side + 1) % n];
    const double length = (b - a).norm();
    if (length <= 0.0) continue;
    for (int k = 0;; ++k) {
      const double s = settings_.corner_margin_m + k * settings_.spacing_m;
      if (s > length - settings_.corner_margin_m + 1e-9) break;
      sections_.push_back({side, s, a + (b - a) * (s / length)});
    }
  }
  first_section_.push_back(sections_.size());
  passes_.resize(sections_.size());
}

void Ambusher::observe(const Eigen::Vector2d& position_m, double t_s, std::size_t goal_index, std::int64_t lap) {
  const std::size_t n = settings_.waypoints_m.size();
  if (previous_m_ && n >= 2 && goal_index < n) {
    const std::size_t side = (goal_index + n - 1) % n;
    const Eigen::Vector2d a = settings_.waypoints_m[side];
    const Eigen::Vector2d b = settings_.waypoints_m[goal_index];
    const double length = (b - a).norm();
    if (length > 0.0) {
      const Eigen::Vector2d u = (b - a) / length;
      const Eigen::Vector2d left(-u.y(), u.x());
      const double s0 = (*previous_m_ - a).dot(u);
      const double s1 = (position_m - a).dot(u);
      for (std::size_t k = first_section_[side]; k < first_section_[side + 1] && s1 > s0; ++k) {
        const double s = sections_[k].along_m;
        if (!(s0 < s && s <= s1)) continue;
        auto& passes = passes_[k];
        if (!passes.empty() && passes.back().lap == lap) continue;  // the lap's first crossing only
        const double f = (s - s0) / (s1 - s0);
        const Eigen::Vector2d p = *previous_m_ + f * (position_m - *previous_m_);
        passes.push_back({lap, (p - a).dot(left), previous_t_s_ + f * (t_s - previous_t_s_)});
      }
    }
  }
  previous_m_ = position_m;
  previous_t_s_ = t_s;
}

AmbushReport ambush_report(const Ambusher& ambusher, const std::vector<double>& lap_start_s) {
  AmbushReport report;
  report.sections = ambusher.sections().size();
  const auto laps = static_cast<std::int64_t>(lap_start_s.size());
  if (report.sections == 0 || laps == 0) return report;
  report.in_sample = score_of(ambusher, hit_probabilities(ambusher, 1, laps, 1, laps));
  if (laps >= 2)
    report.out_of_sample = score_of(ambusher, hit_probabilities(ambusher, 1, laps / 2, laps / 2 + 1, laps));

  std::vector<double> arrival_sd, interval_sd;
  std::optional<double> weakest_arrival, weakest_interval;
  for (std::size_t k = 0; k < ambusher.sections().size(); ++k) {
    std::vector<double> arrivals, intervals;
    const AmbushPass* previous = nullptr;
    for (const auto& p : ambusher.passes()[k]) {
      if (p.lap > laps) break;
      arrivals.push_back(p.t_s - lap_start_s[static_cast<std::size_t>(p.lap - 1)]);
      if (previous && previous->lap == p.lap - 1) intervals.push_back(p.t_s - previous->t_s);
      previous = &p;
    }
    const auto a = sample_standard_deviation(arrivals);
    const auto i = sample_standard_deviation(intervals);
    if (a) arrival_sd.push_back(*a);
    if (i) interval_sd.push_back(*i);
    const auto& w = report.in_sample->weakest;
    if (ambusher.sections()[k].side == w.side && ambusher.sections()[k].along_m == w.along_m) {
      weakest_arrival = a;
      weakest_interval = i;
    }
  }
  report.arrival_sd_median_s = median(arrival_sd);
  report.interval_sd_median_s = median(interval_sd);
  report.weakest_arrival_sd_s = weakest_arrival;
  report.weakest_interval_sd_s = weakest_interval;
  return report;
}

}  // namespace protean::sim::metrics
