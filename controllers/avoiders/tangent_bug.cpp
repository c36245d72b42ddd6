#include "controllers/avoiders/tangent_bug.hpp"

#include <algorithm>
#include <cmath>

#include "controllers/avoiders/scan_geometry.hpp"

namespace protean::controllers {

namespace {
constexpr double kHeuristicMarginM = 0.05;  ///< h must grow this much to call it a local minimum
constexpr double kImprovementM = 0.05;      ///< d_followed must fall this much to count as progress
constexpr double kSameEndM = 0.15;          ///< an end this near the last target is the same end
constexpr double kTurnBackAgainM = 0.5;     ///< following turns back at the border again only this far on
// The corridor share the end headed for must keep: less than the full corridor (0.8 of
// the clearance), more than the speed guard's body-wide one (0.7), or an end it would
// stop short of is kept for ever.
constexpr double kKeepShare = 0.9;
constexpr int kLocalMinimumTicks = 5;  ///< the heuristic must stay up this many control ticks
constexpr double kBesideM = 0.1;       ///< a hit within the clearance and this of the robot: it is at the boundary (m)
constexpr double kDetourM = 0.5;       ///< an open end worse than a closed one by this is a detour (m)
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

TangentBug::TangentBug(const TangentBugConfig& config, const GoToGoalConfig& steering, const BodyFootprint& body,
                       const std::optional<Workspace>& workspace)
    : config_(config),
      steering_(steering),
      workspace_(workspace),
      follower_({config.clearance_m, config.follow_gain, steering, workspace}),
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
    case Mode::to_goal:
      return "to_goal";
    case Mode::to_end:
      return "to_end";
    case Mode::follow:
      return "follow";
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
  const DriveCommand command = straight ? guard_.straight(d, pose, points_) : guard_.on_arc(d, pose, points_);
  if (guard_.take_unwound()) {
    // The way round it was taking led into a wedge the guard backed out of: the other way.
    side_ = -side_;
    if (committed_side_ != 0) committed_side_ = side_;
    follower_.reset();
  }
  return command;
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
  turned_back_at_m_.reset();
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
    if (step->ray)
      d_followed_m_ = std::min(d_followed_m_, obstacle_closest_distance(points_, *step->ray, kObstacleJumpM, goal_m));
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
  // The end of the followed obstacle the robot is going round leaves no way past the
  // border (its aim point, as motion to goal would take it, within the clearance of the
  // border): the way round this obstacle is not along the border (the long way round the
  // room) but back round its other side. Closed there too, it turns back again; back at
  // the first end with no nearer point of the boundary found, the obstacle and the border
  // shut it off from the goal: that is a loop closed (the run decides, knowing whether
  // FTOs were about). Not again before it has got somewhere, or it would turn on the spot
  // between two closed ends in view.
  if (workspace_ && step->ray && way_round_closed(*step->ray) &&
      (!turned_back_at_m_ || (pose.position_m() - *turned_back_at_m_).norm() > kTurnBackAgainM)) {
    if (!turned_back_at_m_) {
      // The loop is watched from here: what the robot passed arriving is no part of it.
      loop_.start(pose.position_m(), pose.yaw_rad, t_s);
      first_turned_back_s_ = t_s;
      d_followed_at_turn_m_ = d_followed_m_;
      turned_back_ = 0;
    }
    if (++turned_back_ >= 3 && d_followed_m_ > d_followed_at_turn_m_ - kImprovementM) {
      unreachable_ = UnreachableGoal{first_turned_back_s_, t_s, loop_.path_m()};
    }
    turned_back_at_m_ = pose.position_m();
    side_ = -side_;
    committed_side_ = side_;
    // The follower keeps the point it followed: with nothing on the new side yet, it
    // turns round to keep that point on it.
    if (const auto turned = follower_.step(pose, points_, side_)) {
      swept_ = turned->swept;
      return turned->command;
    }
    stop_following(side_, false);
    return std::nullopt;
  }
  swept_ = step->swept;
  if (step->vanished) {
    // Part of the followed obstacle was fictive: what was learnt of it goes (d_followed,
    // the loop), and so does the way round, chosen with the fictive part in the way.
    // Motion to goal chooses afresh in the real world (no FTO appears while the avoider
    // goes round a real obstacle, so a choice made now stands).
    stop_following(0, true);
    return std::nullopt;
  }
  if (step->ray)
    d_followed_m_ = std::min(d_followed_m_, obstacle_closest_distance(points_, *step->ray, kObstacleJumpM, goal_m));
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

bool TangentBug::way_round_closed(std::size_t followed_ray) {
  const std::vector<std::size_t> rays = obstacle_rays(points_, followed_ray, kObstacleJumpM);
  obstacle_ends(points_, config_.clearance_m, kObstacleJumpM, ends_);
  for (const ObstacleEnd& end : ends_) {
    // Passed with the obstacle on the side it is followed on: the end ahead.
    if (end.obstacle_side != side_ || std::find(rays.begin(), rays.end(), end.ray) == rays.end()) continue;
    if (closed_by_border(end)) return true;
  }
  return false;
}

bool TangentBug::closed_by_border(const ObstacleEnd& end) const {
  return workspace_ && inside_distance_m(*workspace_, end.target_m) < config_.clearance_m;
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
  // And driving to the goal, what is beside the robot's rear is no longer in its way (the
  // guard keeps the corners' swing off it): only hits ahead of the pose point count, or a
  // corner on the corridor's back edge, swung in and out by the pose point as the robot
  // turns on the spot about the axle, flips the mode tick by tick.
  const double goal_behind_m = mode_ == Mode::to_goal ? 0.0 : 0.05;
  const bool goal_clear = corridor_clear(points_, x, goal_m, goal_half_width, 0.0, goal_behind_m);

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

  obstacle_ends(points_, config_.clearance_m, kObstacleJumpM, ends_);
  if (workspace_) {
    // A way round that passes nearer the border than the clearance is closed.
    std::erase_if(ends_, [&](const ObstacleEnd& end) { return closed_by_border(end); });
  }
  const ObstacleEnd* best = nullptr;
  double best_h = kInfinity;
  const ObstacleEnd* best_closed = nullptr;  // the best end whatever its corridor
  double best_closed_h = kInfinity;
  bool committed_available = false;
  for (const auto& end : ends_) {
    committed_available = committed_available || end.obstacle_side == committed_side_;
  }
  for (const auto& end : ends_) {
    if (committed_available && end.obstacle_side != committed_side_) continue;
    // Hysteresis again: the end the robot is heading for stays open while its corridor is
    // clear at a little less than the full width, or a corner on the corridor's edge, seen
    // by other rays as the robot turns, closes and opens it tick by tick and the robot
    // stands turning between it and another end.
    const bool current = mode_ == Mode::to_end && (end.target_m - target_m_).norm() < kSameEndM;
    const double h = (end.target_m - x).norm() + (goal_m - end.target_m).norm();
    if (h < best_closed_h) {
      best_closed_h = h;
      best_closed = &end;
    }
    if (!corridor_clear(points_, x, end.target_m, current ? kKeepShare * half_width : half_width)) continue;
    if (h < best_h) {
      best_h = h;
      best = &end;
    }
  }
  if (best == nullptr) {
    // Hemmed in on every side that is visible: follow what is nearest, round the way of
    // the best end in view (whose corridor is closed from here), else the way it went.
    const int side = best_closed ? best_closed->obstacle_side : side_;
    if (const auto command = start_following(side, pose, goal_m, t_s)) return *command;
    return steer_toward(pose, goal_m, steering_);
  }
  // At the boundary on first sight (an obstacle within the clearance of the robot, as
  // where a dodge has put it), with the best end's corridor closed (its own corner beside
  // the robot closes it) and every open end a detour: it goes round the best end's way,
  // following, not the long way round by an end in the open (the whole of a block, after
  // a dodge that put the robot between it and a wall).
  if (committed_side_ == 0 && best_closed != nullptr && best_closed->obstacle_side != best->obstacle_side &&
      best_closed_h + kDetourM < best_h && nearest_hit_distance(points_, x) < config_.clearance_m + kBesideM) {
    if (const auto command = start_following(best_closed->obstacle_side, pose, goal_m, t_s)) return *command;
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
