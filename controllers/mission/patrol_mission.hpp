#pragma once
// The patrol: which waypoint is the goal, when it counts as reached, laps, and whether
// the robot is still making progress.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "controllers/geometry/grid_cells.hpp"
#include "controllers/mission/mission_config.hpp"
#include "controllers/mission/route_policy.hpp"

namespace protean::controllers {

struct LapRecord {
  std::int64_t index = 0;  ///< 1-based
  double start_s = 0.0;
  double end_s = 0.0;
};

class PatrolMission {
 public:
  /// A robot starting on the first waypoint (within the tolerance) starts lap 1 at once.
  PatrolMission(MissionConfig config, const Eigen::Vector2d& start_m);

  /// Lets `route` choose the waypoint after each one reached on a looped route (nullptr:
  /// the contour's order). A lap then closes on reaching the first waypoint with every
  /// other visited since the lap began, as on the contour.
  void set_route(RoutePolicy* route) { route_ = route; }

  /// Advances the mission with the robot at `position_m` at `t_s`. Returns true when the
  /// goal changed (a waypoint was reached).
  bool update(const Eigen::Vector2d& position_m, double t_s);

  /// Turns the patrol of a loop round where the robot stands (at `position_m`, `t_s`): its
  /// goal becomes the waypoint behind it and the waypoints follow in the reverse order
  /// from then on (a team's coordinated turn-back). Laps close as before, on reaching the
  /// first waypoint with every other visited since the lap began. The stall clocks run on
  /// (a turn-back is no progress). Nothing happens on an open route, on a finished
  /// mission, or with a route policy (which orders the waypoints itself); returns whether
  /// the goal changed.
  bool turn_back(const Eigen::Vector2d& position_m, double t_s);
  /// Moves the stall clocks on by `duration_s`: time the robot was held by its team (a
  /// turn's hold), which counts neither as progress nor as stalling.
  void excuse_stall(double duration_s);
  /// +1 while the waypoints follow in their order, -1 after an odd number of turn-backs.
  int direction() const { return direction_; }

  const Eigen::Vector2d& goal_m() const { return config_.waypoints_m[target_]; }
  std::size_t goal_index() const { return target_; }
  bool finished() const { return finished_; }
  std::int64_t laps_completed() const { return static_cast<std::int64_t>(laps_.size()); }
  const std::vector<LapRecord>& laps() const { return laps_; }
  /// Distance to each waypoint at the moment it counted as reached (m).
  const std::vector<double>& reach_errors_m() const { return reach_errors_m_; }
  /// Simulated time since the distance to the goal last improved by progress_step_m.
  double time_without_progress_s(double t_s) const { return t_s - last_progress_s_; }
  /// Simulated time since the robot last came nearer its goal (as above), entered ground
  /// it had not covered on its way to this goal (a square of ground_cell_m), or crossed
  /// covered ground in a quarter of the compass it had not crossed it in: the stuck test.
  /// A way round an obstacle leads away from the goal over new ground, and a way round
  /// turned back (at a border, an unwind) retraces it the other way; a robot that circles,
  /// rocks or shuttles covers the same ground the same ways again.
  double time_stalled_s(double t_s) const { return t_s - last_headway_s_; }

  static constexpr double progress_step_m = 0.05;
  static constexpr double ground_cell_m = 0.5;
  /// The direction of motion is read over this much of it (m).
  static constexpr double heading_step_m = 0.05;

 private:
  void start_goal(double t_s, const Eigen::Vector2d& position_m);
  /// The waypoint after `waypoint` in the direction of travel.
  std::size_t step_from(std::size_t waypoint) const;

  MissionConfig config_;
  RoutePolicy* route_ = nullptr;
  std::size_t target_ = 0;
  int direction_ = 1;
  std::vector<bool> visited_in_lap_;  ///< waypoints reached since the lap began
  std::optional<double> lap_start_s_;
  std::vector<LapRecord> laps_;
  std::vector<double> reach_errors_m_;
  bool finished_ = false;
  double best_distance_m_ = 0.0;
  double last_progress_s_ = 0.0;
  double last_headway_s_ = 0.0;
  geometry::GridCells ground_covered_{ground_cell_m};  ///< cells entered on the way to this goal
  /// ...and those crossed moving within each quarter of the compass (east, north, west,
  /// south, each +-45 deg)
  std::array<geometry::GridCells, 4> ground_crossed_{
      geometry::GridCells{ground_cell_m}, geometry::GridCells{ground_cell_m}, geometry::GridCells{ground_cell_m},
      geometry::GridCells{ground_cell_m}};
  Eigen::Vector2d heading_from_m_{0.0, 0.0};  ///< where the current direction of motion is read from
};

}  // namespace protean::controllers
