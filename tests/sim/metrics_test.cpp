#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "controllers/core/angles.hpp"
#include "sim/metrics/adversary.hpp"
#include "sim/metrics/adversary_observer.hpp"
#include "sim/metrics/cross_section.hpp"
#include "sim/metrics/fto_intervals.hpp"
#include "sim/metrics/fto_response.hpp"
#include "sim/metrics/paper_table1.hpp"
#include "sim/metrics/statistics.hpp"

using namespace protean::sim;
using namespace protean::sim::metrics;
using Catch::Matchers::WithinAbs;

TEST_CASE("eq. 6 and the expected interval for the paper's eight cases", "[metrics]") {
  // Expected interval by hand: (t_s,min + t_s,max) / 2 + (t_a,min + t_a,max) / 2.
  const double expected[] = {12.4, 8.9, 6.4, 4.9, 13.65, 10.15, 7.65, 6.15};
  for (const auto& c : kPaperTable1) {
    INFO("case " << c.number);
    const Eigen::Vector2d ts(c.t_s_min_s, c.t_s_max_s);
    const Eigen::Vector2d ta(c.t_a_min_s, c.t_a_max_s);
    CHECK_THAT(mtbfto_eq6_s(ts, ta), WithinAbs(c.paper_mtbfto_s, 1e-12));
    CHECK_THAT(mtbfto_expected_s(ts, ta), WithinAbs(expected[c.number - 1], 1e-12));
  }
  CHECK(mean_interval_s({1.0, 4.0, 10.0}) == 4.5);
  CHECK_FALSE(mean_interval_s({1.0}));
}

TEST_CASE("RMSD of known crossings (eq. 8)", "[metrics]") {
  CHECK_THAT(*rms_deviation({1.1, 0.9, 1.2}, 1.0), WithinAbs(std::sqrt((0.01 + 0.01 + 0.04) / 3.0), 1e-12));
  CHECK(*rms_deviation({1.0, 1.0}, 1.0) == 0.0);
  CHECK_FALSE(rms_deviation({}, 1.0));
}

TEST_CASE("cross-section crossings are interpolated, also at a sample boundary", "[metrics]") {
  MetricsConfig config;  // the line x = 4, P = (4, 1)
  CrossSectionTracker between(config);
  between.observe({3.9, 1.0});
  between.observe({4.1, 1.2});
  CHECK_THAT(*between.take_lap_crossing(), WithinAbs(1.1, 1e-12));
  CHECK_FALSE(between.take_lap_crossing());  // taken once per lap

  CrossSectionTracker on_line(config);  // a sample exactly on the line counts once
  on_line.observe({3.8, 0.8});
  on_line.observe({4.0, 0.9});
  on_line.observe({4.2, 1.0});
  CHECK_THAT(*on_line.take_lap_crossing(), WithinAbs(0.9, 1e-12));

  CrossSectionTracker twice(config);  // the far side of the contour crosses too: nearest to P wins
  for (const Eigen::Vector2d& p :
       {Eigen::Vector2d(3, 1.3), Eigen::Vector2d(5, 1.3), Eigen::Vector2d(5, 11), Eigen::Vector2d(3, 11)}) {
    twice.observe(p);
  }
  CHECK_THAT(*twice.take_lap_crossing(), WithinAbs(1.3, 1e-12));
}

namespace {

Track make_track(const std::function<Eigen::Vector2d(double)>& path, double duration_s) {
  Track track;
  track.dt_s = 0.05;
  for (double t = 0.0; t <= duration_s + 1e-9; t += track.dt_s) track.position_m.push_back(path(t));
  return track;
}

/// A zig-zag at 0.25 m/s, turning 90 degrees every `leg_s`.
Eigen::Vector2d zigzag(double t, double leg_s) {
  const double v = 0.25;
  const int leg = static_cast<int>(t / leg_s);
  const double in_leg = t - leg * leg_s;
  const double d = v * leg_s / std::sqrt(2.0);
  Eigen::Vector2d p(leg * d, 0.0);
  const double s = in_leg * v / std::sqrt(2.0);
  p.x() += s;
  p.y() = (leg % 2 == 0) ? s : d - s;
  return p;
}

}  // namespace

