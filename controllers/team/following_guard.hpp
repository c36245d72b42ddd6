#pragma once
// A team robot keeps its distance to the robot ahead of it in its lane, as a driver does:
// every team strategy has it, so that a robot delayed by an FTO or an obstacle is
// followed, not overtaken round its body (TangentBug would take a robot in its way for
// an obstacle to go round, and a moving one can lead it all the way round the loop).
// What it knows: the other robots' poses, broadcast once a control tick.
//
// Another robot is ahead in the lane when its centre lies ahead of this robot's (x > 0 in
// this robot's frame) and within the two bodies' widths across (|y| < 2 half_width +
// lane_margin_m). With d the gap between the bodies along x (x - front_m - back_m), the
// speed factor is clamp((d - stop_at_m) / (slow_from_m - stop_at_m), 0, 1) for the
// nearest such robot, 1 without one.
//
// Two robots can each be ahead in the other's lane (one swung across the other's path by
// a dodge, at a corner): each would wait for the other for ever. Of two such robots the
// one ahead along the loop, in the team's direction of travel, goes on as if the other
// were not there; the one behind waits for it (following_factors).

#include <span>
#include <vector>

#include "controllers/core/body_footprint.hpp"
#include "controllers/core/types.hpp"

namespace protean::controllers::team {

struct FollowingSettings {
  double slow_from_m = 1.0;    ///< gap between the bodies below which the robot slows (m)
  double stop_at_m = 0.2;      ///< gap at which it stops (m)
  double lane_margin_m = 0.1;  ///< added across to the two bodies' widths (m)
};

/// The speed factor of the robot at `self` (of body `body`, as are the others) for the
/// robots at `others`.
double following_factor(const Pose2& self, const BodyFootprint& body, std::span<const Pose2> others,
                        const FollowingSettings& settings);

/// Whether `other` is ahead of `self` in its lane.
bool ahead_in_lane(const Pose2& self, const BodyFootprint& body, const Pose2& other, const FollowingSettings& settings);

/// Every robot's speed factor for the others: following_factor, where of two robots each
/// ahead in the other's lane the one ahead along the loop disregards the other. `places_m`
/// are the robots' places along a loop of `loop_length_m`, `direction` the team's
/// direction of travel along it (+1 or -1).
std::vector<double> following_factors(std::span<const Pose2> poses, std::span<const double> places_m,
                                      double loop_length_m, int direction, const BodyFootprint& body,
                                      const FollowingSettings& settings);

}  // namespace protean::controllers::team
