#include "sim/metrics/method_aware.hpp"

#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "controllers/fto/fto_source.hpp"
#include "sim/metrics/dodge_detector.hpp"

using namespace protean;
using namespace protean::sim::metrics;
using Catch::Matchers::WithinAbs;

TEST_CASE("inverting eq. 5 and stepping the cat map once, worked by hand", "[metrics][adversary][aware]") {
  // Seed (0.18, 0.35): the first FTO comes from the step (0.53, 0.88): t_s = 2 + 18 * 0.53 =
  // 11.54 s, t_a = 0.3 + 2.2 * 0.88 = 2.236 s (case 1). An adversary who saw those times
  // inverts them to (0.53, 0.88) and steps: (1.41, 2.29) mod 1 = (0.41, 0.29), so the next
  // t_s is 2 + 18 * 0.41 = 9.38 s.
  controllers::CatMapSource source({0.18, 0.35}, {2.0, 20.0}, {0.3, 2.5});
  const auto first = source.next();
  CHECK_THAT(first.t_s, WithinAbs(11.54, 1e-12));
  CHECK_THAT(first.t_a, WithinAbs(2.236, 1e-12));
  const Eigen::Vector2d seen((first.t_s - 2.0) / 18.0, (first.t_a - 0.3) / 2.2);
  const Eigen::Vector2d fitted = fit_cat_map_state({seen});
  CHECK((fitted - Eigen::Vector2d(0.53, 0.88)).norm() < 1e-12);
  const Eigen::Vector2d next = cat_map_step(fitted);
  CHECK_THAT(2.0 + 18.0 * next.x(), WithinAbs(9.38, 1e-9));
  CHECK_THAT(source.next().t_s, WithinAbs(9.38, 1e-9));
}

TEST_CASE(
    "the least-squares fit over k FTOs recovers the state from noisy observations better along the stable direction",
    "[metrics][adversary][aware]") {
  // Five consecutive states, each observed with an error of 0.003 in x and -0.002 in y.
  // The latest alone is off by that error; the fit of all five keeps only the error along
  // the map's unstable direction (older observations pin the stable one), so it is nearer.
  std::vector<Eigen::Vector2d> states{{0.18, 0.35}};
  for (int i = 0; i < 4; ++i) states.push_back(cat_map_step(states.back()));
  std::vector<Eigen::Vector2d> seen;
  for (const auto& s : states) seen.push_back(s + Eigen::Vector2d(0.003, -0.002));
  const double one = (fit_cat_map_state({seen.back()}) - states.back()).norm();
  const double five = (fit_cat_map_state(seen) - states.back()).norm();
  CHECK_THAT(one, WithinAbs(std::hypot(0.003, 0.002), 1e-12));
  CHECK(five < one);
  // Exact observations give the exact state for every k.
  std::vector<Eigen::Vector2d> exact(states.begin(), states.end());
  CHECK((fit_cat_map_state(exact) - states.back()).norm() < 1e-9);
  // A draw the adversary never saw between the 2nd and 3rd observation (a held-back FTO):
  // the 1st and 2nd are then inconsistent with the rest, and the fit of all five is the
  // fit of the last three. Without the consistency rule it would be far off.
  std::vector<Eigen::Vector2d> skipped{seen[0], seen[1]};
  Eigen::Vector2d s = cat_map_step(states[1]);
  for (int i = 0; i < 3; ++i) {
    s = cat_map_step(s);
    skipped.push_back(s + Eigen::Vector2d(0.003, -0.002));
  }
  const std::vector<Eigen::Vector2d> last_three(skipped.end() - 3, skipped.end());
  CHECK((fit_cat_map_state(skipped) - fit_cat_map_state(last_three)).norm() < 1e-12);
  CHECK((fit_cat_map_state(skipped) - s).norm() < std::hypot(0.003, 0.002));
  CHECK((fit_cat_map_state(skipped, 1.0) - s).norm() > 0.01);
}

namespace {
/// FTOs as a run records them, from a source, each appearing at its eq. 2 time.
std::vector<controllers::FtoRecord> records_from(controllers::FtoSource& source, int count) {
  std::vector<controllers::FtoRecord> out;
  double t = 0.0;
  for (int i = 0; i < count; ++i) {
    const auto next = source.next();
    controllers::FtoRecord r;
    r.index = i + 1;
    r.t_s = next.t_s;
    r.t_a = next.t_a;
    t += next.t_s;
    r.tau_s = t;
    r.placed_s = t;
    r.side = r.side_drawn = next.side;
    t += next.t_a;
    out.push_back(r);
  }
  return out;
}
}  // namespace

