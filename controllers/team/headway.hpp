#pragma once
// Headway control for a team on one loop (the `spacing` team strategy; docs/controllers.md,
// "Teams"): each robot slows when it has closed on the robot ahead more than the robot
// behind has closed on it, so that FTOs and obstacles that delay one robot do not bunch
// the team. What each robot knows: every robot's position along the loop, broadcast once
// a control tick (no delay, no loss).
//
// With s_i the robots' arc positions on the loop (length L, N robots, travelling towards
// increasing s), g_ahead the arc from robot i forward to the nearest robot ahead and
// g_behind the arc back to the nearest behind, robot i's speed factor is
//     f_i = clamp(pace - gain * (g_behind - g_ahead) / (L / N), min_factor, 1).
// A robot never drives faster than its cruise speed (f <= 1). With pace = 1 (the default)
// the rule only slows: a robot whose gaps are even cruises, and one delayed by a dodge is
// waited for, never caught up. With pace < 1 the team cruises at pace times the cruise
// speed, and the slack is what a delayed robot makes its time up with: its gap ahead
// grows, and it speeds up to the cruise speed at most.

#include <span>
#include <vector>

namespace protean::controllers::team {

struct HeadwaySettings {
  double gain = 0.5;        ///< slowing per gap imbalance of one spacing L / N
  double min_factor = 0.2;  ///< the slowest a robot is asked to go, of its cruise speed
  double pace = 1.0;        ///< the factor of a robot whose gaps are even, of its cruise speed
};

/// The speed factor of each robot, in the order of `s_m` (arc positions in [0, L)).
std::vector<double> headway_factors(std::span<const double> s_m, double loop_m, const HeadwaySettings& settings);

}  // namespace protean::controllers::team
