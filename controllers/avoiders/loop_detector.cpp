#include "controllers/avoiders/loop_detector.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "controllers/core/types.hpp"

namespace protean::controllers {

namespace {
constexpr double kBackwardM = 1e-3;  ///< backing this far in a step is driving backwards (m)
}  // namespace

void LoopDetector::start(const Eigen::Vector2d& position_m, double yaw_rad, double t_s) {
  running_ = true;
  breadcrumbs_.clear();
  last_m_ = position_m;
  path_m_ = 0.0;
  next_breadcrumb_m_ = 0.0;
  update(position_m, yaw_rad, t_s);
}

double LoopDetector::area_since(std::size_t first, const Eigen::Vector2d& position_m) const {
  // The shoelace over the breadcrumbs from `first` on and the robot's position, closed.
  double twice = 0.0;
  Eigen::Vector2d previous = breadcrumbs_[first].position_m;
  for (std::size_t k = first + 1; k <= breadcrumbs_.size(); ++k) {
    const Eigen::Vector2d& next = k < breadcrumbs_.size() ? breadcrumbs_[k].position_m : position_m;
    twice += previous.x() * next.y() - next.x() * previous.y();
    previous = next;
  }
  const Eigen::Vector2d& start = breadcrumbs_[first].position_m;
  twice += previous.x() * start.y() - start.x() * previous.y();
  return 0.5 * twice;
}

void LoopDetector::stop() {
  running_ = false;
  breadcrumbs_.clear();
}

std::optional<ClosedLoop> LoopDetector::update(const Eigen::Vector2d& position_m, double yaw_rad, double t_s) {
  if (!running_) return std::nullopt;
  const Eigen::Vector2d moved = position_m - last_m_;
  path_m_ += moved.norm();
  last_m_ = position_m;
  // The way the robot goes, not the way it faces: creeping back and forth on the spot
  // passes the same points both ways, and that is no loop.
  const double forward_m = moved.dot(Eigen::Vector2d(std::cos(yaw_rad), std::sin(yaw_rad)));
  travel_rad_ = forward_m < -kBackwardM ? wrap_angle(yaw_rad + std::numbers::pi) : yaw_rad;
  std::optional<ClosedLoop> loop;
  for (std::size_t k = 0; k < breadcrumbs_.size(); ++k) {
    auto& crumb = breadcrumbs_[k];
    const double distance = (position_m - crumb.position_m).norm();
    crumb.farthest_m = std::max(crumb.farthest_m, distance);
    if (!loop && distance < config_.return_radius_m && crumb.farthest_m > config_.leave_radius_m &&
        path_m_ - crumb.path_m >= config_.min_path_m &&
        std::abs(wrap_angle(travel_rad_ - crumb.yaw_rad)) < config_.max_heading_change_rad &&
        std::abs(area_since(k, position_m)) >= config_.min_area_m2) {
      loop = ClosedLoop{crumb.t_s, t_s, path_m_ - crumb.path_m};
    }
  }
  if (loop) {
    start(position_m, yaw_rad, t_s);
    return loop;
  }
  if (path_m_ >= next_breadcrumb_m_) {
    if (breadcrumbs_.size() >= config_.max_breadcrumbs) breadcrumbs_.erase(breadcrumbs_.begin());
    breadcrumbs_.push_back({position_m, travel_rad_, t_s, path_m_, 0.0});
    next_breadcrumb_m_ = path_m_ + config_.spacing_m;
  }
  return std::nullopt;
}

}  // namespace protean::controllers
