#include "sim/metrics/perimeter_watch.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "controllers/geometry/closed_loop.hpp"

namespace protean::sim::metrics {

std::vector<Watch> watches_of(const Eigen::Vector2d& place_m, std::span<const RobotTrack> tracks, double range_m) {
  std::vector<Watch> runs;
  const double range2 = range_m * range_m;
  for (const RobotTrack& track : tracks) {
    bool open = false;
    for (const TimedPoint& sample : track) {
      const double d2 = (sample.p_m - place_m).squaredNorm();
      if (d2 > range2) {
        open = false;
        continue;
      }
      const double d = std::sqrt(d2);
      if (!open) {
        runs.push_back({sample.t_s, sample.t_s, sample.t_s, d});
        open = true;
      }
      Watch& w = runs.back();
      w.to_s = sample.t_s;
      if (d < w.closest_m) {
        w.closest_m = d;
        w.closest_s = sample.t_s;
      }
    }
  }
  // The robots' runs merged where they overlap: the place is watched by one or another.
  std::sort(runs.begin(), runs.end(), [](const Watch& x, const Watch& y) { return x.from_s < y.from_s; });
  std::vector<Watch> merged;
  for (const Watch& w : runs) {
    if (!merged.empty() && w.from_s <= merged.back().to_s) {
      Watch& m = merged.back();
      m.to_s = std::max(m.to_s, w.to_s);
      if (w.closest_m < m.closest_m) {
        m.closest_m = w.closest_m;
        m.closest_s = w.closest_s;
      }
    } else {
      merged.push_back(w);
    }
  }
  return merged;
}

std::optional<double> ppd_random_start(std::span<const Watch> watches, double a_s, double b_s, double intruder_s) {
  const double last_start = b_s - intruder_s;
  if (!(last_start > a_s)) return std::nullopt;
  // A start t0 is detected when [t0, t0 + T] meets a watch [from, to], i.e. t0 in
  // [from - T, to]: the measure of the union of those within [a, b - T].
  double covered = 0.0, open_from = 0.0, open_to = 0.0;
  bool open = false;
  for (const Watch& w : watches) {
    const double from = std::max(w.from_s - intruder_s, a_s), to = std::min(w.to_s, last_start);
    if (to < from) continue;
    if (open && from <= open_to) {
      open_to = std::max(open_to, to);
      continue;
    }
    if (open) covered += open_to - open_from;
    open_from = from;
    open_to = to;
    open = true;
  }
  if (open) covered += open_to - open_from;
  return covered / (last_start - a_s);
}

std::optional<double> ppd_full_knowledge(std::span<const Watch> watches, double a_s, double b_s, double intruder_s) {
  std::size_t starts = 0, detected = 0;
  for (std::size_t j = 0; j < watches.size(); ++j) {
    const double t0 = watches[j].to_s;
    if (t0 < a_s || t0 > b_s - intruder_s) continue;
    ++starts;
    // The watches are merged, so the next one begins after this one ends.
    if (j + 1 < watches.size() && watches[j + 1].from_s <= t0 + intruder_s) ++detected;
  }
  if (starts == 0) return std::nullopt;
  return static_cast<double>(detected) / static_cast<double>(starts);
}

std::vector<Section> contour_sections(std::span<const Eigen::Vector2d> loop_m, double section_m) {
  if (!(section_m > 0.0)) throw std::invalid_argument("a section's length must be above 0");
  const controllers::geometry::ClosedLoop loop(loop_m);
  const auto count = static_cast<std::size_t>(std::max(1.0, std::round(loop.length_m() / section_m)));
  const double each_m = loop.length_m() / static_cast<double>(count);
  std::vector<Section> sections;
  sections.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double s = (static_cast<double>(k) + 0.5) * each_m;
    sections.push_back({s, loop.point_at(s)});
  }
  return sections;
}

