#pragma once
// A team's figures for team.json's "metrics" (docs/controllers.md, "Teams"): what its
// patrol leaves an intruder, from the robots' centres as the team run sampled them, over
// the span every robot was on duty, with protean perimeter's definitions
// (sim/metrics/perimeter_watch.hpp: sections of 0.5 m, watched within the sensor's range)
// for each of team.intruder_s; the robots' laps; and an agmon team's detection in the
// model's terms beside the model's (sim/metrics/agmon_watch.hpp).

#include <optional>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>

#include "controllers/mission/patrol_mission.hpp"
#include "controllers/team/agmon_clock.hpp"
#include "sim/metrics/perimeter_watch.hpp"
#include "sim/run/agmon_plan.hpp"
#include "sim/scenario/scenario.hpp"

namespace protean::sim {

/// The section length the team's penetration figures use (m).
inline constexpr double kTeamSectionM = 0.5;

/// The metrics block: laps (count, mean lap), idleness (mean, worst), and per intruder
/// time T the random-start and full-knowledge PPD with the weakest section's place; under
/// agmon, "agmon": the measured PPD_i and weakest against the model's; last, the robots'
/// mean lap length from `robots`, their scenarios (a partition robot's lap is the round
/// trip of its stretch, the others' the loop): what the team study's cost is per metre of.
nlohmann::ordered_json team_metrics(const Scenario& scenario, std::span<const Scenario> robots,
                                    std::span<const metrics::RobotTrack> tracks,
                                    std::span<const std::vector<controllers::LapRecord>> laps,
                                    const std::optional<AgmonPlan>& agmon,
                                    std::span<const controllers::team::AgmonDecision> decisions);

}  // namespace protean::sim
