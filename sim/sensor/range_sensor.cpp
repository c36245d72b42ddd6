#include "sim/sensor/range_sensor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/world/collision_groups.hpp"

namespace protean::sim {

std::vector<double> ray_angles_rad(std::int64_t ray_count, double fov_deg) {
  const double fov_rad = fov_deg * std::numbers::pi / 180.0;
  std::vector<double> angles(static_cast<std::size_t>(ray_count));
  const bool full_circle = fov_deg >= 360.0;
  for (std::int64_t i = 0; i < ray_count; ++i) {
    double angle = 0.0;
    if (full_circle) {
      angle = -std::numbers::pi + fov_rad * static_cast<double>(i) / static_cast<double>(ray_count);
    } else if (ray_count > 1) {
      angle = -0.5 * fov_rad + fov_rad * static_cast<double>(i) / static_cast<double>(ray_count - 1);
    }
    angles[static_cast<std::size_t>(i)] = angle;
  }
  return angles;
}

RangeSensor::RangeSensor(const RangeSensorConfig& config, std::uint64_t noise_seed)
    : config_(config), angles_rad_(ray_angles_rad(config.ray_count, config.fov_deg)), noise_rng_(noise_seed) {}

double RangeSensor::cast(const btCollisionWorld& world, const Eigen::Vector3d& from_W,
                         const Eigen::Vector3d& direction_W) const {
  const Eigen::Vector3d to_W = from_W + config_.max_range_m * direction_W;
  const btVector3 from(from_W.x(), from_W.y(), from_W.z());
  const btVector3 to(to_W.x(), to_W.y(), to_W.z());
  btCollisionWorld::ClosestRayResultCallback callback(from, to);
  callback.m_collisionFilterGroup = kGroupSensorRay;
  callback.m_collisionFilterMask = kMaskSensorRay;
  world.rayTest(from, to, callback);
  if (!callback.hasHit()) return config_.max_range_m;
  return std::max(config_.min_range_m, callback.m_closestHitFraction * config_.max_range_m);
}

void RangeSensor::scan(const btCollisionWorld& world, const Eigen::Isometry3d& X_W_chassis, double t_s,
                       controllers::RangeScan& scan) {
  const double mount_yaw_rad = config_.mount_yaw_deg * std::numbers::pi / 180.0;
  const Eigen::Vector3d origin_W = X_W_chassis * config_.mount_position_m;
  const double chassis_yaw = std::atan2(X_W_chassis.linear()(1, 0), X_W_chassis.linear()(0, 0));
  scan.t_s = t_s;
  scan.max_range_m = config_.max_range_m;
  scan.min_range_m = config_.min_range_m;
  scan.origin_R = config_.mount_position_m.head<2>();
  scan.mount_yaw_rad = mount_yaw_rad;
  scan.angle_rad.resize(angles_rad_.size());
  scan.range_m.resize(angles_rad_.size());
  for (std::size_t i = 0; i < angles_rad_.size(); ++i) {
    // The fan stays horizontal whatever the chassis pitch: rays in the world's plane.
    const double angle_R = mount_yaw_rad + angles_rad_[i];
    const double angle_W = chassis_yaw + angle_R;
    const Eigen::Vector3d direction_W(std::cos(angle_W), std::sin(angle_W), 0.0);
    double range = cast(world, origin_W, direction_W);
    if (config_.noise_stddev_m > 0.0 && range < config_.max_range_m) {
      range = std::clamp(range + config_.noise_stddev_m * noise_(noise_rng_), config_.min_range_m, config_.max_range_m);
    }
    scan.angle_rad[i] = angle_R;
    scan.range_m[i] = range;
  }
}

}  // namespace protean::sim
