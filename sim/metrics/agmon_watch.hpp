#pragma once
// Agmon's penetration detection measured on a physical team that follows the `agmon`
// strategy (docs/metrics.md, "Against Agmon's model"), from the robots' recorded centres
// and the team's decisions alone, in the model's own terms (controllers/team/agmon_model.hpp):
// * a moment is a decision of the team's (decisions.csv): the robots are not turning and
//   travel in the direction the decision before left them (+1 along the loop's order for
//   the first); its time t_k starts the model's time 0;
// * for each moment in [a, b - t step_s] and each robot r at arc s_r (its centre's
//   nearest point on the loop at t_k), the intruder's segment i in 1..d is the place
//   s_r + direction i segment_m along the loop;
// * the intruder is detected if some robot's centre lies within segment_m / 2 of that
//   place (stands on the segment) at one of the model's times t_k + j step_s, j = 1..t,
//   the centres interpolated linearly between recorded rows;
// * PPD_i is the share of the (moment, robot) pairs detected; the weakest moment's PPD
//   is min_i PPD_i, as the model's full-knowledge intruder picks its segment.

#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "sim/metrics/perimeter_watch.hpp"

namespace protean::sim::metrics {

/// One of the team's decision moments: its time, and the direction the robots travel in
/// up to it (+1 toward increasing arc along the loop).
struct TeamMoment {
  double t_s = 0.0;
  int direction = 1;
};

/// The model's sizes as the team ran them.
struct AgmonGrid {
  double segment_m = 0.0;
  double step_s = 0.0;
  int d_segments = 0;
  int t_steps = 0;
};

struct AgmonMeasured {
  std::vector<double> ppd;          ///< PPD_i for i = 1..d (element i - 1)
  std::size_t samples = 0;          ///< (moment, robot) pairs behind each PPD_i
  double weakest_ppd = 0.0;         ///< min_i PPD_i
  std::size_t weakest_segment = 0;  ///< its i (the first of equals)
};

/// The moments of a decision record: decision k at t_k, with the direction decision k - 1
/// left (+1 before the first).
std::vector<TeamMoment> moments_of(std::span<const double> t_s, std::span<const int> direction_after);

/// PPD_1..PPD_d over the moments in [a_s, b_s - t step_s]; throws std::invalid_argument for
/// no such moment, no track, or sizes below 1.
AgmonMeasured agmon_measured_ppd(std::span<const Eigen::Vector2d> loop_m, std::span<const RobotTrack> tracks,
                                 std::span<const TeamMoment> moments, const AgmonGrid& grid, double a_s, double b_s);

/// The centre of `track` at `t_s`, linear between rows (the first or last row outside them).
Eigen::Vector2d centre_at(const RobotTrack& track, double t_s);

}  // namespace protean::sim::metrics
