#pragma once
// The robot's body as the controllers see it: a rectangle in the robot frame (x forward
// from the pose point, y left) and the point it turns about on the spot (the middle of
// the axle). The simulator derives it from the robot's collision shapes; the defaults
// are the shipped patrol_bot's.

#include <array>

#include <Eigen/Core>

#include "controllers/core/types.hpp"

namespace protean::controllers {

struct BodyFootprint {
  double front_m = 0.15;          ///< from the pose point forward to the front (m)
  double back_m = 0.15;           ///< from the pose point back to the rear (m)
  double half_width_m = 0.155;    ///< the larger of the two sides (m)
  double turn_centre_x_m = 0.06;  ///< the axle's middle, ahead of the pose point (m)
};

/// The rectangle's corners in the world at `pose`, counter-clockwise from the front right.
inline std::array<Eigen::Vector2d, 4> footprint_corners_W(const BodyFootprint& body, const Pose2& pose) {
  const Eigen::Vector2d h = pose.heading(), n(-h.y(), h.x()), c = pose.position_m();
  return {c + body.front_m * h - body.half_width_m * n, c + body.front_m * h + body.half_width_m * n,
          c - body.back_m * h + body.half_width_m * n, c - body.back_m * h - body.half_width_m * n};
}

}  // namespace protean::controllers
