#pragma once
// Where and how a run is measured: the paper's cross-section, slip and adversary settings.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace protean::sim {

enum class CrossSectionAxis { x, y };

struct MetricsConfig {
  Eigen::Vector2d cross_section_point_m{4.0, 1.0};            ///< P on the normal path (paper: P(4,1))
  CrossSectionAxis cross_section_axis = CrossSectionAxis::x;  ///< x: the line x = x_P
  double slip_threshold = 0.2;                                ///< |slip ratio| above this counts as slipping
  double tracking_window_s = 1.0;                   ///< commanded-vs-real path compared over windows this long (s)
  std::vector<double> lead_times_s{1.0, 2.0, 4.0};  ///< adversary prediction horizons (s)
  double aim_s = 2.0;                               ///< sniper's aim time (s)
  double hit_radius_m = 0.3;                        ///< sniper's hit radius (m)
  double ambush_spacing_m = 0.5;                    ///< the learning ambusher's cross-sections along each side (m)
  double ambush_corner_margin_m = 1.0;         ///< ...from this far after a side's start to this far before its end (m)
  double aware_onset_lag_s = 0.8;              ///< method-aware adversary: a dodge's onset after its FTO appeared (s)
  double aware_end_lag_s = 1.65;               ///< ...and its end after the FTO vanished (s)
  double observer_noise_m = 0.0;               ///< the tracking-filter snipers' measurement noise, per coordinate (m)
  double heading_change_threshold_deg = 10.0;  ///< a turn above this ends a straight segment
  bool compare_with_fto_free = true;           ///< also run without FTOs (baseline/) for overheads
};

}  // namespace protean::sim
