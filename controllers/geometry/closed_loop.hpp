#pragma once
// A closed loop through waypoints (the patrol contour), by arc length s from its first
// waypoint, in waypoint order: the place of s, the edge it lies on, and the nearest
// point's s of any point.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace protean::controllers::geometry {

/// An arc difference on a loop of `length_m`, in [-L/2, L/2): how far ahead (or, below 0,
/// behind) a place `ds_m` on is, the short way round.
double wrapped_arc_m(double ds_m, double length_m);

class ClosedLoop {
 public:
  /// Throws std::invalid_argument for fewer than two points or no length.
  explicit ClosedLoop(std::span<const Eigen::Vector2d> points_m);

  double length_m() const { return length_m_; }
  /// The edge from point e to point e + 1 (the last back to the first) that s in [0, L)
  /// lies on.
  std::size_t edge_at(double s_m) const;
  /// The unit direction of edge e.
  Eigen::Vector2d direction(std::size_t edge) const;
  Eigen::Vector2d point_at(double s_m) const;
  /// The s of point `i`.
  double s_of(std::size_t i) const { return starts_m_[i]; }
  /// The s of the loop's nearest point to `p_m`, or none when it lies farther than
  /// `within_m` (the first edge's of equals).
  std::optional<double> nearest_s(const Eigen::Vector2d& p_m, double within_m) const;
  const std::vector<Eigen::Vector2d>& points_m() const { return points_m_; }

 private:
  std::vector<Eigen::Vector2d> points_m_;
  std::vector<double> starts_m_;  ///< s of each point
  double length_m_ = 0.0;
};

}  // namespace protean::controllers::geometry
