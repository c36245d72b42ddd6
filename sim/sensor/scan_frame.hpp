#pragma once
// What every range sensor shares, whatever casts its rays (Bullet's rayTest or the
// kinematic engine's outlines): the scan's frame and limits, and the seeded noise on hits.

#include <cstddef>
#include <cstdint>
#include <random>

#include "controllers/core/types.hpp"
#include "sim/sensor/range_sensor_config.hpp"

namespace protean::sim {

/// Fills the parts of `scan` every scan of this sensor shares (time, range limits, the
/// mount in the robot frame) and sizes it for `rays` readings.
void begin_scan(const RangeSensorConfig& config, double t_s, std::size_t rays, controllers::RangeScan& scan);

/// Seeded Gaussian noise on hits (readings below max range), clamped into the sensor's
/// range; no noise (and no draw) when noise_stddev_m is 0.
class RangeNoise {
 public:
  RangeNoise(const RangeSensorConfig& config, std::uint64_t seed)
      : stddev_m_(config.noise_stddev_m), min_m_(config.min_range_m), max_m_(config.max_range_m), rng_(seed) {}
  double apply(double range_m) {
    if (stddev_m_ <= 0.0 || range_m >= max_m_) return range_m;
    return noisy(range_m);
  }

 private:
  double stddev_m_, min_m_, max_m_;
  double noisy(double range_m);
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
};

}  // namespace protean::sim
