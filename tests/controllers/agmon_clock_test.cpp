#include "controllers/team/agmon_clock.hpp"

#include <cmath>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "controllers/team/grid_pace.hpp"

using namespace protean::controllers::team;
using Catch::Matchers::WithinAbs;

namespace {

/// Calls the clock at every tick of `rate_hz` up to `until_s`.
void tick_through(AgmonClock& clock, double rate_hz, double until_s) {
  for (int k = 0; static_cast<double>(k) / rate_hz <= until_s; ++k) clock.at(static_cast<double>(k) / rate_hz);
}

}  // namespace

TEST_CASE("agmon clock: p = 1 goes on at every step and never holds, the team moves a segment a step",
          "[controllers][team]") {
  AgmonClock clock({1.0, 2.0, 3, 7});
  for (int k = 0; k <= 200; ++k) {
    const double t = k * 0.1;  // 10 Hz ticks, steps of 2 s
    const auto orders = clock.at(t);
    CHECK_FALSE(orders.turn_back);
    CHECK_FALSE(orders.holding);
    // Displacement t / 2 segments, in +.
    CHECK_THAT(clock.displacement_steps(t), WithinAbs(t / 2.0, 1e-9));
  }
  REQUIRE(clock.decisions().size() == 11);  // t = 0, 2, ..., 20
  for (std::size_t k = 0; k < clock.decisions().size(); ++k) {
    CHECK_THAT(clock.decisions()[k].t_s, WithinAbs(2.0 * static_cast<double>(k), 1e-12));
    CHECK_FALSE(clock.decisions()[k].turn);
    CHECK(clock.decisions()[k].direction == 1);
  }
}

TEST_CASE("agmon clock: p = 0 turns at every decision, a decision every tau steps, held throughout, not moving",
          "[controllers][team]") {
  AgmonClock clock({0.0, 1.5, 2, 3});  // tau = 2 steps of 1.5 s: a decision every 3 s
  int turns = 0;
  for (int k = 0; k < 200; ++k) {
    const double t = k * 0.05;
    const auto orders = clock.at(t);
    turns += orders.turn_back ? 1 : 0;
    CHECK(orders.holding);
    CHECK(clock.displacement_steps(t) == 0.0);
    // A turn exactly when t is a multiple of 3 s.
    CHECK(orders.turn_back == (std::fmod(t + 1e-9, 3.0) < 0.05 - 1e-9));
  }
  CHECK(turns == 4);  // t = 0, 3, 6, 9 (the last tick is 9.95 s)
  // The direction flips at each: -1, +1, -1, +1.
  for (std::size_t k = 0; k < clock.decisions().size(); ++k)
    CHECK(clock.decisions()[k].direction == (k % 2 == 0 ? -1 : 1));
}

TEST_CASE(
    "agmon clock: decisions lie on the step grid, a turn's hold is tau steps, and the displacement sums the moves",
    "[controllers][team]") {
  const double step_s = 1.25;
  const int tau = 3;
  AgmonClock clock({0.7, step_s, tau, 11});
  tick_through(clock, 20.0, 4000.0);
  const auto& decisions = clock.decisions();
  REQUIRE(decisions.size() > 1000);
  int direction = 1;
  long moved = 0, turns = 0;
  for (std::size_t k = 0; k + 1 < decisions.size(); ++k) {
    const auto& d = decisions[k];
    // The next decision is one step on after "go on", tau steps after a turn.
    CHECK_THAT(decisions[k + 1].t_s - d.t_s, WithinAbs((d.turn ? tau : 1) * step_s, 1e-9));
    if (d.turn) {
      direction = -direction;
      ++turns;
    } else {
      moved += direction;
    }
    CHECK(d.direction == direction);
  }
  // At the last decision's time the team has made every earlier decision's move.
  CHECK_THAT(clock.displacement_steps(decisions.back().t_s), WithinAbs(static_cast<double>(moved), 1e-9));
  // The share of turns is 1 - p (a fixed stream: 0.3 within three standard errors).
  const double share = static_cast<double>(turns) / static_cast<double>(decisions.size() - 1);
  CHECK(std::abs(share - 0.3) < 3.0 * std::sqrt(0.3 * 0.7 / static_cast<double>(decisions.size() - 1)));
}

TEST_CASE("agmon clock: bad settings are refused", "[controllers][team]") {
  CHECK_THROWS_AS(AgmonClock({1.5, 1.0, 1, 0}), std::invalid_argument);
  CHECK_THROWS_AS(AgmonClock({-0.1, 1.0, 1, 0}), std::invalid_argument);
  CHECK_THROWS_AS(AgmonClock({0.5, 0.0, 1, 0}), std::invalid_argument);
  CHECK_THROWS_AS(AgmonClock({0.5, 1.0, 0, 0}), std::invalid_argument);
}

TEST_CASE("grid pace: on its place a robot keeps the grid's pace, behind it cruises, ahead it slows",
          "[controllers][team]") {
  const GridPaceSettings s{0.95, 0.1};
  // Step 10 s, cruise 0.25 m/s.
  CHECK_THAT(grid_pace_factor(0.0, 10.0, 0.25, s), WithinAbs(0.95, 1e-12));
  // 0.1 m behind: 0.95 x 0.25 + 2 x 0.1 / 10 = 0.2575 m/s, over cruise: 1.
  CHECK(grid_pace_factor(-0.1, 10.0, 0.25, s) == 1.0);
  // 0.05 m behind: 0.2375 + 0.01 = 0.2475 m/s, 0.99 of cruise.
  CHECK_THAT(grid_pace_factor(-0.05, 10.0, 0.25, s), WithinAbs(0.99, 1e-12));
  // 0.5 m ahead: 0.2375 - 0.1 = 0.1375 m/s, 0.55 of cruise.
  CHECK_THAT(grid_pace_factor(0.5, 10.0, 0.25, s), WithinAbs(0.55, 1e-12));
  // Far ahead: the floor.
  CHECK(grid_pace_factor(3.0, 10.0, 0.25, s) == 0.1);
}
