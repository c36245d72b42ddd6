#include "controllers/avoiders/tangent_bug.hpp"

#include <cmath>

namespace protean::controllers {

namespace {
constexpr double kHeuristicMarginM = 0.05;  ///< h must grow this much to call it a local minimum
constexpr double kJumpM = 0.15;             ///< range jump that marks an obstacle end
constexpr double kCorridorShare = 0.8;      ///< corridor half-width as a share of the clearance
}  // namespace

TangentBug::TangentBug(const TangentBugConfig& config, const GoToGoalConfig& steering)
    : config_(config),
      steering_(steering),
      follower_({config.clearance_m, config.follow_gain, steering}),
      guard_{BoundaryFollowerConfig::kBodyShare * config.clearance_m, config.clearance_m - 0.02,
             config.clearance_m + 0.1, BoundaryFollowerConfig::kBodyShare * config.clearance_m + 0.02} {}

void TangentBug::reset_goal() {
  mode_ = Mode::to_goal;
  committed_side_ = 0;
  best_heuristic_m_ = std::numeric_limits<double>::infinity();
  d_followed_m_ = std::numeric_limits<double>::infinity();
}

std::string_view TangentBug::mode() const {
  switch (mode_) {
    case Mode::to_goal: return "to_goal";
    case Mode::to_end: return "to_end";
    case Mode::follow: return "follow";
  }
  return "to_goal";
}

void TangentBug::start_following(int side, const Eigen::Vector2d& goal_m) {
  mode_ = Mode::follow;
  side_ = side;
  d_followed_m_ = closest_hit_distance(points_, goal_m);
}

DriveCommand TangentBug::step(const Pose2& pose, const RangeScan& scan, const Eigen::Vector2d& goal_m, double) {
  to_world(pose, scan, points_);
  return guard_speed(decide(pose, goal_m), pose, points_, guard_);
}

DriveCommand TangentBug::decide(const Pose2& pose, const Eigen::Vector2d& goal_m) {
  const Eigen::Vector2d x = pose.position_m();
  const double half_width = kCorridorShare * config_.clearance_m;
  // Hysteresis: once avoiding, the way to the goal must be clear by the whole clearance
  // to count as clear, or an obstacle corner on the corridor's edge makes the mode
  // flicker tick by tick and the robot stand turning back and forth.
  const double goal_half_width = mode_ == Mode::to_goal ? half_width : config_.clearance_m;
  const bool goal_clear = corridor_clear(points_, x, goal_m, goal_half_width);

  if (mode_ == Mode::follow) {
    d_followed_m_ = std::min(d_followed_m_, closest_hit_distance(points_, goal_m));
    const double d_reach = reach_distance(points_, goal_m, config_.clearance_m);
    const auto command = follower_.step(pose, points_, side_);
    const bool leave = goal_clear || d_reach < d_followed_m_ - config_.leave_margin_m || !command;
    if (!leave) return *command;
    mode_ = Mode::to_goal;
    committed_side_ = command ? side_ : 0;
    best_heuristic_m_ = std::numeric_limits<double>::infinity();
  }

  if (goal_clear) {
    mode_ = Mode::to_goal;
    committed_side_ = 0;
    best_heuristic_m_ = std::numeric_limits<double>::infinity();
    return steer_toward(pose, goal_m, steering_);
  }

  obstacle_ends(points_, config_.clearance_m, kJumpM, ends_);
  const ObstacleEnd* best = nullptr;
  double best_h = std::numeric_limits<double>::infinity();
  bool committed_available = false;
  for (const auto& end : ends_) {
    committed_available = committed_available || end.obstacle_side == committed_side_;
  }
  for (const auto& end : ends_) {
    if (committed_available && end.obstacle_side != committed_side_) continue;
    if (!corridor_clear(points_, x, end.target_m, half_width)) continue;
    const double h = (end.target_m - x).norm() + (goal_m - end.target_m).norm();
    if (h < best_h) {
      best_h = h;
      best = &end;
    }
  }
  if (best == nullptr) {
    // Hemmed in on every side that is visible: follow what is nearest.
    start_following(side_, goal_m);
    if (const auto command = follower_.step(pose, points_, side_)) return *command;
    return steer_toward(pose, goal_m, steering_);
  }
  if (best_h > best_heuristic_m_ + kHeuristicMarginM) {
    // Keep going round the way the robot already was: the new end may be on the far side.
    start_following(mode_ == Mode::to_end ? side_ : best->obstacle_side, goal_m);
    if (const auto command = follower_.step(pose, points_, side_)) return *command;
  }
  best_heuristic_m_ = std::min(best_heuristic_m_, best_h);
  mode_ = Mode::to_end;
  side_ = best->obstacle_side;
  target_m_ = best->target_m;
  return steer_toward(pose, best->target_m, steering_);
}

}  // namespace protean::controllers
