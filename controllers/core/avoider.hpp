#pragma once
// An obstacle avoider: from the sensed scan, the pose and the goal, a drive command.
// It never learns whether an obstacle is real or fictive: it sees rays.

#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "controllers/core/types.hpp"

namespace protean::controllers {

/// An avoider's finding that the goal cannot be reached: following the boundary of the
/// obstacle in the way it went all the way round, from `since_s` to `at_s`, without
/// finding a way nearer the goal. (Whoever knows which obstacles were fictive during
/// that time decides whether the finding stands: the run does.)
struct UnreachableGoal {
  double since_s = 0.0;  ///< following began (s)
  double at_s = 0.0;     ///< the loop closed (s)
  double loop_m = 0.0;   ///< path length of the loop (m)
};

class Avoider {
 public:
  virtual ~Avoider() = default;
  /// One control tick at time `t_s`.
  virtual DriveCommand step(const Pose2& pose, const RangeScan& scan, const Eigen::Vector2d& goal_m, double t_s) = 0;
  /// The goal changed (next waypoint): forget per-goal state.
  virtual void reset_goal() {}
  /// Short name of the current behaviour for logs ("to_goal", "follow", ...).
  virtual std::string_view mode() const = 0;
  /// Whether it is going round an obstacle now rather than heading for its goal. The FTO
  /// injector holds new FTOs back meanwhile (the mission comes first); an avoider that
  /// cannot tell says no, and only the stall rule holds FTOs back for it.
  virtual bool avoiding() const { return false; }
  /// The latest finding that the current goal is unreachable, if the avoider can tell
  /// (complete avoiders such as TangentBug do; the default cannot).
  virtual std::optional<UnreachableGoal> unreachable() const { return std::nullopt; }
  /// Why the avoider could not decide, once it could not (e.g. a Python avoider that
  /// raised: the message carries its traceback); the run then ends as avoider_error.
  virtual std::optional<std::string> failure() const { return std::nullopt; }
};

}  // namespace protean::controllers
