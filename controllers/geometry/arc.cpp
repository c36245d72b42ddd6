#include "controllers/geometry/arc.hpp"

#include <cmath>

namespace protean::controllers::geometry {

namespace {
constexpr double kStraightCurvature = 1e-6;  ///< below this, the arc is a segment
}

Eigen::Vector2d Arc::point_at(double s_m) const {
  const Eigen::Vector2d heading(std::cos(yaw_rad), std::sin(yaw_rad));
  if (std::abs(curvature_per_m) < kStraightCurvature) return start_m + s_m * heading;
  const double turned = curvature_per_m * s_m;
  const Eigen::Vector2d left(-heading.y(), heading.x());
  // Along the heading sin(k s) / k, to the left (1 - cos(k s)) / k.
  return start_m + (std::sin(turned) / curvature_per_m) * heading + ((1.0 - std::cos(turned)) / curvature_per_m) * left;
}

}  // namespace protean::controllers::geometry