std::vector<std::vector<double>> section_passes(std::span<const Eigen::Vector2d> loop_m, std::size_t count,
                                                std::span<const RobotTrack> tracks, double corridor_m) {
  const controllers::geometry::ClosedLoop loop(loop_m);
  const double length_m = loop.length_m();
  const double each_m = length_m / static_cast<double>(count);
  const auto sections = static_cast<std::int64_t>(count);
  std::vector<std::vector<double>> passes(count);
  for (const RobotTrack& track : tracks) {
    double s_prev = std::nan(""), t_prev = 0.0;
    for (const TimedPoint& sample : track) {
      const double s = loop.nearest_s(sample.p_m, corridor_m).value_or(std::nan(""));
      if (!std::isnan(s) && !std::isnan(s_prev)) {
        // The way it moved along the loop: the shorter way round.
        const double ds = std::remainder(s - s_prev, length_m);
        const double lo = std::min(s_prev, s_prev + ds), hi = std::max(s_prev, s_prev + ds);
        // Middles (j + 1/2) each_m in (lo, hi], j counting on past the loop's ends.
        for (auto j = static_cast<std::int64_t>(std::floor(lo / each_m - 0.5));
             (static_cast<double>(j) + 0.5) * each_m <= hi; ++j) {
          const double v = (static_cast<double>(j) + 0.5) * each_m;
          if (v <= lo) continue;
          const auto k = static_cast<std::size_t>(((j % sections) + sections) % sections);
          passes[k].push_back(t_prev + std::abs(v - s_prev) / std::abs(ds) * (sample.t_s - t_prev));
        }
      }
      s_prev = s;
      t_prev = sample.t_s;
    }
  }
  for (auto& times : passes) std::sort(times.begin(), times.end());
  return passes;
}

PerimeterWatch perimeter_watch(std::span<const Eigen::Vector2d> loop_m, double section_m,
                               std::span<const RobotTrack> tracks, double range_m, double intruder_s, double a_s,
                               double b_s) {
  PerimeterWatch out;
  out.intruder_s = intruder_s;
  double mean_sum = 0.0;
  std::size_t with_mean = 0;
  const auto sections = contour_sections(loop_m, section_m);
  const auto passes = section_passes(loop_m, sections.size(), tracks, kPassCorridorM);
  for (const Section& section : sections) {
    const auto watches = watches_of(section.place_m, tracks, range_m);
    PerimeterWatch::PerSection row;
    row.section = section;
    row.watches = watches.size();
    row.ppd_random = ppd_random_start(watches, a_s, b_s, intruder_s);
    row.ppd_full_knowledge = ppd_full_knowledge(watches, a_s, b_s, intruder_s);
    // No watch ends in the span (never watched, or watched throughout): knowing the
    // robots tells the intruder no better moment than any other.
    if (!row.ppd_full_knowledge) row.ppd_full_knowledge = row.ppd_random;
    // Only the passes within the span: a team's robots go off duty as their laps end.
    std::vector<double> times;
    for (const double t : passes[out.sections.size()]) {
      if (t >= a_s && t <= b_s) times.push_back(t);
    }
    row.passes = times.size();
    if (times.size() >= 2) {
      double worst = 0.0;
      for (std::size_t j = 1; j < times.size(); ++j) worst = std::max(worst, times[j] - times[j - 1]);
      row.idleness_mean_s = (times.back() - times.front()) / static_cast<double>(times.size() - 1);
      row.idleness_worst_s = worst;
      mean_sum += *row.idleness_mean_s;
      ++with_mean;
      out.idleness_worst_s = std::max(out.idleness_worst_s.value_or(0.0), worst);
    } else {
      ++out.unwatched_sections;
    }
    const std::size_t k = out.sections.size();
    if (row.ppd_random && (!out.ppd_random || *row.ppd_random < *out.ppd_random)) {
      out.ppd_random = row.ppd_random;
      out.weakest_random = k;
    }
    if (row.ppd_full_knowledge && (!out.ppd_full_knowledge || *row.ppd_full_knowledge < *out.ppd_full_knowledge)) {
      out.ppd_full_knowledge = row.ppd_full_knowledge;
      out.weakest_full = k;
    }
    out.sections.push_back(row);
  }
  if (with_mean > 0) out.idleness_mean_s = mean_sum / static_cast<double>(with_mean);
  return out;
}

}  // namespace protean::sim::metrics
