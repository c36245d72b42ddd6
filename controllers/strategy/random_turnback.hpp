#pragma once
// Randomised perimeter patrol after Agmon, Kraus & Kaminka ("Multi-robot perimeter
// patrol in adversarial settings", ICRA 2008; JAIR 42, 2011): at each waypoint the robot
// goes on in its direction of travel, or turns back with probability p. It randomises
// the schedule as well as the path. Our bound (docs/controllers.md, "random_turnback"):
// counting waypoint arrivals, once any waypoint has gone T = 2N arrivals unvisited the
// robot may not turn back until it has been visited, so no waypoint goes more than
// 3N - 1 arrivals between visits (N waypoints in the loop).

#include <cstdint>
#include <random>
#include <vector>

#include "controllers/mission/route_policy.hpp"
#include "controllers/strategy/strategy.hpp"

namespace protean::controllers {

class TurnbackRoute final : public RoutePolicy {
 public:
  TurnbackRoute(double p, std::uint64_t seed);
  std::size_t next(std::size_t reached, std::size_t count) override;
  /// The longest run of arrivals between two visits of a waypoint the rule allows.
  static std::size_t visit_bound(std::size_t count) { return 3 * count - 1; }
  std::int64_t turnbacks() const { return turnbacks_; }

 private:
  double p_;
  std::mt19937_64 rng_;
  int direction_ = 1;                   ///< +1 along the contour's order, -1 against it
  std::vector<std::size_t> unvisited_;  ///< arrivals since each waypoint's last visit
  std::int64_t turnbacks_ = 0;
};

class RandomTurnback final : public Strategy {
 public:
  RandomTurnback(double p, std::uint64_t seed) : route_(p, seed) {}
  RoutePolicy* route() override { return &route_; }

 private:
  TurnbackRoute route_;
};

}  // namespace protean::controllers
