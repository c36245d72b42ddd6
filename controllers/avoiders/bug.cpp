#include "controllers/avoiders/bug.hpp"

#include <cmath>

#include "controllers/avoiders/speed_guard.hpp"

namespace protean::controllers {

namespace {
constexpr int kBugSide = 1;                 ///< Bug0/Bug2 keep the obstacle on the left
constexpr double kOnLineM = 0.1;            ///< Bug2: "on the m-line" within this
constexpr double kCorridorShare = 0.8;

double distance_to_line(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double length = d.norm();
  if (length < 1e-9) return (p - a).norm();
  return std::abs((p - a).x() * d.y() - (p - a).y() * d.x()) / length;
}
}  // namespace

BugAvoider::BugAvoider(Variant variant, const BugConfig& config, const GoToGoalConfig& steering)
    : variant_(variant), config_(config), steering_(steering), follower_({config.clearance_m, config.follow_gain, steering}) {}

void BugAvoider::reset_goal() {
  following_ = false;
  m_line_start_.reset();
}

DriveCommand BugAvoider::step(const Pose2& pose, const RangeScan& scan, const Eigen::Vector2d& goal_m, double) {
  to_world(pose, scan, points_);
  const double body = BoundaryFollowerConfig::kBodyShare * config_.clearance_m;
  return guard_speed(decide(pose, goal_m), pose, points_,
                     {body, config_.clearance_m - 0.02, config_.clearance_m + 0.1, body + 0.02});
}

DriveCommand BugAvoider::decide(const Pose2& pose, const Eigen::Vector2d& goal_m) {
  const Eigen::Vector2d x = pose.position_m();
  if (!m_line_start_) m_line_start_ = x;
  const bool clear = corridor_clear(points_, x, goal_m, kCorridorShare * config_.clearance_m);
  const double to_goal = (goal_m - x).norm();
  if (following_) {
    bool leave = clear;
    if (variant_ == Variant::bug2) {
      leave = clear && distance_to_line(x, *m_line_start_, goal_m) < kOnLineM && to_goal < hit_distance_m_ - kOnLineM;
    }
    const auto command = follower_.step(pose, points_, kBugSide);
    if (!command) leave = true;  // the obstacle is gone
    if (!leave) return *command;
    following_ = false;
  }
  if (clear) return steer_toward(pose, goal_m, steering_);
  following_ = true;
  hit_distance_m_ = to_goal;
  if (const auto command = follower_.step(pose, points_, kBugSide)) return *command;
  return steer_toward(pose, goal_m, steering_);
}

}  // namespace protean::controllers