TEST_CASE("the adversary predicts a straight line and fails on a zig-zag", "[metrics][adversary]") {
  const Track straight = make_track([](double t) { return Eigen::Vector2d(0.25 * t, 1.0); }, 60.0);
  const Track zig = make_track([](double t) { return zigzag(t, 2.0); }, 60.0);
  for (const auto predictor : {Predictor::constant_velocity, Predictor::constant_turn_rate}) {
    INFO(to_string(predictor));
    CHECK(*quantile(prediction_errors(straight, 40, predictor), 0.9) < 1e-9);
    CHECK(*quantile(prediction_errors(zig, 40, predictor), 0.5) > 0.1);
    CHECK(*firing_solution_fraction(straight, 40, 0.05, predictor) == 1.0);
    double previous = -1.0;
    for (const double radius : {0.02, 0.1, 0.3, 1.0}) {
      const double fraction = *firing_solution_fraction(zig, 40, radius, predictor);
      CHECK(fraction >= previous);  // a bigger target is never harder to hit
      previous = fraction;
    }
    CHECK(*firing_solution_fraction(zig, 40, 0.02, predictor) < 0.5);
  }
}

TEST_CASE("the firing fraction of a zig-zag worked by hand", "[metrics][adversary]") {
  // The zig-zag above: 0.25 m/s, a 90 deg turn every 2 s (40 samples at 20 Hz), 60 s; a
  // 2 s aim (40 samples). Constant velocity, at a time s into a leg:
  // * s >= 0.25 s (the 5-sample window inside the leg): the velocity is the leg's exactly;
  //   the aim's end lies s past the next turn, where the prediction is v s sqrt(2) off
  //   (the two legs are perpendicular), and the error only grows until then. A hit
  //   within r while s < r / (v sqrt(2)): for r = 0.3 m, s < 0.849 s, s = 0.25 ... 0.80.
  // * s < 0.25 s: the window spans the turn, its velocity v ((0.25 - s) u1 + s u2) / 0.25;
  //   the error grows to (2 - s) v sqrt(2) (0.25 - s) / 0.25 at the next turn and falls
  //   after it: 0.707, 0.552, 0.403, 0.262 and 0.127 m for s = 0 ... 0.2. For r = 0.3 m
  //   s = 0.15 and 0.2 hit.
  // So the samples 3 ... 16 of every leg hit; the tries are the samples 10 ... 1160 (two
  // windows before, the whole aim after): 399 of 1151. Nothing hits at r = 0.02 m (the
  // least error is 0.0884 m, at s = 0.25), everything at 1 m (the largest is 0.707 m).
  const Track zig = make_track([](double t) { return zigzag(t, 2.0); }, 60.0);
  int hits = 0, tries = 0;
  for (int k = 10; k <= 1160; ++k, ++tries) hits += (k % 40 >= 3 && k % 40 <= 16);
  REQUIRE(tries == 1151);
  CHECK(*firing_solution_fraction(zig, 40, 0.3, Predictor::constant_velocity) == Approx(399.0 / 1151.0).epsilon(1e-12));
  CHECK(hits == 399);
  CHECK(*firing_solution_fraction(zig, 40, 0.02, Predictor::constant_velocity) == 0.0);
  CHECK(*firing_solution_fraction(zig, 40, 1.0, Predictor::constant_velocity) == 1.0);
}

TEST_CASE("the constant-turn-rate predictor follows an arc that defeats constant velocity", "[metrics][adversary]") {
  const Track arc =
      make_track([](double t) { return Eigen::Vector2d(2.0 * std::cos(0.125 * t), 2.0 * std::sin(0.125 * t)); }, 40.0);
  const double cv = *quantile(prediction_errors(arc, 40, Predictor::constant_velocity), 0.5);
  const double ctr = *quantile(prediction_errors(arc, 40, Predictor::constant_turn_rate), 0.5);
  CHECK(ctr < 0.01);
  CHECK(cv > 10 * ctr);
}

