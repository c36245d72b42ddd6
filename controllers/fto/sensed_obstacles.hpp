#pragma once
// The real obstacles the robot has sensed, remembered on a grid of small cells (world
// frame): where the FTO injector may not send a dodge. A patrol goes round the same
// contour lap after lap, so what was seen once is known from then on. Bounded by what
// the sensor can see of the world, not by the run's length.

#include <Eigen/Core>

#include "controllers/geometry/grid_cells.hpp"

namespace protean::controllers {

class SensedObstacles {
 public:
  explicit SensedObstacles(double cell_m = 0.1) : cells_(cell_m) {}

  /// Remembers a real hit at `p_W`.
  void add(const Eigen::Vector2d& p_W) { cells_.insert(p_W); }

  /// Whether a remembered hit (its cell's centre) lies within `radius_m` of the segment a-b.
  bool near_segment(const Eigen::Vector2d& a_W, const Eigen::Vector2d& b_W, double radius_m) const;

  std::size_t size() const { return cells_.size(); }

 private:
  geometry::GridCells cells_;
};

}  // namespace protean::controllers
