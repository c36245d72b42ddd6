#pragma once
// An obstacle avoider: from the sensed scan, the pose and the goal, a drive command.
// It never learns whether an obstacle is real or fictive: it sees rays.

#include <Eigen/Core>
#include <string_view>

#include "controllers/core/types.hpp"

namespace protean::controllers {

class Avoider {
 public:
  virtual ~Avoider() = default;
  /// One control tick at time `t_s`.
  virtual DriveCommand step(const Pose2& pose, const RangeScan& scan, const Eigen::Vector2d& goal_m,
                            double t_s) = 0;
  /// The goal changed (next waypoint): forget per-goal state.
  virtual void reset_goal() {}
  /// Short name of the current behaviour for logs ("to_goal", "follow", ...).
  virtual std::string_view mode() const = 0;
};

}  // namespace protean::controllers
