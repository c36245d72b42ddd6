#include "controllers/team/headway.hpp"

#include <vector>

#include <catch2/catch.hpp>

using namespace protean::controllers::team;
using Catch::Matchers::WithinAbs;

TEST_CASE("headway: evenly spaced robots all cruise, one that closed on the robot ahead slows", "[controllers][team]") {
  const HeadwaySettings s{0.5, 0.2};
  // Four robots on a 40 m loop, 10 m apart: every gap ahead equals the gap behind.
  for (const double f : headway_factors(std::vector<double>{0, 10, 20, 30}, 40.0, s)) CHECK(f == 1.0);
  // Robot 1 at 16 m: 4 m behind robot 2, 16 m ahead of robot 0. Its imbalance is 16 - 4 =
  // 12 m, 1.2 spacings: f = 1 - 0.5 x 1.2 = 0.4. Robot 2 (ahead 10, behind 4) and robot 0
  // (ahead 16, behind 10) cruise; robot 3 (ahead 10, behind 10) too.
  const auto f = headway_factors(std::vector<double>{0, 16, 20, 30}, 40.0, s);
  CHECK(f[0] == 1.0);
  CHECK_THAT(f[1], WithinAbs(0.4, 1e-12));
  CHECK(f[2] == 1.0);
  CHECK(f[3] == 1.0);
  // Across the loop's end: robots at 39, 1 and 20 m (spacing 13.33 m). The one at 39 m is
  // 2 m behind the one at 1 m and 19 m ahead of the one at 20 m: imbalance 17 m, 1.275
  // spacings, f = 1 - 0.6375. The others have the longer gap ahead: they cruise.
  const auto w = headway_factors(std::vector<double>{39, 1, 20}, 40.0, s);
  CHECK_THAT(w[0], WithinAbs(1.0 - 0.5 * 17.0 / (40.0 / 3.0), 1e-12));
  CHECK(w[1] == 1.0);
  CHECK(w[2] == 1.0);
  // Never below min_factor, and one robot alone cruises.
  CHECK(headway_factors(std::vector<double>{0, 0.1}, 40.0, s)[0] == 0.2);
  CHECK(headway_factors(std::vector<double>{7}, 40.0, s)[0] == 1.0);
}

TEST_CASE("headway with slack: even robots go at the pace, a delayed one speeds up to cruise at most",
          "[controllers][team]") {
  const HeadwaySettings s{0.5, 0.2, 0.75};
  for (const double f : headway_factors(std::vector<double>{0, 10, 20, 30}, 40.0, s)) CHECK(f == 0.75);
  // Worked by hand, spacing 10 m: robot 1 at 11 m is 9 m behind robot 2 and 11 m ahead of
  // robot 0, imbalance 11 - 9 = 2 m: f = 0.75 - 0.5 x 0.2 = 0.65. Robot 0 (ahead 11, behind
  // 10) and robot 2 (ahead 10, behind 9) are behind their places: 0.75 + 0.5 x 0.1 = 0.80.
  // Robot 3 (10 and 10) goes at the pace.
  const auto f = headway_factors(std::vector<double>{0, 11, 20, 30}, 40.0, s);
  CHECK_THAT(f[0], WithinAbs(0.80, 1e-12));
  CHECK_THAT(f[1], WithinAbs(0.65, 1e-12));
  CHECK_THAT(f[2], WithinAbs(0.80, 1e-12));
  CHECK_THAT(f[3], WithinAbs(0.75, 1e-12));
  // A robot far behind its place (16 m to the robot ahead, 10 m behind): 0.75 + 0.3, held
  // at the cruise speed.
  CHECK(headway_factors(std::vector<double>{0, 16, 20, 30}, 40.0, s)[0] == 1.0);
}
