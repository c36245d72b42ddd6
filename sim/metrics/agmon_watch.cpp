#include "sim/metrics/agmon_watch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "controllers/geometry/closed_loop.hpp"

namespace protean::sim::metrics {

std::vector<TeamMoment> moments_of(std::span<const double> t_s, std::span<const int> direction_after) {
  std::vector<TeamMoment> moments;
  int direction = 1;
  for (std::size_t k = 0; k < t_s.size() && k < direction_after.size(); ++k) {
    moments.push_back({t_s[k], direction});
    direction = direction_after[k];
  }
  return moments;
}

Eigen::Vector2d centre_at(const RobotTrack& track, double t_s) {
  if (track.empty()) throw std::invalid_argument("centre_at: an empty track");
  const auto later =
      std::lower_bound(track.begin(), track.end(), t_s, [](const TimedPoint& row, double t) { return row.t_s < t; });
  if (later == track.begin()) return track.front().p_m;
  if (later == track.end()) return track.back().p_m;
  const TimedPoint& before = *(later - 1);
  const double span_s = later->t_s - before.t_s;
  const double w = span_s > 0.0 ? (t_s - before.t_s) / span_s : 1.0;
  return before.p_m + w * (later->p_m - before.p_m);
}

AgmonMeasured agmon_measured_ppd(std::span<const Eigen::Vector2d> loop_m, std::span<const RobotTrack> tracks,
                                 std::span<const TeamMoment> moments, const AgmonGrid& grid, double a_s, double b_s) {
  if (grid.d_segments < 1 || grid.t_steps < 1 || !(grid.segment_m > 0.0) || !(grid.step_s > 0.0))
    throw std::invalid_argument("agmon_measured_ppd: the grid's sizes must be positive");
  if (tracks.empty()) throw std::invalid_argument("agmon_measured_ppd: no robot track");
  const controllers::geometry::ClosedLoop loop(loop_m);
  const double length_m = loop.length_m();
  const double window_s = static_cast<double>(grid.t_steps) * grid.step_s;
  const double on_segment_m = grid.segment_m / 2.0;
  const auto d = static_cast<std::size_t>(grid.d_segments);
  std::vector<std::size_t> detected(d, 0);
  std::size_t samples = 0;
  // Each robot's centre at the model's times 1..t of a moment.
  std::vector<std::vector<Eigen::Vector2d>> at_steps(
      tracks.size(), std::vector<Eigen::Vector2d>(static_cast<std::size_t>(grid.t_steps)));
  for (const TeamMoment& moment : moments) {
    if (moment.t_s < a_s || moment.t_s + window_s > b_s) continue;
    for (std::size_t r = 0; r < tracks.size(); ++r) {
      for (int j = 1; j <= grid.t_steps; ++j)
        at_steps[r][static_cast<std::size_t>(j - 1)] =
            centre_at(tracks[r], moment.t_s + static_cast<double>(j) * grid.step_s);
    }
    for (const RobotTrack& robot : tracks) {
      const double s_r =
          loop.nearest_s(centre_at(robot, moment.t_s), std::numeric_limits<double>::infinity()).value_or(0.0);
      ++samples;
      for (std::size_t i = 1; i <= d; ++i) {
        double s = std::fmod(s_r + moment.direction * static_cast<double>(i) * grid.segment_m, length_m);
        if (s < 0.0) s += length_m;
        const Eigen::Vector2d place = loop.point_at(s);
        const bool seen = std::any_of(at_steps.begin(), at_steps.end(), [&](const auto& centres) {
          return std::any_of(centres.begin(), centres.end(),
                             [&](const Eigen::Vector2d& c) { return (c - place).norm() <= on_segment_m; });
        });
        if (seen) ++detected[i - 1];
      }
    }
  }
  if (samples == 0) throw std::invalid_argument("agmon_measured_ppd: no decision moment in the span");
  AgmonMeasured out;
  out.samples = samples;
  for (std::size_t i = 0; i < d; ++i)
    out.ppd.push_back(static_cast<double>(detected[i]) / static_cast<double>(samples));
  const auto weakest = std::min_element(out.ppd.begin(), out.ppd.end());
  out.weakest_ppd = *weakest;
  out.weakest_segment = static_cast<std::size_t>(weakest - out.ppd.begin()) + 1;
  return out;
}

}  // namespace protean::sim::metrics
