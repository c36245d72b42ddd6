#pragma once
// Keeping an `agmon` team on the model's grid (docs/controllers.md, "Teams"): every
// robot knows the team's decisions and so the place the model has it at
// (AgmonClock::displacement_steps), and paces itself to it. The grid moves at a share of
// the cruise speed (team.agmon_pace), so that a robot that lost time at a corner or a
// dodge can make it up; without it the gaps between robots wander by segments in a long
// run. What each robot knows: the team's decisions and its own position, no one else's.
//
// With e the robot's lead on its place along the direction of travel (m, negative when
// behind), v_c the cruise speed, pace the grid's share of it and T the step (s), the
// speed factor is clamp((pace v_c - 2 e / T) / v_c, min_factor, 1): the grid's pace on
// its place, cruise when behind, slower when ahead (a lead is taken back in about half a
// step).

namespace protean::controllers::team {

struct GridPaceSettings {
  double pace = 0.95;       ///< the grid's speed, a share of the cruise speed
  double min_factor = 0.1;  ///< the slowest a robot is asked to go, of its cruise
};

/// The speed factor of a robot `lead_m` ahead of its place (behind: negative), for a
/// step of `step_s`, cruising at `cruise_mps`.
double grid_pace_factor(double lead_m, double step_s, double cruise_mps, const GridPaceSettings& settings);

}  // namespace protean::controllers::team
