#pragma once
// The real obstacles the robot has sensed, remembered on a grid of small cells (world
// frame): where the FTO injector may not send a dodge. A patrol goes round the same
// contour lap after lap, so what was seen once is known from then on. Bounded by what
// the sensor can see of the world, not by the run's length.

#include <Eigen/Core>
#include <cstdint>
#include <unordered_set>

namespace protean::controllers {

class SensedObstacles {
 public:
  explicit SensedObstacles(double cell_m = 0.1) : cell_m_(cell_m) {}

  /// Remembers a real hit at `p_W`.
  void add(const Eigen::Vector2d& p_W) { cells_.insert(key(cell_of(p_W.x()), cell_of(p_W.y()))); }

  /// Whether a remembered hit (its cell's centre) lies within `radius_m` of the segment a-b.
  bool near_segment(const Eigen::Vector2d& a_W, const Eigen::Vector2d& b_W, double radius_m) const;

  std::size_t size() const { return cells_.size(); }

 private:
  std::int64_t cell_of(double coordinate_m) const;
  static std::int64_t key(std::int64_t i, std::int64_t j) { return (i << 32) ^ (j & 0xffffffff); }

  double cell_m_;
  std::unordered_set<std::int64_t> cells_;
};

}  // namespace protean::controllers
