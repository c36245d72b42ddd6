#pragma once
// A way of making the patrol unpredictable: a replaceable part of the controller chain
// that perturbs the patrol while the mission and the avoider stay the same. It may change
// the scan the avoider sees (FTOs), where the avoider steers (extra waypoints, heading
// offsets), the command it gives (speed), or the order of the waypoints (turning back).
// Strategies are registered by name like avoiders (PluginRegistry::add_strategy).

#include <cstddef>

#include <Eigen/Core>

#include "controllers/core/sensor_filter.hpp"
#include "controllers/core/types.hpp"

namespace protean::controllers {

class FtoFilter;
class RoutePolicy;

class Strategy {
 public:
  virtual ~Strategy() = default;
  /// The patrol's goal changed to waypoint `goal` at `goal_m`, the robot at `position_m`
  /// (also called once at the start).
  virtual void on_goal(std::size_t goal, const Eigen::Vector2d& goal_m, const Eigen::Vector2d& position_m, double t_s) {
    (void)goal, (void)goal_m, (void)position_m, (void)t_s;
  }
  /// Changes the scan after the filter chain, before the avoider sees it.
  virtual void filter(const FilterContext& context, RangeScan& scan) { (void)context, (void)scan; }
  /// Where the avoider steers at this tick (the patrol's goal unless the strategy says).
  virtual Eigen::Vector2d steer_goal(const FilterContext& context) { return context.goal_m; }
  /// The avoider's command, changed (speed).
  virtual DriveCommand shape(const FilterContext& context, const DriveCommand& command) {
    (void)context;
    return command;
  }
  /// The strategy's choice of the next waypoint, if it makes one (nullptr: the contour's).
  virtual RoutePolicy* route() { return nullptr; }
  /// The strategy's FTOs, if it injects any (the run records them in ftos.csv).
  virtual FtoFilter* ftos() { return nullptr; }
};

}  // namespace protean::controllers
