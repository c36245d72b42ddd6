#include "controllers/core/types.hpp"

#include <cmath>
#include <numbers>

namespace protean::controllers {

Eigen::Vector2d Pose2::heading() const { return {std::cos(yaw_rad), std::sin(yaw_rad)}; }

Eigen::Vector2d sensor_origin_W(const Pose2& pose, const RangeScan& scan) {
  const double c = std::cos(pose.yaw_rad);
  const double s = std::sin(pose.yaw_rad);
  return pose.position_m() +
         Eigen::Vector2d(c * scan.origin_R.x() - s * scan.origin_R.y(), s * scan.origin_R.x() + c * scan.origin_R.y());
}

double wrap_angle(double angle_rad) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::fmod(angle_rad + std::numbers::pi, kTwoPi);
  if (wrapped <= 0.0) wrapped += kTwoPi;
  return wrapped - std::numbers::pi;
}

}  // namespace protean::controllers
