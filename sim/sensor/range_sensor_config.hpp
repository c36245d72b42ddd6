#pragma once
// The ray-cast range sensor: a fan of rays in the chassis' horizontal plane.

#include <cstdint>

#include <Eigen/Core>

namespace protean::sim {

struct RangeSensorConfig {
  std::int64_t ray_count = 72;                       ///< rays spread evenly over the field of view
  double fov_deg = 360.0;                            ///< field of view centred on the mount's x axis (deg)
  double min_range_m = 0.02;                         ///< closer hits read as this (m), as in the paper
  double max_range_m = 0.5;                          ///< no hit reads as this (m), as in the paper
  std::int64_t rate_hz = 20;                         ///< scan rate; must divide the physics rate (Hz)
  Eigen::Vector3d mount_position_m{0.0, 0.0, 0.06};  ///< in the chassis frame (m)
  double mount_yaw_deg = 0.0;                        ///< in the chassis frame (deg)
  double noise_stddev_m = 0.0;                       ///< seeded Gaussian noise on each range (m)
};

}  // namespace protean::sim
