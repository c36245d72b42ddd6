#include "controllers/fto/sensed_obstacles.hpp"

#include <algorithm>

namespace protean::controllers {

bool SensedObstacles::near_segment(const Eigen::Vector2d& a_W, const Eigen::Vector2d& b_W, double radius_m) const {
  if (cells_.empty()) return false;
  const Eigen::Vector2d d = b_W - a_W;
  const double length2 = d.squaredNorm();
  // The cells of the segment's box grown by the radius; queried by index, so the answer
  // does not depend on the set's order.
  const auto cell_of = [&](double coordinate_m) { return cells_.cell_of(coordinate_m); };
  for (std::int64_t i = cell_of(std::min(a_W.x(), b_W.x()) - radius_m);
       i <= cell_of(std::max(a_W.x(), b_W.x()) + radius_m); ++i) {
    for (std::int64_t j = cell_of(std::min(a_W.y(), b_W.y()) - radius_m);
         j <= cell_of(std::max(a_W.y(), b_W.y()) + radius_m); ++j) {
      if (!cells_.contains(i, j)) continue;
      const Eigen::Vector2d centre = cells_.centre(i, j);
      const double t = length2 > 0.0 ? std::clamp((centre - a_W).dot(d) / length2, 0.0, 1.0) : 0.0;
      if ((centre - (a_W + t * d)).norm() < radius_m) return true;
    }
  }
  return false;
}

}  // namespace protean::controllers
