#pragma once
// How the patrol is made unpredictable: one strategy by name, one intensity knob that a
// sweep can vary, and each strategy's own settings (docs/controllers.md, "Strategies").

#include <string>

#include <Eigen/Core>

namespace protean::controllers {

struct StrategyConfig {
  /// fto (the paper's FTOs, the `fto` section), additional_waypoints, random_turnback,
  /// speed_modulation, heading_jitter, none, or a plugin's.
  std::string name = "fto";
  /// 0: no perturbation; 1: each strategy's reference strength (fto: the `fto` section as
  /// written). What it scales is each strategy's own (docs/controllers.md).
  double intensity = 1.0;
  // additional_waypoints (Curiac et al. 2018)
  double awg_spacing_m = 2.0;    ///< one extra waypoint per this much of a side (m)
  double awg_offset_m = 2.0;     ///< lambda at intensity 1: the largest sideways offset (m)
  double awg_budget_pct = 25.0;  ///< a side's altered path at most this much longer than the side (%)
  double awg_reach_m = 0.3;      ///< an extra waypoint counts as reached inside this radius (m)
  // random_turnback (Agmon, Kraus & Kaminka 2008)
  double turnback_p = 0.5;  ///< probability of turning back at a waypoint, at intensity 1
  // speed_modulation
  double speed_depth = 0.5;                       ///< at intensity 1 the speed factor is drawn in [1 - depth, 1]
  Eigen::Vector2d speed_hold_range_s{2.0, 20.0};  ///< how long each speed is held (s)
  // heading_jitter
  double jitter_angle_deg = 45.0;                 ///< heading offset at intensity 1 (deg)
  Eigen::Vector2d jitter_gap_range_s{2.0, 20.0};  ///< wait between offsets (s)
  Eigen::Vector2d jitter_hold_range_s{0.3, 2.5};  ///< how long each offset lasts (s)
};

}  // namespace protean::controllers
