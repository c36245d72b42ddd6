#pragma once
// The single-robot adversaries applied to every robot of a team, for team.json's
// "adversaries" block (docs/metrics.md, "A team's adversaries"). Each robot's run already
// faces them all (its summary.json's metrics: the CV/CTR and tracking-filter snipers, the
// learning ambusher, the method-aware adversary); the team's figure is its weakest robot's,
// the one the adversary does best against: the highest firing fraction, ambush hit and
// recall, the lowest error in foretelling the next FTO. A figure that no robot has (an
// FTO-free team has no method-aware figures) is left out.

#include <span>

#include <nlohmann/json.hpp>

#include "sim/metrics/team_ambusher.hpp"

namespace protean::sim {

/// One entry per adversary figure: {"figure", "value", "robot"} (the robot's index).
nlohmann::ordered_json team_adversaries(std::span<const nlohmann::ordered_json> robot_metrics);

/// team.json's "ambush_pooled": the ambusher who watches every robot (team_ambusher.hpp).
nlohmann::ordered_json team_ambush_json(const metrics::TeamAmbushReport& report);

}  // namespace protean::sim
