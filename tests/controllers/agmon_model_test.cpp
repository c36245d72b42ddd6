#include "controllers/team/agmon_model.hpp"

#include <cmath>
#include <functional>
#include <stdexcept>

#include <catch2/catch.hpp>

using namespace protean::controllers::team;
using Catch::Matchers::WithinAbs;

namespace {

/// PPD by walking every sequence of decisions (go on, or turn) one by one: the model's
/// rules written out as a simulation, independent of the dynamic programme.
std::vector<double> enumerated(const AgmonPatrol& m, double p) {
  std::vector<double> ppd(static_cast<std::size_t>(m.d_segments), 0.0);
  std::vector<int> path;  // x at times 1..t
  const std::function<void(int, int, int, int, double)> walk = [&](int s, int x, int dir, int hold, double w) {
    if (s > m.t_steps) {
      for (int i = 1; i <= m.d_segments; ++i) {
        bool seen = false;
        for (const int xs : path) seen = seen || xs == i || m.d_segments + xs == i;
        if (seen) ppd[i - 1] += w;
      }
      return;
    }
    if (hold > 0) {  // turning: in place
      path.push_back(x);
      walk(s + 1, x, dir, hold - 1, w);
      path.pop_back();
      return;
    }
    path.push_back(x + dir);
    walk(s + 1, x + dir, dir, 0, w * p);
    path.pop_back();
    path.push_back(x);  // a turn: this step and tau - 1 more in place, then the other way
    walk(s + 1, x, -dir, m.tau_steps - 1, w * (1.0 - p));
    path.pop_back();
  };
  walk(1, 0, +1, 0, 1.0);
  return ppd;
}

void check_equal(const std::vector<double>& a, const std::vector<double>& b, double tolerance) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) CHECK_THAT(a[i], WithinAbs(b[i], tolerance));
}

}  // namespace

TEST_CASE("agmon: p = 1 detects exactly the segments A reaches within t", "[controllers][team]") {
  // A walks 1, 2, ..., t; B walks away from the gap.
  const auto ppd = penetration_detection({10, 4, 3}, 1.0);
  for (int i = 1; i <= 10; ++i) CHECK(ppd[i - 1] == (i <= 4 ? 1.0 : 0.0));
}

TEST_CASE("agmon: p = 0 keeps both robots in place, so only B's segment is watched", "[controllers][team]") {
  const auto ppd = penetration_detection({6, 5, 2}, 0.0);
  for (int i = 1; i <= 5; ++i) CHECK(ppd[i - 1] == 0.0);
  CHECK(ppd[5] == 1.0);
}

TEST_CASE("agmon: d = 2, t = 2 worked by hand", "[controllers][team]") {
  // Step 1: A to 1 (p), or a turn in place (1 - p: B stays on 2).
  // Step 2 after going on: A to 2 (p), or a turn (A stays on 1).
  // Step 2 after a turn, tau = 1: the turn is over, so going on takes A to -1, B to 1 (p).
  // PPD_1 = p + (1 - p) p [tau = 1], PPD_2 = (1 - p) + p^2.
  for (const double p : {0.0, 0.25, 0.5, 0.8, 1.0}) {
    check_equal(penetration_detection({2, 2, 1}, p), {p + (1 - p) * p, (1 - p) + p * p}, 1e-15);
    check_equal(penetration_detection({2, 2, 2}, p), {p, (1 - p) + p * p}, 1e-15);
  }
  // t >= d: going on for ever sees every segment.
  const auto best = optimal_p({2, 2, 1});
  CHECK_THAT(best.p, WithinAbs(1.0, 1e-6));
  CHECK_THAT(best.min_ppd, WithinAbs(1.0, 1e-12));
}

TEST_CASE("agmon: d = 3, t = 2, tau = 1 worked by hand has p* = 1/2", "[controllers][team]") {
  // PPD_1 = p (A goes on first); PPD_2 = p^2 (A twice) + (1 - p) p (a turn, then B to 2);
  // PPD_3 = 1 - p (a turn at step 1 keeps B on 3; after going on, a turn holds B on 4).
  // So PPD = [p, p, 1 - p], and min is largest at p = 1/2.
  for (const double p : {0.1, 0.5, 0.7}) check_equal(penetration_detection({3, 2, 1}, p), {p, p, 1 - p}, 1e-15);
  const auto best = optimal_p({3, 2, 1});
  CHECK_THAT(best.p, WithinAbs(0.5, 1e-5));
  CHECK_THAT(best.min_ppd, WithinAbs(0.5, 1e-5));
}

TEST_CASE("agmon: the programme equals walking every decision sequence", "[controllers][team]") {
  for (const AgmonPatrol m : {AgmonPatrol{5, 6, 1}, AgmonPatrol{8, 7, 2}, AgmonPatrol{4, 9, 3}, AgmonPatrol{12, 10, 4},
                              AgmonPatrol{1, 5, 1}}) {
    for (const double p : {0.0, 0.3, 0.62, 0.9, 1.0}) {
      INFO("d " << m.d_segments << " t " << m.t_steps << " tau " << m.tau_steps << " p " << p);
      check_equal(penetration_detection(m, p), enumerated(m, p), 1e-12);
    }
  }
}

TEST_CASE("agmon: symmetries the model's rules give", "[controllers][team]") {
  // A turn begun at step 1 or later holds the robots past t when tau >= t: any such tau
  // gives the same detection.
  for (const double p : {0.2, 0.7})
    check_equal(penetration_detection({9, 5, 5}, p), penetration_detection({9, 5, 40}, p), 0.0);
  // No robot gets farther than t from where it began, nor back past 0 before step 2:
  // segments more than t from A's start and t - 1 or more from B's are never watched.
  const auto ppd = penetration_detection({12, 3, 1}, 0.6);
  for (int i = 4; i <= 9; ++i) CHECK(ppd[i - 1] == 0.0);
  CHECK(ppd[9] > 0.0);  // i = 10: B reaches 10 as x = -2 (a turn, then two steps on)
  // Each PPD is a probability.
  for (const double v : penetration_detection({20, 15, 2}, 0.55)) CHECK((v >= 0.0 && v <= 1.0 + 1e-12));
}

TEST_CASE("agmon: the optimum beats every p of a fine grid", "[controllers][team]") {
  const AgmonPatrol m{10, 8, 2};
  const auto best = optimal_p(m);
  for (int g = 0; g <= 400; ++g) CHECK(min_penetration_detection(m, g / 400.0) <= best.min_ppd + 1e-12);
  CHECK_THAT(min_penetration_detection(m, best.p), WithinAbs(best.min_ppd, 1e-15));
}

TEST_CASE("agmon: sizes out of range are refused by name", "[controllers][team]") {
  CHECK_THROWS_WITH(penetration_detection({0, 3, 1}, 0.5), Catch::Contains("d (segments between robots)"));
  CHECK_THROWS_WITH(penetration_detection({3, 0, 1}, 0.5), Catch::Contains("t (the intruder's steps)"));
  CHECK_THROWS_WITH(penetration_detection({3, 3, 0}, 0.5), Catch::Contains("tau"));
  CHECK_THROWS_WITH(penetration_detection({3, 3, 1}, 1.5), Catch::Contains("p must be in [0, 1]"));
  CHECK_THROWS_AS(penetration_detection({3, 3, 1}, std::nan("")), std::invalid_argument);
}
