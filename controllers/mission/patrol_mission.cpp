#include "controllers/mission/patrol_mission.hpp"

#include <algorithm>
#include <cmath>

namespace protean::controllers {

PatrolMission::PatrolMission(MissionConfig config, const Eigen::Vector2d& start_m)
    : config_(std::move(config)), visited_in_lap_(config_.waypoints_m.size(), false) {
  if ((start_m - config_.waypoints_m.front()).norm() <= config_.reach_tolerance_m && config_.waypoints_m.size() > 1) {
    lap_start_s_ = 0.0;
    target_ = 1;
  }
  start_goal(0.0, start_m);
}

std::size_t PatrolMission::step_from(std::size_t waypoint) const {
  const std::size_t count = config_.waypoints_m.size();
  return direction_ > 0 ? (waypoint + 1) % count : (waypoint + count - 1) % count;
}

bool PatrolMission::turn_back(const Eigen::Vector2d& position_m, double t_s) {
  if (finished_ || !config_.loop || route_ != nullptr || config_.waypoints_m.size() < 2) return false;
  direction_ = -direction_;
  target_ = step_from(target_);
  // A new goal, but not new progress: the stall clocks run on, so that a team that keeps
  // turning back where it stands is found stuck (a turn's hold is excused, excuse_stall).
  (void)t_s;
  best_distance_m_ = (goal_m() - position_m).norm();
  ground_covered_.clear();
  ground_covered_.insert(position_m);
  for (auto& crossed : ground_crossed_) crossed.clear();
  heading_from_m_ = position_m;
  return true;
}

void PatrolMission::excuse_stall(double duration_s) {
  last_progress_s_ += duration_s;
  last_headway_s_ += duration_s;
}

void PatrolMission::start_goal(double t_s, const Eigen::Vector2d& position_m) {
  best_distance_m_ = (goal_m() - position_m).norm();
  last_progress_s_ = t_s;
  last_headway_s_ = t_s;
  ground_covered_.clear();
  ground_covered_.insert(position_m);
  for (auto& crossed : ground_crossed_) crossed.clear();
  heading_from_m_ = position_m;
}

bool PatrolMission::update(const Eigen::Vector2d& position_m, double t_s) {
  if (finished_) return false;
  const double distance_m = (goal_m() - position_m).norm();
  if (distance_m < best_distance_m_ - progress_step_m) {
    best_distance_m_ = distance_m;
    last_progress_s_ = t_s;
    last_headway_s_ = t_s;
  }
  if (ground_covered_.insert(position_m)) last_headway_s_ = t_s;
  const Eigen::Vector2d moved_m = position_m - heading_from_m_;
  if (moved_m.norm() >= heading_step_m) {
    // The quarter of the compass the motion is in: 0 east, 1 north, 2 west, 3 south.
    const int quarter =
        std::abs(moved_m.x()) >= std::abs(moved_m.y()) ? (moved_m.x() >= 0.0 ? 0 : 2) : (moved_m.y() >= 0.0 ? 1 : 3);
    if (ground_crossed_[static_cast<std::size_t>(quarter)].insert(position_m)) last_headway_s_ = t_s;
    heading_from_m_ = position_m;
  }
  if (distance_m > config_.reach_tolerance_m) return false;
  reach_errors_m_.push_back(distance_m);

  const std::size_t count = config_.waypoints_m.size();
  const bool at_first = target_ == 0;
  const bool at_last = target_ + 1 == count;
  const bool route_ends = !config_.loop && at_last;
  // Reaching the first waypoint closes a lap and starts the next, unless it is also the
  // end of an open route (a single waypoint): that lap runs from the start.
  // (On the contour every other waypoint has been visited by then; a route that turns
  // back may reach the first again before, and the lap goes on.)
  const bool lap_covered =
      std::all_of(visited_in_lap_.begin() + 1, visited_in_lap_.end(), [](bool visited) { return visited; });
  if (at_first && !route_ends && (!lap_start_s_ || lap_covered)) {
    if (lap_start_s_) {
      laps_.push_back({laps_completed() + 1, *lap_start_s_, t_s});
      if (config_.laps > 0 && laps_completed() >= config_.laps) finished_ = true;
    }
    lap_start_s_ = t_s;
    std::fill(visited_in_lap_.begin(), visited_in_lap_.end(), false);
  }
  visited_in_lap_[target_] = true;
  if (route_ends) {
    // An open route: one pass over the waypoints is one lap.
    laps_.push_back({laps_completed() + 1, lap_start_s_.value_or(0.0), t_s});
    finished_ = true;
    return true;
  }
  target_ = route_ != nullptr && config_.loop ? route_->next(target_, count) % count : step_from(target_);
  if (count == 1) finished_ = true;
  start_goal(t_s, position_m);
  return true;
}

}  // namespace protean::controllers
