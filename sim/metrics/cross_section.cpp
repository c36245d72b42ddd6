#include "sim/metrics/cross_section.hpp"

#include <cmath>

namespace protean::sim {

CrossSectionTracker::CrossSectionTracker(const MetricsConfig& config)
    : point_m_(config.cross_section_point_m), axis_(config.cross_section_axis == CrossSectionAxis::x ? 0 : 1) {}

void CrossSectionTracker::observe(const Eigen::Vector2d& position_m) {
  if (previous_) {
    const double a = (*previous_)[axis_] - point_m_[axis_];
    const double b = position_m[axis_] - point_m_[axis_];
    if ((a <= 0.0 && b > 0.0) || (a >= 0.0 && b < 0.0)) {
      const double t = a / (a - b);
      const int other = 1 - axis_;
      const double crossing = (*previous_)[other] + t * (position_m[other] - (*previous_)[other]);
      if (!best_ || std::abs(crossing - point_m_[other]) < std::abs(*best_ - point_m_[other])) best_ = crossing;
    }
  }
  previous_ = position_m;
}

std::optional<double> CrossSectionTracker::take_lap_crossing() {
  const std::optional<double> crossing = best_;
  best_.reset();
  return crossing;
}

}  // namespace protean::sim
