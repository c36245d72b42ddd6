#include "controllers/avoiders/tangent_bug.hpp"

#include <cmath>

namespace protean::controllers {

namespace {
constexpr double kHeuristicMarginM = 0.05;  ///< h must grow this much to call it a local minimum
constexpr double kJumpM = 0.15;             ///< range jump that marks an obstacle end
constexpr double kCorridorShare = 0.8;      ///< corridor half-width as a share of the clearance
constexpr double kImprovementM = 0.05;      ///< d_followed must fall this much to count as progress
constexpr int kLocalMinimumTicks = 5;       ///< the heuristic must stay up this many control ticks
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

TangentBug::TangentBug(const TangentBugConfig& config, const GoToGoalConfig& steering, const BodyFootprint& body)
    : config_(config),
      steering_(steering),
      follower_({config.clearance_m, config.follow_gain, steering}),
      guard_(speed_guard_for(config.clearance_m, steering.max_accel_mps2, body)) {}

void TangentBug::reset_goal() {
  mode_ = Mode::to_goal;
  committed_side_ = 0;
  best_heuristic_m_ = kInfinity;
  rising_ticks_ = 0;
  d_reach_m_ = kInfinity;
  follower_.reset();
  guard_.reset();
  forget_boundary();
  unreachable_.reset();
}

std::string_view TangentBug::mode() const {
  switch (mode_) {
    case Mode::to_goal: return "to_goal";
    case Mode::to_end: return "to_end";
    case Mode::follow: return "follow";
  }
  return "to_goal";
}

DriveCommand TangentBug::step(const Pose2& pose, const RangeScan& scan, const Eigen::Vector2d& goal_m, double t_s) {
  to_world(pose, scan, points_);
  const DriveCommand d = decide(pose, goal_m, t_s);
  // Following hugs a boundary: speed by what is straight ahead, but for a swept turn the
  // follower found clear all along its arc. Motion to the goal or to an obstacle's end:
  // by the braking distance on its arc, so a dodge is driven at speed.
  const bool straight = mode_ == Mode::follow && !swept_;
  return straight ? guard_.straight(d, pose, points_) : guard_.on_arc(d, pose, points_);
}

void TangentBug::stop_following(int committed_side, bool forget_followed) {
  mode_ = Mode::to_goal;
  committed_side_ = committed_side;
  best_heuristic_m_ = kInfinity;
  rising_ticks_ = 0;
  follower_.reset();
  if (forget_followed) forget_boundary();
}

void TangentBug::forget_boundary() {
  d_followed_m_ = kInfinity;
  d_followed_at_anchor_m_ = kInfinity;
  loop_.stop();
}

std::optional<DriveCommand> TangentBug::start_following(int side, const Pose2& pose, const Eigen::Vector2d& goal_m,
                                                        double t_s) {
  for (const int candidate : {side, -side}) {
    follower_.reset();
    const auto step = follower_.step(pose, points_, candidate);
    if (!step) continue;
    mode_ = Mode::follow;
    swept_ = step->swept;
    side_ = candidate;
    if (step->ray) d_followed_m_ = std::min(d_followed_m_, obstacle_closest_distance(points_, *step->ray, kJumpM, goal_m));
    // The loop is watched from the first following on: leaving for a point that turns out
    // to lead nowhere and following again is part of the same loop.
    if (!loop_.running()) {
      loop_.start(pose.position_m(), pose.yaw_rad, t_s);
      d_followed_at_anchor_m_ = d_followed_m_;
    }
    return step->command;
  }
  return std::nullopt;
}

std::optional<DriveCommand> TangentBug::keep_following(const Pose2& pose, const Eigen::Vector2d& goal_m, double t_s,
                                                       bool goal_clear) {
  const auto step = follower_.step(pose, points_, side_);
  if (!step) {
    // The followed boundary vanished: what was learnt of it may have been fictive, so
    // d_followed goes; but keep going round the way the robot was, or a real obstacle
    // behind the fictive one is started afresh from either side after every FTO.
    stop_following(side_, true);
    return std::nullopt;
  }
  swept_ = step->swept;
  if (step->vanished) {
    // Part of the followed obstacle was fictive: what was learnt of it goes (d_followed,
    // the loop), the way round stays.
    forget_boundary();
    loop_.start(pose.position_m(), pose.yaw_rad, t_s);
  }
  if (step->ray) d_followed_m_ = std::min(d_followed_m_, obstacle_closest_distance(points_, *step->ray, kJumpM, goal_m));
  if (d_followed_m_ < d_followed_at_anchor_m_ - kImprovementM) {
    // Progress: a nearer part of the boundary. The loop is watched from here.
    loop_.start(pose.position_m(), pose.yaw_rad, t_s);
    d_followed_at_anchor_m_ = d_followed_m_;
  }
  d_reach_m_ = reach_distance(points_, goal_m, kCorridorShare * config_.clearance_m);
  // The goal in clear view: within the sensor's range with the way to it free. (Beyond
  // the range a free corridor says nothing: d_reach decides.)
  if (goal_clear && (goal_m - pose.position_m()).norm() <= points_.max_range_m) {
    stop_following(0, true);
    return std::nullopt;
  }
  if (d_reach_m_ < d_followed_m_ - config_.leave_margin_m) {
    // A way nearer the goal than any of the boundary: d_followed stays as the bar the
    // next following must clear.
    stop_following(side_, false);
    return std::nullopt;
  }
  return step->command;
}

DriveCommand TangentBug::decide(const Pose2& pose, const Eigen::Vector2d& goal_m, double t_s) {
  const Eigen::Vector2d x = pose.position_m();
  if (const auto loop = loop_.update(x, pose.yaw_rad, t_s)) {
    unreachable_ = UnreachableGoal{loop->since_s, loop->at_s, loop->path_m};
  }
  const double half_width = kCorridorShare * config_.clearance_m;
  // Hysteresis: once avoiding, the way to the goal must be clear by the whole clearance
  // to count as clear, or an obstacle corner on the corridor's edge makes the mode
  // flicker tick by tick and the robot stand turning back and forth.
  const double goal_half_width = mode_ == Mode::to_goal ? half_width : config_.clearance_m;
  const bool goal_clear = corridor_clear(points_, x, goal_m, goal_half_width);

  if (mode_ == Mode::follow) {
    if (const auto command = keep_following(pose, goal_m, t_s, goal_clear)) return *command;
  }

  // Nearer the goal than any point of the boundary followed: that obstacle is behind.
  if ((goal_m - x).norm() < d_followed_m_) forget_boundary();
  if (goal_clear) {
    mode_ = Mode::to_goal;
    committed_side_ = 0;
    best_heuristic_m_ = kInfinity;
    rising_ticks_ = 0;
    return steer_toward(pose, goal_m, steering_);
  }

  obstacle_ends(points_, config_.clearance_m, kJumpM, ends_);
  const ObstacleEnd* best = nullptr;
  double best_h = kInfinity;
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
    if (const auto command = start_following(side_, pose, goal_m, t_s)) return *command;
    return steer_toward(pose, goal_m, steering_);
  }
  // A local minimum: the heuristic of the best end has risen above the least it reached
  // (going on would take the robot away from the goal), and stays up for a few ticks, not
  // one tick's jitter of the ends as the rays see more of an obstacle coming into view.
  const bool rising = best_h > best_heuristic_m_ + kHeuristicMarginM;
  rising_ticks_ = rising ? rising_ticks_ + 1 : 0;
  if (rising_ticks_ >= kLocalMinimumTicks) {
    // Keep going round the way the robot already was: the new end may be on the far side.
    if (const auto command = start_following(mode_ == Mode::to_end ? side_ : best->obstacle_side, pose, goal_m, t_s)) {
      return *command;
    }
  }
  best_heuristic_m_ = std::min(best_heuristic_m_, best_h);
  mode_ = Mode::to_end;
  side_ = best->obstacle_side;
  // One side per encounter: the way round chosen at first sight is kept until the goal
  // is in clear view again (no pivoting from one end to the other as the view changes).
  if (committed_side_ == 0) committed_side_ = side_;
  target_m_ = best->target_m;
  return steer_toward(pose, best->target_m, steering_);
}

}  // namespace protean::controllers
