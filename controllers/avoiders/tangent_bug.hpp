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
// (an FTO that vanished), and motion to goal resumes.

#include <limits>
#include <vector>

#include "controllers/avoiders/boundary_follower.hpp"
#include "controllers/core/avoider.hpp"
#include "controllers/core/controller_config.hpp"

namespace protean::controllers {

class TangentBug final : public Avoider {
 public:
  TangentBug(const TangentBugConfig& config, const GoToGoalConfig& steering);
  DriveCommand step(const Pose2& pose, const RangeScan& scan, const Eigen::Vector2d& goal_m, double t_s) override;
  void reset_goal() override;
  std::string_view mode() const override;

 private:
  enum class Mode { to_goal, to_end, follow };
  void start_following(int side, const Eigen::Vector2d& goal_m);

  TangentBugConfig config_;
  GoToGoalConfig steering_;
  BoundaryFollower follower_;
  ScanPoints points_;
  std::vector<ObstacleEnd> ends_;
  Mode mode_ = Mode::to_goal;
  int side_ = 1;
  double best_heuristic_m_ = std::numeric_limits<double>::infinity();
  double d_followed_m_ = std::numeric_limits<double>::infinity();
};

}  // namespace protean::controllers
