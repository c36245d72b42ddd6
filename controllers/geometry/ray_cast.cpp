#include "controllers/geometry/ray_cast.hpp"

#include <cmath>

namespace protean::controllers::geometry {

bool point_in_polygon(const Eigen::Vector2d& p, std::span<const Eigen::Vector2d> polygon) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const auto& a = polygon[i];
    const auto& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

double ray_polygon_distance(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                            const std::vector<Eigen::Vector2d>& polygon, double max_range) {
  if (point_in_polygon(origin, polygon)) return 0.0;
  double best = max_range;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d a = polygon[i];
    const Eigen::Vector2d e = polygon[(i + 1) % polygon.size()] - a;
    // Solve origin + t d = a + u e.
    const double denom = direction.x() * e.y() - direction.y() * e.x();
    if (std::abs(denom) < 1e-15) continue;
    const Eigen::Vector2d w = a - origin;
    const double t = (w.x() * e.y() - w.y() * e.x()) / denom;
    const double u = (w.x() * direction.y() - w.y() * direction.x()) / denom;
    if (t >= 0.0 && u >= 0.0 && u <= 1.0 && t < best) best = t;
  }
  return best;
}

std::vector<Eigen::Vector2d> thin_rectangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double thickness) {
  const Eigen::Vector2d along = (b - a).normalized();
  const Eigen::Vector2d half(-along.y() * 0.5 * thickness, along.x() * 0.5 * thickness);
  return {a - half, b - half, b + half, a + half};
}

}  // namespace protean::controllers::geometry
