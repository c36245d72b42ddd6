#pragma once
// The ray-cast range sensor: a fan of horizontal rays from its mount on the chassis.
// Rays see real obstacles only (collision filter groups keep out the robot's own
// bodies and the ground); no hit reads max range; hits closer than min range read min
// range; optional seeded Gaussian noise on hits.

#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <vector>

#include "controllers/core/types.hpp"
#include "sim/sensor/range_sensor_config.hpp"

namespace protean::sim {

class RangeSensor {
 public:
  RangeSensor(const RangeSensorConfig& config, std::uint64_t noise_seed);

  /// Casts every ray from the chassis pose `X_W_chassis` into `world` and fills `scan`
  /// (its vectors are reused: no allocation after the first scan).
  void scan(const btCollisionWorld& world, const Eigen::Isometry3d& X_W_chassis, double t_s,
            controllers::RangeScan& scan);

  /// The ray directions in the robot frame.
  const std::vector<double>& angles_rad() const { return angles_rad_; }
  const RangeSensorConfig& config() const { return config_; }

  /// The range a single ray from `from_W` along the unit `direction_W` reads (no noise).
  double cast(const btCollisionWorld& world, const Eigen::Vector3d& from_W, const Eigen::Vector3d& direction_W) const;

 private:
  RangeSensorConfig config_;
  std::vector<double> angles_rad_;
  std::mt19937_64 noise_rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
};

/// Evenly spread ray angles over `fov_deg` centred on 0 (a full circle has no duplicate).
std::vector<double> ray_angles_rad(std::int64_t ray_count, double fov_deg);

}  // namespace protean::sim
