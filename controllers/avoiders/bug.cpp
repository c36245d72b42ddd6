#include "controllers/avoiders/bug.hpp"

#include <cmath>

#include "controllers/avoiders/scan_geometry.hpp"

namespace protean::controllers {

namespace {
constexpr int kBugSide = 1;       ///< Bug0/Bug2 keep the obstacle on the left
constexpr double kOnLineM = 0.1;  ///< Bug2: "on the m-line" within this

double distance_to_line(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double length = d.norm();
  if (length < 1e-9) return (p - a).norm();
  return std::abs((p - a).x() * d.y() - (p - a).y() * d.x()) / length;
}
}  // namespace

BugAvoider::BugAvoider(Variant variant, const BugConfig& config, const GoToGoalConfig& steering,
                       const BodyFootprint& body)
    : variant_(variant),
      config_(config),
      steering_(steering),
      follower_({config.clearance_m, config.follow_gain, steering}),
      guard_(speed_guard_for(config.clearance_m, steering.max_accel_mps2, body)) {}

void BugAvoider::reset_goal() {
  following_ = false;
  m_line_start_.reset();
  follower_.reset();
  guard_.reset();
}

DriveCommand BugAvoider::step(const Pose2& pose, const RangeScan& scan, const Eigen::Vector2d& goal_m, double) {
  to_world(pose, scan, points_);
  return guard_.straight(decide(pose, goal_m), pose, points_);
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
    const auto step = follower_.step(pose, points_, kBugSide);
    if (!step) leave = true;  // the obstacle is gone
    if (!leave) return step->command;
    following_ = false;
  }
  if (clear) return steer_toward(pose, goal_m, steering_);
  following_ = true;
  hit_distance_m_ = to_goal;
  follower_.reset();
  if (const auto step = follower_.step(pose, points_, kBugSide)) return step->command;
  return steer_toward(pose, goal_m, steering_);
}

}  // namespace protean::controllers
