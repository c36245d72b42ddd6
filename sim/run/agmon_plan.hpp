#pragma once
// The `agmon` team strategy's sizes, from the scenario (docs/controllers.md, "Teams"):
// the physical team mapped onto Agmon's abstract model (controllers/team/agmon_model.hpp).
// * d = team.agmon_segments, the segments between neighbouring robots;
// * a segment is L / (N d) of the mission's loop (length L, N robots);
// * the model's step is the time one segment takes at team.agmon_pace times
//   controller.cruise_speed_mps (the grid each robot paces itself to, grid_pace.hpp);
// * tau = team.agmon_turn_steps steps: a turn-back's hold, which must be long enough for
//   a half turn on the spot at controller.max_yaw_rate_degps;
// * t = team.agmon_intruder_s in steps (rounded to the nearest, at least 1): the intruder
//   the optimum p* is computed for, when team.agmon_p is null. Where min PPD is 0 for
//   every p (t too short for d) the optimum is degenerate and p is taken as 1.

#include "controllers/team/agmon_clock.hpp"
#include "controllers/team/agmon_model.hpp"
#include "sim/scenario/scenario.hpp"

namespace protean::sim {

struct AgmonPlan {
  controllers::team::AgmonPatrol model;  ///< d, t and tau
  controllers::team::AgmonSettings clock;
  double segment_m = 0.0;
  bool p_optimal = false;  ///< p is the model's optimum (team.agmon_p null)
  /// The optimum is degenerate: min PPD is 0 for every p, and p is taken as 1.
  bool p_degenerate = false;
  double model_min_ppd = 0.0;  ///< min_i PPD_i of the model at p
};

/// The plan of a team scenario with strategy agmon; throws ScenarioError (keys under
/// team) for sizes the model does not take or a hold too short for the half turn.
AgmonPlan agmon_plan(const Scenario& scenario);

}  // namespace protean::sim
