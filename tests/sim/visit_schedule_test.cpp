#include "sim/metrics/visit_schedule.hpp"

#include <cmath>

#include <catch2/catch.hpp>

using namespace protean::sim::metrics;
using Catch::Matchers::WithinAbs;

TEST_CASE("a fixed cyclic patrol has zero visit-order entropy, and its idleness is the lap", "[metrics][schedule]") {
  VisitSchedule schedule;
  // Laps of 40 s over four waypoints, the third lap 8 s slower on its last leg.
  const double times[] = {10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 128};
  for (int k = 0; k < 12; ++k) schedule.visit(static_cast<std::size_t>((k + 1) % 4), times[k]);
  REQUIRE(schedule.order_entropy_bits());
  CHECK(*schedule.order_entropy_bits() == 0.0);
  const auto idle = schedule.idleness();
  REQUIRE(idle.size() == 4);
  CHECK(idle[0].waypoint == 0);
  CHECK(idle[0].intervals == 2);
  CHECK_THAT(idle[0].mean_s, WithinAbs((128.0 - 40.0) / 2.0, 1e-12));  // visits at 40, 80, 128
  CHECK_THAT(idle[0].worst_s, WithinAbs(48.0, 1e-12));
  CHECK_THAT(idle[1].mean_s, WithinAbs(40.0, 1e-12));
}

TEST_CASE("a patrol that turns back has the entropy worked by hand", "[metrics][schedule]") {
  // 0 1 2 1 0 1 2: transitions 0->1 twice, 1->2 twice, 2->1 once, 1->0 once. Only from 1
  // is the next uncertain (2 with 2/3, 0 with 1/3), and 3 of the 6 transitions leave 1:
  // H = (3/6) (-(2/3) log2(2/3) - (1/3) log2(1/3)) = 0.45915 bits.
  VisitSchedule schedule;
  const std::size_t order[] = {0, 1, 2, 1, 0, 1, 2};
  for (int k = 0; k < 7; ++k) schedule.visit(order[k], 10.0 * k);
  const double h = 0.5 * (-(2.0 / 3.0) * std::log2(2.0 / 3.0) - (1.0 / 3.0) * std::log2(1.0 / 3.0));
  CHECK_THAT(*schedule.order_entropy_bits(), WithinAbs(h, 1e-12));
  CHECK_THAT(h, WithinAbs(0.45915, 1e-5));
  // Waypoint 1 at 10, 30, 50 s: idleness 20 s; waypoint 2 at 20 and 60 s: 40 s.
  const auto idle = schedule.idleness();
  REQUIRE(idle.size() == 3);
  CHECK_THAT(idle[1].mean_s, WithinAbs(20.0, 1e-12));
  CHECK_THAT(idle[2].worst_s, WithinAbs(40.0, 1e-12));
  VisitSchedule none;
  CHECK_FALSE(none.order_entropy_bits());
  CHECK(none.idleness().empty());
}
