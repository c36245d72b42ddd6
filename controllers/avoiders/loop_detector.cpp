#include "controllers/avoiders/loop_detector.hpp"

#include <algorithm>
#include <cmath>

#include "controllers/core/types.hpp"

namespace protean::controllers {

void LoopDetector::start(const Eigen::Vector2d& position_m, double yaw_rad, double t_s) {
  running_ = true;
  breadcrumbs_.clear();
  last_m_ = position_m;
  path_m_ = 0.0;
  next_breadcrumb_m_ = 0.0;
  update(position_m, yaw_rad, t_s);
}

void LoopDetector::stop() {
  running_ = false;
  breadcrumbs_.clear();
}

std::optional<ClosedLoop> LoopDetector::update(const Eigen::Vector2d& position_m, double yaw_rad, double t_s) {
  if (!running_) return std::nullopt;
  path_m_ += (position_m - last_m_).norm();
  last_m_ = position_m;
  std::optional<ClosedLoop> loop;
  for (auto& crumb : breadcrumbs_) {
    const double distance = (position_m - crumb.position_m).norm();
    crumb.farthest_m = std::max(crumb.farthest_m, distance);
    if (!loop && distance < config_.return_radius_m && crumb.farthest_m > config_.leave_radius_m &&
        path_m_ - crumb.path_m >= config_.min_path_m &&
        std::abs(wrap_angle(yaw_rad - crumb.yaw_rad)) < config_.max_heading_change_rad) {
      loop = ClosedLoop{crumb.t_s, t_s, path_m_ - crumb.path_m};
    }
  }
  if (loop) {
    start(position_m, yaw_rad, t_s);
    return loop;
  }
  if (path_m_ >= next_breadcrumb_m_) {
    if (breadcrumbs_.size() >= config_.max_breadcrumbs) breadcrumbs_.erase(breadcrumbs_.begin());
    breadcrumbs_.push_back({position_m, yaw_rad, t_s, path_m_, 0.0});
    next_breadcrumb_m_ = path_m_ + config_.spacing_m;
  }
  return std::nullopt;
}

}  // namespace protean::controllers
