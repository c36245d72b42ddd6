#pragma once
// The ray-cast range sensor: a fan of horizontal rays from its mount on the chassis.
// Rays see real obstacles only (collision filter groups keep out the robot's own
// bodies and the ground); no hit reads max range; hits closer than min range read min
// range; optional seeded Gaussian noise on hits.
//
// Rays that cannot hit are not cast: before a scan the sensor collects the angular
// sectors that the bounding boxes of the objects a ray may see subtend from its origin
// within range, and only rays inside a sector whose segment (up to max range) passes
// through that object's own bounding box, in the object's frame, go to Bullet. A
// bounding box contains its object, so the skipped rays are exactly the ones that would
// read max range; a test checks the scan against casting every ray.

#include <btBulletDynamicsCommon.h>

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "controllers/core/types.hpp"
#include "sim/sensor/range_sensor_config.hpp"
#include "sim/sensor/scan_frame.hpp"

namespace protean::sim {

class RangeSensor {
 public:
  RangeSensor(const RangeSensorConfig& config, std::uint64_t noise_seed);

  /// Casts the rays from the chassis pose `X_W_chassis` into `world` and fills `scan`
  /// (its vectors are reused: no allocation after the first scan).
  void scan(const btCollisionWorld& world, const Eigen::Isometry3d& X_W_chassis, double t_s,
            controllers::RangeScan& scan);

  /// Whether rays that cannot hit are skipped (the default); off casts every ray, the
  /// reference the optimisation is tested against.
  void set_culling(bool on) { culling_ = on; }
  /// Rays handed to Bullet so far, over all scans.
  std::int64_t rays_cast() const { return rays_cast_; }

  /// The ray directions in the robot frame.
  const std::vector<double>& angles_rad() const { return angles_rad_; }
  const RangeSensorConfig& config() const { return config_; }

  /// The range a single ray from `from_W` along the unit `direction_W` reads (no noise).
  double cast(const btCollisionWorld& world, const Eigen::Vector3d& from_W, const Eigen::Vector3d& direction_W) const;

 private:
  /// Directions (world yaw) in which a ray may hit something: centre +- half width, and
  /// the object's bounding box in its own frame, which the ray must pass through.
  struct Sector {
    double centre_rad;
    double half_width_rad;
    const btCollisionObject* object;
    btTransform X_local_W;
    btVector3 local_min, local_max;
  };
  /// The sectors seen from `origin_W` (every direction, for a box the origin is inside).
  void collect_sectors(const btCollisionWorld& world, const Eigen::Vector3d& origin_W);
  /// The objects the ray from `origin_W` at world yaw `angle_W_rad` may hit, up to its
  /// range, into candidates_.
  void candidates(double angle_W_rad, const Eigen::Vector3d& origin_W);
  /// The range the ray reads, Bullet's narrowphase cast against candidates_ alone.
  double cast_at_candidates(const Eigen::Vector3d& from_W, const Eigen::Vector3d& direction_W) const;
  /// The range a ray reads from its callback: its range where it hit nothing.
  double range_of(const btCollisionWorld::ClosestRayResultCallback& callback) const;

  RangeSensorConfig config_;
  std::vector<double> angles_rad_;
  bool culling_ = true;
  std::vector<Sector> sectors_;
  std::vector<const btCollisionObject*> candidates_;
  std::int64_t rays_cast_ = 0;
  RangeNoise noise_;
};

/// The sensor noise's random stream: the scenario seed XOR this (separate streams from
/// the one master seed).
inline constexpr std::uint64_t kSensorNoiseStream = 0x5e45'0000'0000'0001ull;

/// Evenly spread ray angles over `fov_deg` centred on 0 (a full circle has no duplicate).
std::vector<double> ray_angles_rad(std::int64_t ray_count, double fov_deg);

}  // namespace protean::sim