TEST_CASE("the firing fraction on a circle worked by hand: all or nothing, either side of the constant-velocity error",
          "[metrics][adversary]") {
  // A circle of R = 2 m at 0.25 m/s (0.125 rad/s), 2 s aims, the 0.25 s window. In complex
  // form p = R e^{i phi}: the constant-velocity estimate is the window's chord over its
  // 0.25 s, so the prediction T = 2 s ahead is off by
  //   R |e^{i w T} - 1 - (T / 0.25)(1 - e^{-i w 0.25})|
  //   = 2 |(-0.031088, 0.247404) - 8 (0.000488, 0.031245)| = 2 x 0.035087 = 0.070174 m,
  // the same at every sample (the circle has no preferred point), and less at shorter
  // leads. So every aim hits within 0.0712 m and none within 0.0692 m. Constant turn
  // rate reads the heading and the turn rate from two chords exactly, the speed as the
  // chord's, short of R w by the factor sin(x)/x, x = w 0.25 / 2: its arc is R (1 - sin(x)
  // / x) too tight, and its prediction 2 s ahead off by that times |e^{i w T} - 1| =
  // 2 sin(w T / 2): 2 x 4.069e-5 x 0.24935 = 20.29 um. Every aim hits within 21 um,
  // none within 19.5 um.
  const Track circle =
      make_track([](double t) { return Eigen::Vector2d(2.0 * std::cos(0.125 * t), 2.0 * std::sin(0.125 * t)); }, 60.0);
  CHECK(*quantile(prediction_errors(circle, 40, Predictor::constant_velocity), 1.0) == Approx(0.070174).margin(1e-6));
  CHECK(*firing_solution_fraction(circle, 40, 0.0712, Predictor::constant_velocity) == 1.0);
  CHECK(*firing_solution_fraction(circle, 40, 0.0692, Predictor::constant_velocity) == 0.0);
  CHECK(*quantile(prediction_errors(circle, 40, Predictor::constant_turn_rate), 1.0) ==
        Approx(20.29e-6).margin(0.01e-6));
  CHECK(*firing_solution_fraction(circle, 40, 21e-6, Predictor::constant_turn_rate) == 1.0);
  CHECK(*firing_solution_fraction(circle, 40, 19.5e-6, Predictor::constant_turn_rate) == 0.0);
}

TEST_CASE("straight runs: a run counts once it ends, leg-long runs on a zig-zag", "[metrics][adversary]") {
  const double threshold = protean::controllers::deg_to_rad(10.0);
  // A line that never turns: its run has no end within the track, so none is counted.
  const Track straight = make_track([](double t) { return Eigen::Vector2d(0.25 * t, 1.0); }, 30.0);
  CHECK(straight_segment_durations(straight, threshold).empty());
  // 20 s on a line, then a right-angle turn: one run of about 20 s.
  const Track line_then_turn = make_track(
      [](double t) {
        return t <= 20.0 ? Eigen::Vector2d(0.25 * t, 1.0) : Eigen::Vector2d(5.0, 1.0 + 0.25 * (t - 20.0));
      },
      30.0);
  const auto one = straight_segment_durations(line_then_turn, threshold);
  REQUIRE(one.size() == 1);
  CHECK_THAT(one[0], WithinAbs(20.0, 0.5));
  const Track zig = make_track([](double t) { return zigzag(t, 2.0); }, 30.0);
  const auto legs = straight_segment_durations(zig, threshold);
  REQUIRE(legs.size() >= 10);
  CHECK_THAT(*quantile(legs, 0.5), WithinAbs(2.0, 0.3));  // a leg less the heading window
}

