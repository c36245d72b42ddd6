#include "controllers/core/types.hpp"

#include <cmath>
#include <numbers>

namespace protean::controllers {

Eigen::Vector2d Pose2::heading() const { return {std::cos(yaw_rad), std::sin(yaw_rad)}; }

double wrap_angle(double angle_rad) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::fmod(angle_rad + std::numbers::pi, kTwoPi);
  if (wrapped <= 0.0) wrapped += kTwoPi;
  return wrapped - std::numbers::pi;
}

}  // namespace protean::controllers
