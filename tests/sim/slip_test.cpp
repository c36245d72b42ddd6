#include <catch2/catch.hpp>

#include "sim/metrics/command_tracker.hpp"
#include "sim/metrics/slip_statistics.hpp"
#include "sim/robot/wheel_slip.hpp"
#include "sim/run/simulation.hpp"
#include "tests/support/run_process.hpp"
#include "tests/support/tiny_world.hpp"

using namespace protean;
using Catch::Matchers::WithinAbs;

TEST_CASE("slip ratio on synthetic contact states", "[sim][slip]") {
  CHECK(sim::longitudinal_slip_ratio(0.25, 0.25) == 0.0);                           // rolling
  CHECK(sim::longitudinal_slip_ratio(0.5, 0.0) == 1.0);                             // spinning on the spot
  CHECK(sim::longitudinal_slip_ratio(0.0, 0.4) == -1.0);                            // locked, sliding
  CHECK_THAT(sim::longitudinal_slip_ratio(0.3, 0.2), WithinAbs(1.0 / 3.0, 1e-12));  // driving slip
  CHECK_THAT(sim::longitudinal_slip_ratio(-0.3, -0.2), WithinAbs(-1.0 / 3.0, 1e-12));
  CHECK_THAT(sim::longitudinal_slip_ratio(0.2, 0.3), WithinAbs(-1.0 / 3.0, 1e-12));  // braking slip
  // Near standstill the floor keeps it finite and small.
  CHECK_THAT(sim::longitudinal_slip_ratio(0.001, 0.0), WithinAbs(0.1, 1e-12));
}

TEST_CASE("slip statistics: mean exact, quantiles to a bin, share above a threshold", "[sim][slip]") {
  sim::metrics::SlipStatistics stats;
  CHECK_FALSE(stats.mean());
  for (int i = 0; i < 1000; ++i) stats.add(i / 1000.0, 0.5);  // 0 ... 0.999
  CHECK_THAT(*stats.mean(), WithinAbs(0.4995, 1e-12));
  CHECK_THAT(*stats.quantile(0.95), WithinAbs(0.95, 0.0011));
  CHECK_THAT(*stats.fraction_above(), WithinAbs(0.499, 1e-12));
  stats.add(7.0, 0.5);  // beyond the histogram: still counted
  CHECK(stats.samples() == 1001);
}

TEST_CASE("the command tracker integrates arcs exactly and restarts each window", "[sim][slip]") {
  sim::metrics::CommandTracker tracker(1.0);
  controllers::Pose2 real{0, 0, 0};
  tracker.advance(real, {}, 0.0);
  // A quarter circle of radius 1 in 10 steps, the robot following it exactly: no error.
  const controllers::DriveCommand arc{M_PI / 2.0, M_PI / 2.0};
  for (int i = 1; i <= 10; ++i) {
    const double a = M_PI / 2.0 * i / 10.0;
    real = {std::sin(a), 1.0 - std::cos(a), a};
    tracker.advance(real, arc, 0.1);
  }
  REQUIRE(tracker.window_errors_m().size() == 1);
  CHECK_THAT(tracker.window_errors_m()[0], WithinAbs(0.0, 1e-12));
  // A robot that does not move while asked for 0.5 m/s: 0.5 m after a window.
  for (int i = 0; i < 10; ++i) tracker.advance(real, {0.5, 0.0}, 0.1);
  REQUIRE(tracker.window_errors_m().size() == 2);
  CHECK_THAT(tracker.window_errors_m()[1], WithinAbs(0.5, 1e-9));
}

TEST_CASE("commanded against real path: near zero on grip at low speed, larger on ice", "[sim][slip][physics]") {
  auto tracking = [](double friction, double speed_mps) {
    const sim::Scenario scenario =
        test::scenario_from("duration_s: 40\nground: {friction: " + std::to_string(friction) +
                            "}\n"
                            "fto: {enabled: false}\nmetrics: {compare_with_fto_free: false}\n"
                            "controller: {cruise_speed_mps: " +
                            std::to_string(speed_mps) +
                            "}\n"
                            "robot: {start: {position_m: [1, 1], yaw_deg: 0}}\n"
                            "mission: {waypoints_m: [[1, 1], [3, 1], [3, 3], [1, 3]], loop: true, laps: 0}\n");
    test::TempDir dir;
    sim::Simulation simulation(scenario);
    sim::RunOptions options;
    options.out_dir = dir.path();
    simulation.run(options);
    const auto& errors = simulation.record().tracking_errors_m;
    double sum = 0.0;
    for (const double e : errors) sum += e;
    return std::pair{sum / static_cast<double>(errors.size()), simulation.record().slip.mean().value_or(0.0)};
  };
  const auto [grip_error, grip_slip] = tracking(0.8, 0.1);
  const auto [ice_error, ice_slip] = tracking(0.05, 0.25);
  INFO("grip: " << grip_error << " m, slip " << grip_slip << "; ice: " << ice_error << " m, slip " << ice_slip);
  CHECK(grip_error < 0.01);
  CHECK(ice_error > 3.0 * grip_error);
  CHECK(ice_slip > 3.0 * grip_slip);
}
