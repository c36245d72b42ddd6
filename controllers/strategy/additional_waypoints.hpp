#pragma once
// Additional waypoints (Curiac, Banias, Volosencu & Curiac, "Novel bioinspired approach
// based on chaotic dynamics for robot patrolling missions with adversaries", Entropy
// 20(5):378, 2018): between consecutive patrol waypoints P_i, P_i+1, extra waypoints
// Q_i,1..Q_i,M drawn from Arnold's cat map make the robot zig-zag inside a corridor.
// Our reading (docs/controllers.md, "additional_waypoints"): with d = |P_i P_i+1|, u the
// unit vector along the side and n its left normal,
//   M = max(0, round(d / spacing) - 1),  w = d / (M + 1),
//   (x_j, y_j) = cat map step of (x_j-1, y_j-1)   (eq. 4 of the 2015 paper, x0 = fto.seed_xy)
//   Q_j = P_i + (j + (x_j - 0.5) / 2) w u + lambda (2 y_j - 1) n,   j = 1..M,
// with lambda = intensity * awg_offset_m. If the side's altered path P_i Q_1 .. Q_M P_i+1
// is longer than (1 + budget) d, every sideways offset is scaled down by the one factor
// that makes it exactly that long (the lap-time budget). Each Q_j is then kept
// `margin_m` inside the workspace.

#include <vector>

#include <Eigen/Core>

#include "controllers/core/types.hpp"
#include "controllers/mission/workspace.hpp"
#include "controllers/strategy/strategy.hpp"
#include "controllers/strategy/strategy_config.hpp"

namespace protean::controllers {

struct AwgSettings {
  double spacing_m = 2.0;
  double lambda_m = 2.0;     ///< the largest sideways offset (m)
  double budget_pct = 25.0;  ///< the longest altered side, over the side (%)
  Workspace workspace;
  double margin_m = 0.5;  ///< extra waypoints keep this far inside the border (m)
};

/// The extra waypoints of the side from `from_m` to `to_m`; `state` is the cat map's
/// state, stepped once per waypoint.
std::vector<Eigen::Vector2d> additional_waypoints(const Eigen::Vector2d& from_m, const Eigen::Vector2d& to_m,
                                                  Eigen::Vector2d& state, const AwgSettings& settings);

class AdditionalWaypoints final : public Strategy {
 public:
  AdditionalWaypoints(const AwgSettings& settings, const Eigen::Vector2d& seed_xy, double reach_m);
  void on_goal(std::size_t goal, const Eigen::Vector2d& goal_m, const Eigen::Vector2d& position_m, double t_s) override;
  Eigen::Vector2d steer_goal(const FilterContext& context) override;
  /// The extra waypoints of the current side not yet passed.
  const std::vector<Eigen::Vector2d>& pending() const { return pending_; }

 private:
  AwgSettings settings_;
  Eigen::Vector2d state_;
  double reach_m_;
  Eigen::Vector2d side_from_m_{0, 0};
  Eigen::Vector2d side_u_{1, 0};          ///< unit vector along the current side
  std::vector<Eigen::Vector2d> pending_;  ///< in order; the front is the steering target
  std::vector<double> along_m_;           ///< each pending waypoint's distance along the side
  bool dropped_while_avoiding_ = false;   ///< one was dropped since the avoider began going round
};

}  // namespace protean::controllers