TEST_CASE("the streaming adversary equals the whole-track one: exact fractions and runs, errors to a bin",
          "[metrics][adversary]") {
  // A zig-zag with pauses and a turn on the spot: every branch of both.
  const Track track = make_track(
      [](double t) -> Eigen::Vector2d {
        if (t > 40.0 && t < 45.0) return zigzag(40.0, 2.0);  // stopped
        return zigzag(t < 45.0 ? t : t - 5.0, t < 45.0 ? 2.0 : 1.3) +
               Eigen::Vector2d(0.0, t > 60.0 ? 0.002 * t * t : 0.0);
      },
      120.0);
  AdversaryObserver::Settings s;
  s.dt_s = track.dt_s;
  s.lead_steps = {20, 40, 80};
  s.aim_steps = 40;
  s.aim_s = 2.0;
  s.hit_radius_m = 0.3;
  s.heading_threshold_rad = protean::controllers::deg_to_rad(10.0);
  s.min_speed_mps = 0.1;
  AdversaryObserver observer(s);
  for (const auto& p : track.position_m) observer.observe(p);
  for (const auto predictor : {Predictor::constant_velocity, Predictor::constant_turn_rate}) {
    INFO(to_string(predictor));
    CHECK(*observer.firing_fraction(predictor) == *firing_solution_fraction(track, 40, 0.3, predictor));
    for (std::size_t l = 0; l < s.lead_steps.size(); ++l) {
      const auto errors = prediction_errors(track, s.lead_steps[l], predictor);
      for (const double q : {0.5, 0.9}) {
        CHECK_THAT(*observer.error_quantile(l, predictor, q), Catch::Matchers::WithinAbs(*quantile(errors, q), 1e-4));
      }
    }
  }
  const auto runs = straight_segment_durations(track, s.heading_threshold_rad, s.min_speed_mps);
  REQUIRE(observer.straight_segments() == static_cast<std::int64_t>(runs.size()));
  REQUIRE(runs.size() > 5);
  CHECK(*observer.straight_quantile_s(0.5) == *quantile(runs, 0.5));
  CHECK(*observer.straight_quantile_s(0.9) == *quantile(runs, 0.9));
  CHECK(*observer.straight_mean_s() == *mean(runs));
}

TEST_CASE("the response to each FTO: mean speed, sideways dodge, largest heading change", "[metrics]") {
  FtoResponseTracker tracker;
  // Heading +y at (1, 1); FTO 1 active for 5 ticks while the robot veers right on an
  // arc, then none, then FTO 2 still active when the run ends.
  tracker.observe(0, {1, 1, std::numbers::pi / 2}, 0.25);
  const double yaws[] = {std::numbers::pi / 2, 1.3, 1.1, 0.9, 1.2};
  const double xs[] = {1.0, 1.02, 1.06, 1.12, 1.15};
  const double speeds[] = {0.25, 0.24, 0.22, 0.2, 0.24};
  for (int k = 0; k < 5; ++k) tracker.observe(1, {xs[k], 1.0 + 0.05 * k, yaws[k]}, speeds[k]);
  tracker.observe(0, {1.2, 1.3, 1.5}, 0.25);
  tracker.observe(2, {1.2, 1.4, 0.0}, 0.1);
  tracker.observe(2, {1.2, 1.6, 0.0}, 0.3);
  tracker.finish();
  REQUIRE(tracker.responses().size() == 2);
  const FtoResponse& first = tracker.responses()[0];
  CHECK(first.index == 1);
  CHECK_THAT(first.mean_forward_mps, WithinAbs((0.25 + 0.24 + 0.22 + 0.2 + 0.24) / 5, 1e-12));
  CHECK_THAT(first.sideways_m, WithinAbs(-0.15, 1e-12));  // 0.15 m to the right of +y, at its last tick
  CHECK_THAT(first.max_heading_change_rad, WithinAbs(std::numbers::pi / 2 - 0.9, 1e-12));
  const FtoResponse& second = tracker.responses()[1];
  CHECK(second.index == 2);
  CHECK_THAT(second.mean_forward_mps, WithinAbs(0.2, 1e-12));
  CHECK_THAT(second.sideways_m, WithinAbs(0.2, 1e-12));  // heading +x, moved 0.2 m along +y: left
  CHECK(second.max_heading_change_rad == 0.0);
}
