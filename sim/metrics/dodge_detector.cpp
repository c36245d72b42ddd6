#include "sim/metrics/dodge_detector.hpp"

#include <cmath>
#include <numbers>

#include "controllers/core/angles.hpp"

namespace protean::sim::metrics {

DodgeDetector::DodgeDetector(DodgeDetectorSettings settings) : settings_(std::move(settings)) {
  ring_.resize(static_cast<std::size_t>(settings_.window + 1));
}

void DodgeDetector::observe(double t_s, const Eigen::Vector2d& position_m, std::size_t goal_index) {
  const auto size = static_cast<std::int64_t>(ring_.size());
  ring_[static_cast<std::size_t>(n_ % size)] = position_m;
  const std::int64_t n = n_++;
  const std::size_t count = settings_.waypoints_m.size();
  if (n < settings_.window || goal_index >= count) return;
  const Eigen::Vector2d motion = position_m - ring_[static_cast<std::size_t>((n - settings_.window) % size)];
  const double speed = motion.norm() / (settings_.window * settings_.dt_s);
  const Eigen::Vector2d goal = settings_.waypoints_m[goal_index];
  const Eigen::Vector2d left = settings_.waypoints_m[(goal_index + count - 1) % count];
  const Eigen::Vector2d bearing = goal - position_m;
  // Neither steady nor deviating: turning in place, or at either end of the leg.
  std::optional<double> deviation_deg;
  if (speed >= settings_.min_speed_mps && bearing.norm() >= settings_.clear_m) {
    const double cross = bearing.x() * motion.y() - bearing.y() * motion.x();
    deviation_deg = controllers::rad_to_deg(std::abs(std::atan2(cross, bearing.dot(motion))));
  }
  if (onset_s_) {
    if (deviation_deg && *deviation_deg < settings_.end_deg) {
      dodges_.push_back({*onset_s_, t_s, position_m, goal_index});
      onset_s_.reset();
      steady_since_s_ = t_s;
    }
    return;
  }
  if (!deviation_deg) {
    steady_since_s_.reset();
  } else if (*deviation_deg < settings_.end_deg) {
    if (!steady_since_s_) steady_since_s_ = t_s;
  } else if (*deviation_deg > settings_.onset_deg) {
    const bool steady = steady_since_s_ && t_s - *steady_since_s_ >= settings_.steady_s - 1e-9;
    if (steady && (position_m - left).norm() >= settings_.clear_m) onset_s_ = t_s;
    steady_since_s_.reset();
  }
}

}  // namespace protean::sim::metrics
