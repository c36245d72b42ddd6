#pragma once
// TangentBug (Kamon, Rimon & Rivlin 1998) for a range sensor of finite range.
//
// Motion to goal: straight at the goal while the corridor to it is clear; otherwise
// toward the end O_i of the visible obstacles (range discontinuities, offset by the
// clearance) that minimises d(x, O_i) + d(O_i, goal). When that heuristic distance
// stops decreasing (a local minimum), boundary following starts, obstacle on the side
// of the last chosen end. While following:
//   * d_followed is the least distance to the goal of the followed obstacle's boundary
//     over everything followed so far for this goal (it is kept when following is left
//     for a nearer point, so the next following must do better still: progress);
//   * following goes round convex corners and wall ends, obstacle on the same side;
//   * it ends when d_reach (the closest point to the goal the robot could drive to in
//     the sensed free space) < d_followed - margin, or when the goal is in clear view
//     (in range, the way free), or when the followed boundary vanished with nothing left
//     beside the robot (an FTO that ended: the rays see through where it was);
//   * when the robot comes back onto its own track heading the same way with no progress
//     in d_followed since, it has been all the way round: the goal is unreachable
//     (`unreachable()`), and it goes on following (the run decides).
// The side is chosen once per encounter: until the goal is in clear view again, motion
// to goal keeps to ends on the side it first went for or was going round (no reversal).
// Knowing the workspace, it never heads for an end whose way round passes within the
// clearance of the border (a gap between an obstacle and the border the robot cannot
// use, seen before the border is in range); it never follows the border itself, and when
// the end of the followed obstacle ahead leaves no such gap it turns back to go round the
// obstacle's other side: the border is not followed round the room. Closed at both ends
// (turned back at one, then the other, then the first again with no progress), the goal
// is shut off: `unreachable()`.

#include <limits>
#include <optional>
#include <vector>

#include "controllers/avoiders/boundary_follower.hpp"
#include "controllers/avoiders/loop_detector.hpp"
#include "controllers/avoiders/speed_guard.hpp"
#include "controllers/core/avoider.hpp"
#include "controllers/core/controller_config.hpp"
#include "controllers/mission/workspace.hpp"

namespace protean::controllers {

class TangentBug final : public Avoider {
 public:
  TangentBug(const TangentBugConfig& config, const GoToGoalConfig& steering, const BodyFootprint& body = {},
             const std::optional<Workspace>& workspace = std::nullopt);
  DriveCommand step(const Pose2& pose, const RangeScan& scan, const Eigen::Vector2d& goal_m, double t_s) override;
  void reset_goal() override;
  std::string_view mode() const override;
  bool avoiding() const override { return mode_ != Mode::to_goal; }
  std::optional<UnreachableGoal> unreachable() const override { return unreachable_; }

  /// What the last step saw and chose (for drawing and debugging).
  const std::vector<ObstacleEnd>& ends() const { return ends_; }
  const Eigen::Vector2d& target_m() const { return target_m_; }
  double d_followed_m() const { return d_followed_m_; }
  double d_reach_m() const { return d_reach_m_; }

 private:
  enum class Mode { to_goal, to_end, follow };
  DriveCommand decide(const Pose2& pose, const Eigen::Vector2d& goal_m, double t_s);
  /// Begins following with the obstacle on `side` (or, if nothing is sensed there, the other).
  std::optional<DriveCommand> start_following(int side, const Pose2& pose, const Eigen::Vector2d& goal_m, double t_s);
  /// One tick of following; empty when following ends this tick.
  std::optional<DriveCommand> keep_following(const Pose2& pose, const Eigen::Vector2d& goal_m, double t_s,
                                             bool goal_clear);
  /// Whether the end of the obstacle seen by `followed_ray` that following goes round next
  /// leaves no way past the border.
  bool way_round_closed(std::size_t followed_ray);
  /// Whether the way round by `end` passes nearer the border than the clearance (closed,
  /// as a gap between two obstacles narrower than the robot needs).
  bool closed_by_border(const ObstacleEnd& end) const;
  /// Back to motion to goal; `committed_side` 0 frees the choice of ends.
  void stop_following(int committed_side, bool forget_followed);
  /// Forgets d_followed and stops watching for a loop (a new obstacle, or none).
  void forget_boundary();

  TangentBugConfig config_;
  GoToGoalConfig steering_;
  std::optional<Workspace> workspace_;  ///< the border, when the avoider knows it
  BoundaryFollower follower_;
  LoopDetector loop_;
  SpeedGuard guard_;
  ScanPoints points_;
  std::vector<ObstacleEnd> ends_;
  Mode mode_ = Mode::to_goal;
  int side_ = 1;
  bool swept_ = false;  ///< the follower's last command was a swept turn checked clear on its arc
  std::optional<Eigen::Vector2d> turned_back_at_m_;  ///< where following last turned back at the border
  int turned_back_ = 0;                              ///< times following turned back at the border in this encounter
  double first_turned_back_s_ = 0.0;                 ///< when it first did (s)
  double d_followed_at_turn_m_ = std::numeric_limits<double>::infinity();  ///< d_followed then
  int committed_side_ = 0;  ///< 0: free to choose; else only ends with this obstacle side
  double best_heuristic_m_ = std::numeric_limits<double>::infinity();
  int rising_ticks_ = 0;  ///< control ticks the heuristic has stayed above its best
  double d_followed_m_ = std::numeric_limits<double>::infinity();
  double d_followed_at_anchor_m_ = std::numeric_limits<double>::infinity();  ///< when the loop was anchored
  double d_reach_m_ = std::numeric_limits<double>::infinity();
  Eigen::Vector2d target_m_{0, 0};
  std::optional<UnreachableGoal> unreachable_;
};

}  // namespace protean::controllers
