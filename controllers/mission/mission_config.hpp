#pragma once
// The patrol mission: a looped waypoint contour, and when the run ends.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace protean::controllers {

struct MissionConfig {
  /// The paper's case-study contour: (1,1) -> (1,11) -> (11,11) -> (11,1) -> (1,1).
  std::vector<Eigen::Vector2d> waypoints_m{{1.0, 1.0}, {1.0, 11.0}, {11.0, 11.0}, {11.0, 1.0}};
  bool loop = true;                 ///< after the last waypoint, head back to the first
  std::int64_t laps = 1;            ///< laps to complete; 0: run for duration_s only
  double reach_tolerance_m = 0.15;  ///< a waypoint is reached inside this radius (m)
  double stuck_timeout_s = 60.0;    ///< neither nearer the waypoint nor on new ground (a square not entered, or not
                                    ///< crossed this way) this long: status stuck (s)
};

}  // namespace protean::controllers
