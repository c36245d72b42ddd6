#include "sim/metrics/fto_response.hpp"

#include <algorithm>
#include <cmath>

namespace protean::sim::metrics {

void FtoResponseTracker::observe(std::int64_t active_index, const controllers::Pose2& pose, double forward_mps) {
  if (active_index != active_) {
    close();
    active_ = active_index;
    start_ = pose;
  }
  if (active_ == 0) return;
  last_ = pose;
  speed_sum_ += forward_mps;
  ++samples_;
  max_turn_rad_ = std::max(max_turn_rad_, std::abs(controllers::wrap_angle(pose.yaw_rad - start_.yaw_rad)));
}

void FtoResponseTracker::finish() { close(); }

void FtoResponseTracker::close() {
  if (active_ != 0 && samples_ > 0) {
    const Eigen::Vector2d heading = start_.heading();
    const Eigen::Vector2d moved = last_.position_m() - start_.position_m();
    responses_.push_back({active_, speed_sum_ / static_cast<double>(samples_),
                          heading.x() * moved.y() - heading.y() * moved.x(), max_turn_rad_});
  }
  active_ = 0;
  speed_sum_ = 0.0;
  samples_ = 0;
  max_turn_rad_ = 0.0;
}

}  // namespace protean::sim::metrics