TEST_CASE("an adversary who sees the cat map's FTOs exactly predicts the next exactly, against mt19937 it is blind",
          "[metrics][adversary][aware]") {
  MethodAwareSettings settings;  // case 1 ranges, lags 0.8 and 1.65 s
  controllers::CatMapSource cat({0.18, 0.35}, settings.t_s_range_s, settings.t_a_range_s);
  const auto ftos = records_from(cat, 60);
  std::vector<Dodge> dodges;
  for (const auto& f : ftos)
    dodges.push_back({f.placed_s + settings.onset_lag_s, f.placed_s + f.t_a + settings.end_lag_s});
  const auto report = method_aware_report(settings, dodges, ftos);
  CHECK(*report.recall == 1.0);
  CHECK(*report.precision == 1.0);
  CHECK_THAT(*report.appear_error_median_s, WithinAbs(0.0, 1e-9));
  CHECK_THAT(*report.onset_lag_median_s, WithinAbs(0.8, 1e-9));
  for (int k = 0; k < kMaxObservedFtos; ++k) {
    CHECK(*report.inferred_median_s[k] < 1e-6);
    CHECK(*report.recorded_p90_s[k] < 1e-6);
    CHECK(*report.recorded_side_right[k] > 0.95);  // exact states give the side digit too (but at a knife-edge state)
  }
  CHECK(*report.blind_median_s > 1.0);

  controllers::Mt19937Source mt(7, settings.t_s_range_s, settings.t_a_range_s);
  const auto random = records_from(mt, 400);
  std::vector<Dodge> seen;
  for (const auto& f : random)
    seen.push_back({f.placed_s + settings.onset_lag_s, f.placed_s + f.t_a + settings.end_lag_s});
  const auto blind = method_aware_report(settings, seen, random);
  INFO("mt19937: after 1 FTO " << *blind.inferred_median_s[0] << " s, blind " << *blind.blind_median_s << " s");
  // The inversion's guess is a uniform draw against a uniform truth: median |U - V| of
  // the range, (1 - 1/sqrt 2) 18 = 5.27 s; the blind middle guess: 18 / 4 = 4.5 s.
  CHECK(*blind.inferred_median_s[0] > *blind.blind_median_s);
  CHECK(*blind.blind_median_s > 3.5);
}

TEST_CASE("a dodge shows in the trajectory when the direction of motion leaves the bearing to the goal, worked by hand",
          "[metrics][adversary][aware]") {
  // 0.25 m/s from (0, 0) toward (0, 100); at 10 s a 45 deg turn to the left for 2 s, then
  // straight at the goal again. Over a 5-sample window (0.25 s) the direction is the sum of
  // the legs: 3 samples after the turn it is atan(3 a / (2 + 3 a)) = 27.2 deg (a = cos 45),
  // past 20 (2 after: 17.8): onset at 10.15 s. Back toward the goal, 4 samples after 12 s it
  // is atan(a / (a + 4)) = 8.5 deg, below 10 (3 after: 17.8): end at 12.20 s.
  DodgeDetector detector({{{0.0, 0.0}, {0.0, 100.0}}});
  Eigen::Vector2d p(0.0, 0.0);
  const double a = std::sqrt(0.5);
  for (int k = 0; k <= 400; ++k) {
    const double t = 0.05 * k;
    detector.observe(t, p, 1);
    const Eigen::Vector2d goal_direction = (Eigen::Vector2d(0.0, 100.0) - p).normalized();
    const Eigen::Vector2d direction = t >= 10.0 - 1e-9 && t < 12.0 - 1e-9 ? Eigen::Vector2d(-a, a) : goal_direction;
    p += 0.0125 * direction;
  }
  REQUIRE(detector.dodges().size() == 1);
  CHECK_THAT(detector.dodges()[0].onset_s, WithinAbs(10.15, 1e-9));
  CHECK_THAT(detector.dodges()[0].end_s, WithinAbs(12.20, 1e-9));
}

TEST_CASE("the next FTO's place: the robot driven on along the patrol, worked by hand", "[metrics][adversary][aware]") {
  // A 4 m square; from (0, 3) heading for (0, 4) at 1 m/s for 2 s: 1 m to the corner, then
  // 1 m along the top side, to (1, 4) heading east. For 0.5 s: (0, 3.5) heading north.
  const std::vector<Eigen::Vector2d> square{{0, 0}, {0, 4}, {4, 4}, {4, 0}};
  const auto [at, heading] = along_patrol(square, {0.0, 3.0}, 1, 1.0, 2.0);
  CHECK((at - Eigen::Vector2d(1.0, 4.0)).norm() < 1e-12);
  CHECK((heading - Eigen::Vector2d(1.0, 0.0)).norm() < 1e-12);
  const auto [near, north] = along_patrol(square, {0.0, 3.0}, 1, 1.0, 0.5);
  CHECK((near - Eigen::Vector2d(0.0, 3.5)).norm() < 1e-12);
  CHECK((north - Eigen::Vector2d(0.0, 1.0)).norm() < 1e-12);
  // A whole lap more: 1 m to (0, 4), 4 + 4 + 4 + 4 round to (0, 4) again (17 m), then 1 m
  // along the top side.
  const auto [lap, east] = along_patrol(square, {0.0, 3.0}, 1, 1.0, 18.0);
  CHECK((lap - Eigen::Vector2d(1.0, 4.0)).norm() < 1e-9);
}
