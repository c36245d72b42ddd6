#pragma once
// Where each lap crosses the metric cross-section through P (the paper's eq. 7/8):
// the line x = P.x (axis x) or y = P.y (axis y). Crossings are interpolated between
// consecutive control-rate positions. A lap that crosses the line more than once (a
// zig-zag back and forth, or the far side of the contour) keeps the crossing nearest
// to P.

#include <optional>

#include <Eigen/Core>

#include "sim/scenario/metrics_config.hpp"

namespace protean::sim {

class CrossSectionTracker {
 public:
  explicit CrossSectionTracker(const MetricsConfig& config);
  /// Feeds the robot's next position (at the control rate).
  void observe(const Eigen::Vector2d& position_m);
  /// The crossing coordinate (y for axis x, x for axis y) nearest to P since the last
  /// call, then forgets it (call once at each lap's end).
  std::optional<double> take_lap_crossing();

 private:
  Eigen::Vector2d point_m_;
  int axis_;  ///< 0: line x = P.x; 1: line y = P.y
  std::optional<Eigen::Vector2d> previous_;
  std::optional<double> best_;
};

}  // namespace protean::sim
