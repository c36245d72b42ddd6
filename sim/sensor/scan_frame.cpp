#include "sim/sensor/scan_frame.hpp"

#include <algorithm>
#include <numbers>

#include "controllers/core/angles.hpp"

namespace protean::sim {

void begin_scan(const RangeSensorConfig& config, double t_s, std::size_t rays, controllers::RangeScan& scan) {
  scan.t_s = t_s;
  scan.max_range_m = config.max_range_m;
  scan.min_range_m = config.min_range_m;
  scan.origin_R = config.mount_position_m.head<2>();
  scan.mount_yaw_rad = controllers::deg_to_rad(config.mount_yaw_deg);
  scan.angle_rad.resize(rays);
  scan.range_m.resize(rays);
}

double RangeNoise::noisy(double range_m) { return std::clamp(range_m + stddev_m_ * unit_(rng_), min_m_, max_m_); }

}  // namespace protean::sim
