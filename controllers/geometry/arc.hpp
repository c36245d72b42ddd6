#pragma once
// The path of a unicycle driving at constant curvature: a circular arc (or a segment)
// from a pose.

#include <Eigen/Core>

namespace protean::controllers::geometry {

/// An arc that starts at `start_m` heading `yaw_rad`, with signed curvature
/// `curvature_per_m` (> 0 turns left; 0 is straight), `length_m` long.
struct Arc {
  Eigen::Vector2d start_m{0, 0};
  double yaw_rad = 0.0;
  double curvature_per_m = 0.0;
  double length_m = 0.0;

  /// The point `s_m` along the arc (0 <= s <= length).
  Eigen::Vector2d point_at(double s_m) const;
};

}  // namespace protean::controllers::geometry
