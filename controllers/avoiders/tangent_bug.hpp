#pragma once
// TangentBug (Kamon, Rimon & Rivlin 1998) for a range sensor of finite range.
//
// Motion to goal: straight at the goal while the corridor to it is clear; otherwise
// toward the end O_i of the visible obstacles (range discontinuities, offset by the
// clearance) that minimises d(x, O_i) + d(O_i, goal). When that heuristic distance
// stops decreasing (a local minimum), boundary following starts, obstacle on the side
// of the last chosen end, with d_followed the least distance to the goal seen on the
// followed boundary. It ends when d_reach (the closest point to the goal in the sensed
// free space) < d_followed - margin, or when the followed obstacle is no longer sensed
// (an FTO that vanished), and motion to goal resumes. Until the goal is in clear view
// again, motion to goal keeps to ends on the side it was going round (no reversal).

#include <limits>
#include <vector>

#include "controllers/avoiders/boundary_follower.hpp"
#include "controllers/avoiders/speed_guard.hpp"
#include "controllers/core/avoider.hpp"
#include "controllers/core/controller_config.hpp"

namespace protean::controllers {

class TangentBug final : public Avoider {
 public:
  TangentBug(const TangentBugConfig& config, const GoToGoalConfig& steering);
  DriveCommand step(const Pose2& pose, const RangeScan& scan, const Eigen::Vector2d& goal_m, double t_s) override;
  void reset_goal() override;
  std::string_view mode() const override;

  /// What the last step saw and chose (for drawing and debugging).
  const std::vector<ObstacleEnd>& ends() const { return ends_; }
  const Eigen::Vector2d& target_m() const { return target_m_; }
  double d_followed_m() const { return d_followed_m_; }

 private:
  enum class Mode { to_goal, to_end, follow };
  DriveCommand decide(const Pose2& pose, const Eigen::Vector2d& goal_m);
  void start_following(int side, const Eigen::Vector2d& goal_m);

  TangentBugConfig config_;
  GoToGoalConfig steering_;
  BoundaryFollower follower_;
  SpeedGuardConfig guard_;
  ScanPoints points_;
  std::vector<ObstacleEnd> ends_;
  Mode mode_ = Mode::to_goal;
  int side_ = 1;
  int committed_side_ = 0;  ///< 0: free to choose; else only ends with this obstacle side
  double best_heuristic_m_ = std::numeric_limits<double>::infinity();
  double d_followed_m_ = std::numeric_limits<double>::infinity();
  Eigen::Vector2d target_m_{0, 0};
};

}  // namespace protean::controllers
