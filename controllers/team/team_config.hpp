#pragma once
// A team of robots on one patrol: how many, and how they share the perimeter
// (docs/controllers.md, "Teams"). One robot, the default, is the single-robot run. The
// short form makes N identical robots; the long form (robots) says what differs for
// robot k.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace protean::controllers {

/// The team strategies TeamConfig::strategy may name (the scenario schema and protean team
/// both check against this list).
inline constexpr std::array<std::string_view, 4> kTeamStrategies{"cyclic", "spacing", "agmon", "partition"};

/// Robot k of a team as the long form gives it (team.robots[k]): what differs from the
/// short form's robot k. An empty field keeps the short form's.
struct TeamRobotConfig {
  std::string urdf_file;                          ///< its robot description (empty: the scenario's)
  std::vector<Eigen::Vector2d> start_position_m;  ///< none, or where it starts (then not spaced along the loop)
  std::optional<double> start_yaw_deg;            ///< where it faces at the start (none: toward its first waypoint)
  std::vector<Eigen::Vector2d> waypoints_m;       ///< none, or its patrol, in its own order
  std::string avoider;                            ///< its avoider (empty: the scenario's)
  std::string fto = "same";                       ///< same, on or off: its FTOs
  std::vector<Eigen::Vector2d> fto_seed_xy;       ///< none, or its cat-map seed
};

struct TeamConfig {
  /// Robots in the team, spaced evenly along the mission's loop from robot.start.
  std::int64_t size = 1;
  /// cyclic: every robot patrols the whole loop in one direction, with no coordination
  /// beyond the start (Chevaleyre 2004); spacing: cyclic with headway control
  /// (controllers/team/headway.hpp); agmon: Agmon's coordinated turn-back
  /// (controllers/team/agmon_clock.hpp); partition: each robot patrols its own stretch of
  /// the loop there and back (Chevaleyre 2004; sim/run/team_layout.hpp).
  std::string strategy = "cyclic";
  double spacing_gain = 0.5;        ///< spacing: slowing per gap imbalance of one spacing
  double spacing_min_factor = 0.2;  ///< spacing: the slowest a robot is asked to go, of its cruise
  /// spacing: the team's pace, a share of the cruise speed; below 1 a delayed robot can
  /// make time up (controllers/team/headway.hpp).
  double spacing_pace = 1.0;
  /// agmon: the model's d, segments between neighbouring robots; a segment is then
  /// L / (size d) of the loop, and the model's step the time it takes at agmon_pace times
  /// the cruise speed.
  std::int64_t agmon_segments = 8;
  double agmon_pace = 0.95;           ///< agmon: the grid's speed, a share of the cruise speed (grid_pace.hpp)
  std::int64_t agmon_turn_steps = 1;  ///< agmon: tau, a turn's hold in steps
  /// agmon: the probability of going on at a decision; none: the abstract model's optimum
  /// for d, tau and t = agmon_intruder_s in steps (rounded, at least 1).
  std::optional<double> agmon_p;
  double agmon_intruder_s = 60.0;  ///< agmon: the intruder's time T the optimum is for (s)
  /// The intruders' times T of the penetration figures team.json reports (s).
  std::vector<double> intruder_s{30.0, 60.0, 120.0};
  /// The long form: robot k's differences for k < robots.size() (at most size).
  std::vector<TeamRobotConfig> robots;
};

}  // namespace protean::controllers
