#include "sim/run/agmon_plan.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "controllers/core/angles.hpp"
#include "controllers/geometry/closed_loop.hpp"
#include "sim/text/number_format.hpp"
#include "sim/text/scenario_error.hpp"

namespace protean::sim {

AgmonPlan agmon_plan(const Scenario& scenario) {
  const auto refuse = [](const std::string& key, const std::string& expected, const std::string& found) {
    throw ScenarioError({"scenario", 0, 0}, "team." + key, expected, found);
  };
  const controllers::TeamConfig& team = scenario.team;
  AgmonPlan plan;
  const controllers::geometry::ClosedLoop loop(scenario.mission.waypoints_m);
  const double n = static_cast<double>(team.size);
  plan.segment_m = loop.length_m() / (n * static_cast<double>(team.agmon_segments));
  const double step_s = plan.segment_m / (team.agmon_pace * scenario.controller.cruise_speed_mps);
  plan.model.d_segments = static_cast<int>(team.agmon_segments);
  plan.model.tau_steps = static_cast<int>(team.agmon_turn_steps);
  plan.model.t_steps = static_cast<int>(std::max(1.0, std::round(team.agmon_intruder_s / step_s)));
  // The hold must cover a half turn on the spot at the yaw-rate limit (the acceleration
  // to it and back is left to the margin).
  const double half_turn_s = std::numbers::pi / controllers::deg_to_rad(scenario.controller.max_yaw_rate_degps);
  const double hold_s = static_cast<double>(team.agmon_turn_steps) * step_s;
  if (hold_s < half_turn_s) {
    refuse("agmon_turn_steps",
           "a hold of at least a half turn on the spot (" + format_number(std::round(half_turn_s * 100) / 100) +
               " s at controller.max_yaw_rate_degps; a step is " + format_number(std::round(step_s * 100) / 100) +
               " s)",
           std::to_string(team.agmon_turn_steps) + " (" + format_number(std::round(hold_s * 100) / 100) + " s)");
  }
  try {
    controllers::team::validate(plan.model);
  } catch (const std::invalid_argument& e) {
    refuse(
        "agmon_intruder_s",
        "an intruder of 1 to 500 steps of " + format_number(std::round(step_s * 100) / 100) + " s (" + e.what() + ")",
        format_number(team.agmon_intruder_s));
  }
  plan.p_optimal = !team.agmon_p.has_value();
  if (team.agmon_p) {
    plan.clock.p = *team.agmon_p;
  } else {
    // Where every p leaves some segment undetected (t too short for d, min PPD 0 for
    // all p), the model is indifferent and its grid's first best is p = 0: a team that
    // never moves. Then the team goes on always (p = 1): the cyclic patrol.
    const auto optimum = controllers::team::optimal_p(plan.model);
    plan.p_degenerate = !(optimum.min_ppd > 0.0);
    plan.clock.p = plan.p_degenerate ? 1.0 : optimum.p;
  }
  plan.clock.step_s = step_s;
  plan.clock.turn_steps = plan.model.tau_steps;
  plan.clock.seed = scenario.seed;
  plan.model_min_ppd = controllers::team::min_penetration_detection(plan.model, plan.clock.p);
  return plan;
}

}  // namespace protean::sim
