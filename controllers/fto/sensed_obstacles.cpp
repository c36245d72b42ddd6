#include "controllers/fto/sensed_obstacles.hpp"

#include <algorithm>
#include <cmath>

namespace protean::controllers {

std::int64_t SensedObstacles::cell_of(double coordinate_m) const {
  return static_cast<std::int64_t>(std::floor(coordinate_m / cell_m_));
}

bool SensedObstacles::near_segment(const Eigen::Vector2d& a_W, const Eigen::Vector2d& b_W, double radius_m) const {
  if (cells_.empty()) return false;
  const Eigen::Vector2d d = b_W - a_W;
  const double length2 = d.squaredNorm();
  // The cells of the segment's box grown by the radius; queried by index, so the answer
  // does not depend on the set's order.
  for (std::int64_t i = cell_of(std::min(a_W.x(), b_W.x()) - radius_m); i <= cell_of(std::max(a_W.x(), b_W.x()) + radius_m); ++i) {
    for (std::int64_t j = cell_of(std::min(a_W.y(), b_W.y()) - radius_m); j <= cell_of(std::max(a_W.y(), b_W.y()) + radius_m); ++j) {
      if (cells_.count(key(i, j)) == 0) continue;
      const Eigen::Vector2d centre((static_cast<double>(i) + 0.5) * cell_m_, (static_cast<double>(j) + 0.5) * cell_m_);
      const double t = length2 > 0.0 ? std::clamp((centre - a_W).dot(d) / length2, 0.0, 1.0) : 0.0;
      if ((centre - (a_W + t * d)).norm() < radius_m) return true;
    }
  }
  return false;
}

}  // namespace protean::controllers
