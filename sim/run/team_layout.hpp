#pragma once
// Where a team's robots start, and what each of them is told: the team short form
// (`team: {size: N}`) made into N single-robot scenarios (docs/controllers.md, "Teams").
// * Robot 0 is the scenario as written.
// * Robot k stands k L / N along the mission's closed loop (length L, in waypoint order)
//   from robot 0's nearest point on it, facing along the loop. Where its footprint would
//   overlap an obstacle, another robot or the workspace's border, it is moved on along
//   the loop, 5 cm at a time, up to half the spacing; if no place there is clear, the
//   scenario is refused.
// * Its waypoints are the loop's, begun at the next one ahead of it; its seed is the
//   scenario's + k (sensor noise, the observers, a keyed FTO stream); a cat-map FTO seed is
//   moved by k (0.6180339887, 0.4142135624) modulo 1 (the golden ratio's and the square
//   root of 2's fractional parts).
// * partition (Chevaleyre 2004's partition-based strategy, read on a loop): robot k, robot
//   0 too, patrols its own stretch from k L / N + g / 2 to (k + 1) L / N - g / 2 along the
//   loop from robot 0's nearest point, there and back. It starts at the stretch's start,
//   facing along the loop (moved on as above where that is not clear); its waypoints are
//   the loop's points inside the stretch, its end, those points again in reverse and its
//   start, so a lap is one round trip. The gap g between neighbouring stretches is the
//   body's length plus 0.3 m: two robots at a shared boundary keep 0.3 m between their
//   bodies, beyond the following guard's stop gap. A section at a boundary is in sight of
//   a robot turning at its end while g / 2 plus the waypoint reach tolerance is under the
//   sensor's range (0.15 + 0.15 + 0.15 = 0.45 m against 0.5 m for patrol_bot).
// * No robot keeps an FTO-free twin, robot 0 included, in a team of one too (the twin of a
//   team run is a team run: the same scenario with fto.enabled false).

#include <vector>

#include "controllers/core/body_footprint.hpp"
#include "sim/scenario/scenario.hpp"

namespace protean::sim {

/// The team's robots as scenarios, robot 0 first; throws ScenarioError (key team.size)
/// when the mission is no closed loop or a robot has no clear place.
std::vector<Scenario> team_robot_scenarios(const Scenario& scenario, const controllers::BodyFootprint& footprint);

}  // namespace protean::sim
